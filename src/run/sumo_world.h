#pragma once
// World "sumo": SUMO moves the taxis; every decision epoch the controller
//  (a) reads each taxi's state back from SUMO and maps it onto the planning state
//      (position -> graph node, empty or busy, remaining trip time from SUMO's route),
//  (b) asks the policy, which plans on the planning model only,
//  (c) applies the controls: pickup -> dispatch that taxi to that reservation (SUMO drives
//      the pickup and the dropoff), move -> drive to the neighbouring junction and park
//      there, stay -> stay parked,
//  (d) injects the epoch's new requests as SUMO persons with a taxi ride.
// Requests and taxi starts come from the same episode draw as in the model world. A
// request waits from its injection until SUMO reports it boarded (tripinfo), or until
// the horizon. With a "sumo:ALGORITHM" policy SUMO's own dispatcher serves the same
// requests and the controller only injects them: the baseline a SUMO user already has.
#include <string>
#include <vector>

#include "config/scenario_config.h"
#include "run/episode.h"
#include "run/scenario.h"

namespace fleetplay {

struct SumoWorldOptions {
  std::string bridge = "libsumo";  // or "traci"
  bool gui = false;                // sumo-gui through TraCI
  std::string connect;             // host:port of a running SUMO server (TraCI)
  std::string sumocfg;             // SUMO configuration to load; else -n net -a vtype_file
  std::string vtype_file;          // additional file defining `vtype`
  std::string vtype = "fleetplay_taxi";
  std::string out_dir;             // SUMO's outputs (tripinfo.xml, ...); a temporary folder when empty
  std::vector<std::string> extra_args;
  // Every this many simulated seconds, replace the planning model's edge times by SUMO's
  // current travel time estimates (0 = keep the free-flow times).
  double refresh_edge_times_s = 0;
  bool verbose = false;            // log teleports and rejected requests
};

// The options a scenario's [sumo] table sets (bridge, configuration, taxi type).
SumoWorldOptions sumo_world_options(const ScenarioConfig& config);

// SUMO's own dispatch algorithms usable as "sumo:NAME" policies.
bool is_sumo_dispatcher(const std::string& policy);

// Runs one co-simulated episode. Throws SumoError when SUMO fails (the result so far is in
// `partial` when given) and InputError on bad input.
EpisodeResult run_sumo_episode(const Scenario& scenario, const DemandModel& demand, const std::string& policy,
                               uint64_t seed, const SumoWorldOptions& options, int policy_threads = 1,
                               EpisodeResult* partial = nullptr);
// The same with given taxi starts and requests (tests, replayed trips).
EpisodeResult run_sumo_episode(const Scenario& scenario, const DemandModel& demand, const EpisodeDraw& draw,
                               const std::string& policy, uint64_t seed, const SumoWorldOptions& options,
                               int policy_threads = 1, EpisodeResult* partial = nullptr);

}  // namespace fleetplay
