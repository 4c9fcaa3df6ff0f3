// The learned policies' hot path: one GNN decision (every free agent, pickup then move
// network) on the default 42-node map (m = 3) and on the 775-node SF cut (m = 15), and
// online play (rollout with the GNN base) on the default map next to rollout over greedy.
// The default map uses the committed model of its high demand (models/downtown-3taxis/high)
// when present; the SF cut an untrained network of the default architecture (the time of a
// forward does not depend on the weights).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "config/scenario_config.h"
#include "learn/gnn_policy.h"
#include "learn/gnn_training.h"
#include "policy/greedy.h"
#include "policy/rollout.h"
#include "decision_states.h"
#include "run/episode.h"

namespace fleetplay {
namespace {

std::shared_ptr<const GnnModel> model_for(const Scenario& s, const std::string& level) {
  const std::string dir = default_gnn_model_dir(*s.graph, s.taxis, level);
  if (std::filesystem::exists(dir + "/model.toml")) return std::make_shared<const GnnModel>(load_gnn_model(dir));
  return std::make_shared<const GnnModel>(untrained_gnn_model(*s.graph, s.taxis));
}

void gnn_decisions(benchmark::State& bench, const Scenario& s) {
  const DemandModel& d = s.demand("high");
  const std::vector<State> states = decision_states(s, d, 7);
  GnnPolicy policy(*s.model, model_for(s, "high"), s.taxis);
  time_decisions(bench, policy, states);
  bench.counters["states"] = static_cast<double>(states.size());
}

const Scenario& default_scenario() {
  static const Scenario s = build_scenario(load_scenario_config(default_config_path()));
  return s;
}

void BM_GnnDecisionDefaultMap(benchmark::State& bench) { gnn_decisions(bench, default_scenario()); }
BENCHMARK(BM_GnnDecisionDefaultMap)->Unit(benchmark::kMicrosecond);

void BM_GnnDecisionLargeMap(benchmark::State& bench) {
  const std::string config = std::string(FLEETPLAY_SOURCE_DIR) + "/configs/sf-mission-large.toml";
  if (!std::filesystem::exists(std::string(FLEETPLAY_SOURCE_DIR) + "/build/sf/mission-large.net.xml")) {
    bench.SkipWithError("build/sf/mission-large.net.xml missing: run tools/build_sf_scenarios.sh");
    return;
  }
  static const Scenario s = build_scenario(load_scenario_config(config));
  gnn_decisions(bench, s);
}
BENCHMARK(BM_GnnDecisionLargeMap)->Unit(benchmark::kMillisecond);

// Online play with its registered defaults (samples, lookahead), threads = Arg.
void BM_OnlinePlayDefaultMap(benchmark::State& bench) {
  const Scenario& s = default_scenario();
  const DemandModel& d = s.demand("high");
  const std::vector<State> states = decision_states(s, d, 7);
  PolicyEnv env;
  env.model = s.model.get();
  env.demand = &d;
  env.horizon = s.horizon;
  RolloutOptions o;
  o.samples = static_cast<int>(bench.range(1));
  o.lookahead = static_cast<int>(bench.range(2));
  o.threads = static_cast<int>(bench.range(0));
  RolloutPolicy online(env, o, BasePolicy(std::make_unique<GnnPolicy>(*s.model, model_for(s, "high"), s.taxis), "gnn"));
  time_decisions(bench, online, states);
  bench.counters["traj_steps_per_s"] =
      benchmark::Counter(static_cast<double>(online.stats().steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OnlinePlayDefaultMap)
    ->Args({1, 200, 10})
    ->Args({2, 200, 10})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace fleetplay

BENCHMARK_MAIN();
