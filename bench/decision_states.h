#pragma once
// The states the decision benchmarks decide at, and the timing loop over them: those of one greedy episode where a taxi is
// free and a request waits (the expensive decisions).
#include <benchmark/benchmark.h>

#include <vector>

#include "policy/greedy.h"
#include "run/episode.h"

namespace fleetplay {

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

}  // namespace fleetplay
