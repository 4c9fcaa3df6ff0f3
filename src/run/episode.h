#pragma once
// What an episode is made of and what it measures, in any world. Taxis start at random
// nodes and requests arrive from the demand model, both drawn from the episode seed alone,
// so every policy of an evaluation faces exactly the same starts and requests.
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace fleetplay {

// One request of an episode as the world served it (a row of requests.csv).
struct RequestRecord {
  int32_t id = -1;
  double arrival_s = 0;             // when it entered
  int32_t pickup = -1, dropoff = -1;  // graph nodes (-1: unknown)
  std::string pickup_edge, dropoff_edge;  // a user's scenario: its person's streets ("" = from the nodes)
  double boarded_s = -1;            // -1: not boarded by the horizon
  double wait_min = 0;              // until boarding, or until the horizon
  std::string taxi;                 // who boarded it ("taxi3"), "" if nobody
  bool rejected = false;            // the world could not accept it (SUMO: no route)
  bool abandoned = false;           // it left, not boarded within the maximum wait (its wait: until then)
};

// What an operator measures of the fleet besides the wait: distance driven empty, to a pickup
// and with a passenger, and each taxi's share of the time idle, driving empty, to a pickup
// and occupied (averaged over the taxis). The model world counts the graph's street lengths
// and has no drive "to a pickup" of its own (a taxi's moves towards a request are empty
// driving: pickup_km = -1); the SUMO worlds count SUMO's odometers by the taxi device's state.
struct FleetMeasures {
  double empty_km = 0, pickup_km = 0, occupied_km = 0;
  double idle_share = 0, empty_share = 0, pickup_share = 0, occupied_share = 0;
  // Accumulated taxi-epochs per state, turned into shares by finish_shares().
  double idle_epochs = 0, empty_epochs = 0, pickup_epochs = 0, occupied_epochs = 0;
  void finish_shares() {
    const double total = idle_epochs + empty_epochs + pickup_epochs + occupied_epochs;
    if (total <= 0) return;
    idle_share = idle_epochs / total, empty_share = empty_epochs / total;
    pickup_share = pickup_epochs / total, occupied_share = occupied_epochs / total;
  }
};

struct EpisodeResult {
  int requests = 0;                // requests the world accepted
  int served = 0;                  // picked up before the horizon
  int abandoned = 0;               // left, not boarded within the maximum wait
  int rejected = 0;                // requests the world could not accept (SUMO: no route)
  int teleports = 0;               // taxis the world moved on its own (SUMO's teleports)
  int unhonoured_controls = 0;     // controls the world could not carry out as given (SUMO:
                                   // moves parked elsewhere, dispatches it refused)
  int detoured_moves = 0;          // moves SUMO drove by a way longer than the one street asked
                                   // for (a turn not permitted from the street the taxi came by)
  int illegal_controls = 0;        // controls the planning model does not allow (a policy bug;
                                   // the taxi stays): tests require 0
  int state_drift = 0;             // taxi-epochs where the planning state read back from the
                                   // world disagrees with it (SUMO: a passenger on board of a
                                   // taxi with no ride recorded, a taxi on a street the graph
                                   // lacks): tests require 0
  double total_wait_min = 0;       // the paper's cost, in minutes
  std::vector<double> waits_min;   // per accepted request (unserved: until the horizon)
  double decision_ms_mean = 0, decision_ms_max = 0;
  double wall_s = 0;               // the episode's wall time
  double simulator_s = 0;          // of which inside the simulator (SUMO: start, steps, close)
  std::vector<RequestRecord> request_log;  // every request in id order, rejected ones included
  FleetMeasures fleet;
  std::vector<ModelSwitch> switches;       // an adaptive policy's network changes
  int policy_fallbacks = 0;                // decisions made by a policy's fallback rule
};

// The world's draws for one episode: initial taxi nodes and every epoch's requests.
struct EpisodeDraw {
  std::vector<int32_t> taxi_nodes;
  std::vector<std::vector<Request>> arrivals;  // [epoch], ids in arrival order
};
EpisodeDraw draw_episode(const Scenario& scenario, const DemandModel& demand, uint64_t seed);

}  // namespace fleetplay
