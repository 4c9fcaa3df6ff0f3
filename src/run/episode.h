#pragma once
// One episode in the "model" world: the paper's DP is the world. Taxis start at random
// nodes and requests arrive from the demand model, both drawn from the episode seed alone,
// so every policy of an evaluation faces exactly the same starts and requests.
#include <cstdint>
#include <string>
#include <vector>

#include "run/scenario.h"

namespace fleetplay {

struct EpisodeResult {
  int requests = 0;
  int served = 0;                  // picked up before the horizon
  double total_wait_min = 0;       // the paper's cost, in minutes
  std::vector<double> waits_min;   // per request (unserved: until the horizon)
  double decision_ms_mean = 0, decision_ms_max = 0;
  int rejected = 0;                // world sumo: requests SUMO cannot route
  int teleports = 0;               // world sumo: taxis SUMO teleported
  double wall_s = 0;               // the episode's wall time
  double simulator_s = 0;          // world sumo: of which inside SUMO (start, steps, close)
  // Model world only: the same in epochs, exact integers.
  int64_t total_wait_epochs = 0;   // sum_k |r_k|
  std::vector<int> waits;
};

// The world's draws for one episode: initial taxi nodes and every epoch's requests.
struct EpisodeDraw {
  std::vector<int32_t> taxi_nodes;
  std::vector<std::vector<Request>> arrivals;  // [epoch]
};
EpisodeDraw draw_episode(const Scenario& scenario, const DemandModel& demand, uint64_t seed);

// Runs `policy_name` through one episode; `policy_threads` is the thread budget a
// parallel policy may use.
EpisodeResult run_model_episode(const Scenario& scenario, const DemandModel& demand,
                                const std::string& policy_name, uint64_t seed,
                                int policy_threads = 1);
// The same with given taxi starts and requests (replayed trips, tests).
EpisodeResult run_model_episode(const Scenario& scenario, const DemandModel& demand, const EpisodeDraw& draw,
                                const std::string& policy_name, uint64_t seed, int policy_threads = 1);

}  // namespace fleetplay
