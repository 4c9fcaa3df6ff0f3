// Rollout decision latency, the paper's hot path: one-agent-at-a-time rollout on the
// default 42-node map (m = 3, 5000 trajectories x t = 10, greedy base) and the
// certainty-equivalent rollout on the ~800-node SF cut (m = 15, 2000 trajectories, auction
// base; built by tools/build_sf_scenarios.sh, skipped when absent), and on the whole SF
// extract (1652 nodes, m = 100, 500 trajectories, over auction and over auction-cover: the
// operator's scale of issue 39). The decisions are taken at states of a greedy episode where
// taxis are free and requests wait.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <thread>

#include "config/scenario_config.h"
#include "policy/core_policies.h"
#include "scenario/build_scenario.h"
#include "policy/auction.h"
#include "policy/cover_targets.h"
#include "policy/greedy.h"
#include "policy/rollout.h"
#include "decision_states.h"
#include "run/episode.h"

namespace fleetplay {
namespace {

void run_decisions(benchmark::State& bench, const Scenario& s, const DemandModel& d, RolloutOptions o,
                   const BasePolicy& base, size_t max_states = 0, bool every_state = false) {
  std::vector<State> states = decision_states(s, d, 7);
  if (max_states > 0 && states.size() > max_states) states.resize(max_states);
  PolicyEnv env;
  env.model = s.model.get();
  env.demand = &d;
  env.horizon = s.horizon;
  o.threads = static_cast<int>(bench.range(0));
  RolloutPolicy rollout(env, o, base);
  if (every_state)
    time_all_decisions(bench, rollout, states);
  else
    time_decisions(bench, rollout, states);
  bench.counters["traj_steps_per_s"] =
      benchmark::Counter(static_cast<double>(rollout.stats().steps), benchmark::Counter::kIsRate);
  bench.counters["states"] = static_cast<double>(states.size());
}

// Threads, demand level (0 low, 1 medium, 2 high).
void BM_RolloutDefaultMap(benchmark::State& bench) {
  static const Scenario s = bench_scenario(default_config_path());
  RolloutOptions o;  // 5000 x 10, the paper's
  const std::string level = std::vector<std::string>{"low", "medium", "high"}.at(bench.range(1));
  run_decisions(bench, s, s.demand(level), o, BasePolicy(std::make_unique<GreedyPolicy>(*s.model), "greedy"));
}
BENCHMARK(BM_RolloutDefaultMap)
    ->Args({1, 2})
    ->Args({2, 2})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RolloutCeLargeMap(benchmark::State& bench) {
  const std::string config = std::string(FLEETPLAY_SOURCE_DIR) + "/configs/sf-mission-large.toml";
  const std::string net = std::string(FLEETPLAY_SOURCE_DIR) + "/build/sf/mission-large.net.xml";
  if (!std::filesystem::exists(net)) {
    bench.SkipWithError("build/sf/mission-large.net.xml missing: run tools/build_sf_scenarios.sh");
    return;
  }
  static const Scenario s = bench_scenario(config);
  RolloutOptions o;
  o.samples = 2000;
  o.futures = Futures::kCertaintyEquivalent;
  o.agents = static_cast<int>(bench.range(1));  // rollout.agents: 0 every free taxi
  // Every state each iteration: their decisions take 0.1-3 s, so a cycle through a few of
  // them says little.
  run_decisions(bench, s, s.demand("high"), o, BasePolicy(std::make_unique<AuctionPolicy>(*s.graph), "auction"), 0,
                true);
}
// Threads, rollout.agents (0: every free taxi decided).
BENCHMARK(BM_RolloutCeLargeMap)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 4})
    ->Args({2, 4})
    ->Args({1, 6})
    ->Args({2, 6})
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// Threads, base (0 auction, 1 auction-cover); medium demand, the first 10 decision states.
void BM_RolloutCeWholeMap(benchmark::State& bench) {
  const std::string config = std::string(FLEETPLAY_SOURCE_DIR) + "/configs/sf-whole.toml";
  if (!std::filesystem::exists(std::string(FLEETPLAY_SOURCE_DIR) + "/build/sf/whole.net.xml")) {
    bench.SkipWithError("build/sf/whole.net.xml missing: run tools/build_sf_scenarios.sh");
    return;
  }
  static const Scenario s = bench_scenario(config);
  const DemandModel& d = s.demand("medium");
  RolloutOptions o;
  o.samples = 500;
  o.futures = Futures::kCertaintyEquivalent;
  BasePolicy base = bench.range(1) == 0
                        ? BasePolicy(std::make_unique<AuctionPolicy>(*s.graph), "auction")
                        : BasePolicy(std::make_unique<AuctionPolicy>(*s.graph, cover_targets(*s.graph, d.pickup, s.taxis)),
                                     "auction-cover");
  run_decisions(bench, s, d, o, base, 10);
}
BENCHMARK(BM_RolloutCeWholeMap)->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace fleetplay

BENCHMARK_MAIN();
