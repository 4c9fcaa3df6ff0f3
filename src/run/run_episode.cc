#include "run/run_episode.h"

#include <algorithm>
#include <chrono>

#include "util/interrupt.h"
#include "util/progress.h"

namespace fleetplay {

PolicyEnv policy_env(const Scenario& scenario, const World& world, const DemandModel& demand, int threads) {
  const DemandModel* live = world.planning_demand();
  return policy_env(scenario, world.planning_model(), live ? *live : demand, threads);
}

PolicyEnv policy_env(const Scenario& scenario, const PlanningModel& model, const DemandModel& demand, int threads) {
  PolicyEnv env;
  env.model = &model;
  env.demand = &demand;
  env.horizon = scenario.horizon;
  env.epoch_s = scenario.epoch_s;
  env.params = scenario.params;
  env.threads = threads;
  env.agents = scenario.taxis;
  return env;
}

EpisodeResult run_episode(World& world, Policy& policy, const EpisodeDraw& draw, const EpisodeOptions& options,
                          EpisodeResult* partial) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  const int horizon = static_cast<int>(draw.arrivals.size());
  Rng policy_rng(mix_seed(options.seed, 0x706f6c696379ull));  // "policy"
  double decision_ms_total = 0, decision_ms_max = 0;
  int decisions = 0;
  auto measured = [&](EpisodeResult r) {
    r.decision_ms_mean = decisions ? decision_ms_total / decisions : 0;
    r.decision_ms_max = decision_ms_max;
    r.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    r.switches = policy.switches();
    r.policy_fallbacks = policy.fallbacks();
    return r;
  };
  Progress progress("episode", horizon, options.progress);
  try {
    world.reset(draw, options.seed);
    policy.begin_episode(initial_state(draw.taxi_nodes));
    if (policy.wants_foresight()) policy.set_foresight({draw.arrivals});
    Controls controls;
    for (int k = 0; k < horizon && !world.finished(); ++k) {
      throw_if_interrupted();
      const State& state = world.observe();
      // A world that shows no taxi (one that dispatches its own) asks no decision.
      if (!state.agents.empty()) {
        const auto t0 = Clock::now();
        policy.decide(state, policy_rng, controls);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        decision_ms_total += ms;
        decision_ms_max = std::max(decision_ms_max, ms);
        ++decisions;
        controls.resize(state.agents.size());
        for (EpisodeObserver* o : options.observers) o->on_decision(state, controls, ms);
        world.apply(controls);
      }
      const std::vector<Request>& entered = world.advance();
      policy.observe_arrivals(k, entered);
      for (EpisodeObserver* o : options.observers) o->on_arrivals(k, entered);
      progress.tick();
    }
  } catch (...) {
    progress.finish();
    if (partial) *partial = measured(world.finish());
    throw;
  }
  progress.finish();
  return measured(world.finish());
}

}  // namespace fleetplay
