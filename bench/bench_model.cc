// Model-world speed: greedy decisions plus planning-model steps per second on the default
// map (the inner loop of every Monte-Carlo lookahead).
#include <benchmark/benchmark.h>

#include "config/scenario_config.h"
#include "decision_states.h"
#include "policy/core_policies.h"
#include "scenario/build_scenario.h"
#include "model/arrivals.h"
#include "policy/greedy.h"

namespace fleetplay {
namespace {

const Scenario& default_scenario() {
  static const Scenario s = bench_scenario(default_config_path());
  return s;
}

// One greedy decision + one model step, with sampled arrivals, in a 60-epoch episode loop.
void BM_GreedyStep(benchmark::State& bench, const char* level) {
  const Scenario& s = default_scenario();
  const DemandModel& demand = s.demand(level);
  Rng rng(1);
  std::vector<int32_t> starts;
  for (int l = 0; l < s.taxis; ++l) starts.push_back(rng.below(s.graph->num_nodes()));
  const State start = initial_state(starts);
  State state = start;
  state.outstanding.reserve(256);
  Controls controls(s.taxis);
  std::vector<Request> arrivals;
  arrivals.reserve(16);
  for (auto _ : bench) {
    if (state.time == s.horizon) state = start;
    GreedyPolicy::decide_all(*s.graph, state, controls.data());
    arrivals.clear();
    sample_arrivals(demand, rng, arrivals);
    benchmark::DoNotOptimize(s.model->step(state, controls, arrivals));
  }
  bench.SetItemsProcessed(bench.iterations());
  bench.SetLabel(std::string(level) + ", 42 nodes, 3 taxis");
}
BENCHMARK_CAPTURE(BM_GreedyStep, low, "low");
BENCHMARK_CAPTURE(BM_GreedyStep, medium, "medium");
BENCHMARK_CAPTURE(BM_GreedyStep, high, "high");

}  // namespace
}  // namespace fleetplay

BENCHMARK_MAIN();
