#pragma once
// World "sumo": SUMO moves the taxis; every decision epoch the controller
//  (a) reads each taxi's state back from SUMO and maps it onto the planning state
//      (position -> graph node, empty or busy, remaining trip time from SUMO's route),
//  (b) lets the policy decide (it plans on the planning model only),
//  (c) applies the controls: pickup -> dispatch that taxi to that reservation (SUMO drives
//      the pickup and the dropoff), move -> drive to the neighbouring junction and park
//      there, stay -> stay parked,
//  (d) steps SUMO to the epoch's end, adds its new requests there as SUMO persons with a
//      taxi ride (appear_time_s) and steps once more, to the next decision (decision_time_s):
//      SUMO's own dispatcher would have seen them in that step too.
// Requests and taxi starts come from the same episode draw as in the model world. A
// request waits from its injection until SUMO reports it boarded (tripinfo), or until the
// horizon. With SUMO's own dispatcher (SumoWorldOptions::dispatcher; runs name it
// "sumo:greedyClosest", ...) the controller only injects the requests and shows the policy
// no taxi: the baseline a SUMO user already has.
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "config/scenario_config.h"
#include "run/sumo_request.h"
#include "run/sumo_session.h"
#include "run/sumo_taxis.h"
#include "run/world.h"
#include "run/world_registry.h"

namespace fleetplay {

class SumoBridge;

struct SumoWorldOptions {
  std::string bridge = "libsumo";  // or "traci"
  std::string dispatcher = "traci";  // SUMO's dispatch algorithm; "traci": fleetplay's policy
  bool gui = false;                // sumo-gui through TraCI
  int gui_delay_ms = 50;           // per simulated second: 20x real time
  bool gui_quit = false;           // close sumo-gui at the end (else it stays open until closed)
  std::string gui_settings;        // sumo-gui view settings (sumo_scenarios/fleetplay.view.xml)
  std::string screenshot;          // with gui: a PNG of the view at screenshot_s
  double screenshot_s = 0;
  std::string connect;             // host:port of a running SUMO server (TraCI)
  int order = 0;                   // with connect, to a SUMO of several clients: this one's place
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
// Those, with what a command asks of the world (bridge, viewer, connection, outputs).
SumoWorldOptions sumo_world_options(const ScenarioConfig& config, const WorldSettings& settings);
// SUMO's own dispatch algorithms, as every SUMO world names them ("sumo:greedyClosest", ...).
std::vector<WorldDispatcher> sumo_dispatchers();

// World "sumo", with SUMO's own dispatch algorithms as "sumo:greedyClosest", ...
void register_sumo_world(WorldRegistry& registry);

class SumoWorld : public World {
 public:
  // Throws InputError when a file SUMO needs is missing.
  SumoWorld(const Scenario& scenario, const SumoWorldOptions& options);
  ~SumoWorld() override;
  std::string name() const override { return "sumo"; }
  const PlanningModel& planning_model() const override { return live_model_ ? *live_model_ : *scenario_->model; }
  void reset(const EpisodeDraw& draw, uint64_t seed) override;
  const State& observe() override;
  void apply(const Controls& controls) override;
  const std::vector<Request>& advance() override;
  EpisodeResult finish() override;

 private:
  const StreetGraph& graph() const { return planning_model().graph(); }
  bool delegated() const { return options_.dispatcher != "traci"; }
  // The fleet's taxis SUMO still has (SUMO's dispatcher's taxis may have left it).
  std::vector<std::string> taxis_in_sumo();
  double now_s() const;    // SUMO's time at this epoch's decision (decision_time_s)
  void sync_epoch();       // edge times, reservations and teleports, once per epoch
  void read_taxis();       // (a)
  void inject(const std::vector<Request>& arrivals, double now_s);  // (d)

  const Scenario* scenario_;
  SumoWorldOptions options_;
  std::unique_ptr<StreetGraph> live_graph_;
  std::unique_ptr<PlanningModel> live_model_;
  SumoSession session_;

  const EpisodeDraw* draw_ = nullptr;
  double next_refresh_s_ = 0;
  bool dropoff_noted_ = false;  // said once that fleetplay overrides the vType's drop-off stop
  SumoTaxis taxis_;
  SumoFleetMeter meter_;
  SumoRequests requests_;
  int k_ = 0, synced_epoch_ = -1, teleports_ = 0;
  bool screenshot_taken_ = false;
  State state_;
  std::vector<Request> entered_;
};

}  // namespace fleetplay
