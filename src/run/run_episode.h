#pragma once
// One episode of any world under one policy: seeding, foresight, decision timing, metrics
// and progress, in one place.
#include <cstdint>
#include <string>
#include <vector>

#include "policy/policy.h"
#include "run/world.h"

namespace fleetplay {

// Sees every decision and every epoch's arrivals: the hook for training data, logs, live
// plots and demand estimators.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void on_decision(const State& /*state*/, const Controls& /*controls*/, double /*decision_ms*/) {}
  virtual void on_arrivals(int /*epoch*/, const std::vector<Request>& /*entered*/) {}
};

struct EpisodeOptions {
  uint64_t seed = 1;  // the episode seed: the policy's stream and the world's randomness
  std::vector<EpisodeObserver*> observers;
  bool progress = false;  // an epoch counter on stderr
};

// Runs the draw's episode in `world` under `policy`, built on world.planning_model(). When
// the world fails part-way, `partial` (if given) receives the episode so far and the
// exception goes on.
EpisodeResult run_episode(World& world, Policy& policy, const EpisodeDraw& draw, const EpisodeOptions& options,
                          EpisodeResult* partial = nullptr);

// The environment a policy is built with for `scenario` in `world`.
PolicyEnv policy_env(const Scenario& scenario, const World& world, const DemandModel& demand, int threads);
// The same for a planning model outside any world (training-data generation).
PolicyEnv policy_env(const Scenario& scenario, const PlanningModel& model, const DemandModel& demand, int threads);

}  // namespace fleetplay
