#pragma once
// The states the decision benchmarks decide at, and the timing loop over them: those of one greedy episode where a taxi is
// free and a request waits (the expensive decisions).
#include <benchmark/benchmark.h>

#include <vector>

#include "config/scenario_config.h"
#include "policy/core_policies.h"
#include "policy/greedy.h"
#include "run/episode.h"
#include "scenario/build_scenario.h"

namespace fleetplay {

// A scenario file as the benchmarks read it: the planning core's policies (files also name
// learned ones and SUMO's dispatchers, which are not checked here).
inline Scenario bench_scenario(const std::string& path) {
  return build_scenario(load_scenario_config(
      path, {&core_policies(),
             {"model", "sumo", "sumo-scenario"},
             {"sumo:greedyClosest", "sumo:greedy", "sumo:greedyShared", "sumo:routeExtension"},
             {"gnn", "online-play", "switching"}}));
}

inline std::vector<State> decision_states(const Scenario& s, const DemandModel& d, uint64_t seed) {
  const EpisodeDraw draw = draw_episode(s, d, seed);
  State x = initial_state(draw.taxi_nodes);
  std::vector<State> out;
  Controls u(s.taxis);
  for (int k = 0; k < s.horizon; ++k) {
    bool free = false;
    for (const Agent& a : x.agents) free = free || a.available();
    if (free && !x.outstanding.empty()) out.push_back(x);
    GreedyPolicy::decide_all(*s.graph, x, u.data());
    s.model->step(x, u, draw.arrivals[k]);
  }
  return out;
}

// One decision per benchmark iteration, cycling through `states`.
inline void time_decisions(benchmark::State& bench, Policy& policy, const std::vector<State>& states) {
  Rng rng(1);
  Controls u;
  size_t i = 0;
  for (auto _ : bench) {
    policy.decide(states[i++ % states.size()], rng, u);
    benchmark::DoNotOptimize(u.data());
  }
}

// One pass over every state per benchmark iteration, for decisions whose cost varies much
// from state to state (iterations of time_decisions would each time cover another subset):
// `decision_s` is the mean over the states.
inline void time_all_decisions(benchmark::State& bench, Policy& policy, const std::vector<State>& states) {
  Rng rng(1);
  Controls u;
  for (auto _ : bench)
    for (const State& x : states) {
      policy.decide(x, rng, u);
      benchmark::DoNotOptimize(u.data());
    }
  bench.counters["decision_s"] = benchmark::Counter(static_cast<double>(states.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace fleetplay
