#include "run/episode.h"

#include <algorithm>
#include <chrono>

#include "model/arrivals.h"
#include "policy/registry.h"

namespace fleetplay {

EpisodeDraw draw_episode(const Scenario& scenario, const DemandModel& demand, uint64_t seed) {
  Rng world(mix_seed(seed, 0x776f726c64ull));  // "world"
  EpisodeDraw draw;
  const int n = scenario.graph->num_nodes();
  for (int l = 0; l < scenario.taxis; ++l) draw.taxi_nodes.push_back(static_cast<int32_t>(world.below(n)));
  draw.arrivals.resize(scenario.horizon);
  int32_t next_id = 0;
  for (int k = 0; k < scenario.horizon; ++k) {
    sample_arrivals(demand, world, draw.arrivals[k]);
    for (auto& r : draw.arrivals[k]) {
      r.id = next_id++;
      r.arrival = k;
    }
  }
  return draw;
}

EpisodeResult run_model_episode(const Scenario& scenario, const DemandModel& demand,
                                const std::string& policy_name, uint64_t seed, int policy_threads) {
  return run_model_episode(scenario, demand, draw_episode(scenario, demand, seed), policy_name, seed, policy_threads);
}

EpisodeResult run_model_episode(const Scenario& scenario, const DemandModel& demand, const EpisodeDraw& draw,
                                const std::string& policy_name, uint64_t seed, int policy_threads) {
  PolicyEnv env;
  env.model = scenario.model.get();
  env.demand = &demand;
  env.horizon = scenario.horizon;
  env.epoch_s = scenario.epoch_s;
  env.params = scenario.params;
  env.threads = policy_threads;
  std::unique_ptr<Policy> policy = make_policy(policy_name, env);
  Rng policy_rng(mix_seed(seed, 0x706f6c696379ull));  // "policy"

  State state = initial_state(draw.taxi_nodes);
  policy->begin_episode(state);
  if (policy->wants_foresight()) policy->set_foresight({draw.arrivals});

  EpisodeResult result;
  Controls controls;
  std::vector<PickupEvent> pickups;
  double decision_ms_total = 0;
  for (int k = 0; k < scenario.horizon; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    policy->decide(state, policy_rng, controls);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    decision_ms_total += ms;
    result.decision_ms_max = std::max(result.decision_ms_max, ms);
    controls.resize(state.agents.size());
    pickups.clear();
    result.total_wait_epochs += scenario.model->step(state, controls, draw.arrivals[k], &pickups);
    result.requests += static_cast<int>(draw.arrivals[k].size());
    for (const auto& p : pickups) {
      ++result.served;
      result.waits.push_back(state.time - 1 - p.request.arrival);
    }
  }
  for (const auto& r : state.outstanding) result.waits.push_back(scenario.horizon - r.arrival);
  result.decision_ms_mean = scenario.horizon > 0 ? decision_ms_total / scenario.horizon : 0;
  const double minutes = scenario.epoch_s / 60.0;
  result.total_wait_min = result.total_wait_epochs * minutes;
  for (int w : result.waits) result.waits_min.push_back(w * minutes);
  return result;
}

}  // namespace fleetplay
