// The learned policies' hot path: one GNN decision (every free agent, pickup then move
// network) on the default 42-node map (m = 3) and on the 775-node SF cut (m = 15), one
// batched forward of each network, and online play (rollout with the GNN base) on the
// default map at each demand level; rollout and online play at their defaults side by side.
// The default map uses the committed model of its high demand (models/downtown-3taxis/high)
// when present; the SF cut an untrained network of the default architecture (the time of a
// forward does not depend on the weights).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "config/scenario_config.h"
#include "policy/core_policies.h"
#include "scenario/build_scenario.h"
#include "learn/gnn_policy.h"
#include "learn/city_training.h"
#include "learn/gnn_training.h"
#include "policy/core_policies.h"
#include "policy/greedy.h"
#include "policy/rollout.h"
#include "run/run_episode.h"
#include "decision_states.h"
#include "run/episode.h"
#include "run/world_registry.h"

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
  static const Scenario s = bench_scenario(default_config_path());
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
  static const Scenario s = bench_scenario(config);
  gnn_decisions(bench, s);
}
BENCHMARK(BM_GnnDecisionLargeMap)->Unit(benchmark::kMillisecond);

// The size-independent family: one decision of every free taxi, same weights on every map
// (untrained: the time does not depend on the weights).
void city_decisions(benchmark::State& bench, const Scenario& s) {
  const DemandModel& d = s.demand("high");
  const std::vector<State> states = decision_states(s, d, 7);
  GnnPolicy policy(*s.model, std::make_shared<const GnnModel>(untrained_city_model(*s.graph)), s.taxis, 32, &d, s.epoch_s);
  time_decisions(bench, policy, states);
  bench.counters["states"] = static_cast<double>(states.size());
  bench.counters["taxis"] = s.taxis;
}

const Scenario* sf_scenario(benchmark::State& bench, const char* config, const char* net) {
  if (!std::filesystem::exists(std::string(FLEETPLAY_SOURCE_DIR) + "/build/sf/" + net)) {
    bench.SkipWithError("build/sf/ nets missing: run tools/build_sf_scenarios.sh");
    return nullptr;
  }
  static std::map<std::string, Scenario> loaded;
  auto it = loaded.find(config);
  if (it == loaded.end()) it = loaded.emplace(config, bench_scenario(std::string(FLEETPLAY_SOURCE_DIR) + "/configs/" + config)).first;
  return &it->second;
}

void BM_CityGnnDecisionDefaultMap(benchmark::State& bench) { city_decisions(bench, default_scenario()); }
BENCHMARK(BM_CityGnnDecisionDefaultMap)->Unit(benchmark::kMicrosecond);
void BM_CityGnnDecisionLargeMap(benchmark::State& bench) {
  if (const Scenario* s = sf_scenario(bench, "sf-mission-large.toml", "mission-large.net.xml")) city_decisions(bench, *s);
}
BENCHMARK(BM_CityGnnDecisionLargeMap)->Unit(benchmark::kMillisecond);
void BM_CityGnnDecisionWholeMap(benchmark::State& bench) {
  if (const Scenario* s = sf_scenario(bench, "sf-whole.toml", "whole.net.xml")) city_decisions(bench, *s);
}
BENCHMARK(BM_CityGnnDecisionWholeMap)->Unit(benchmark::kMillisecond);

// One batched forward of each network, as the lookahead calls them: features of the
// benchmark states (agent 0 decided, the others on greedy), Arg states per call.
void network_forward(benchmark::State& bench, bool move) {
  const Scenario& s = default_scenario();
  const std::vector<State> states = decision_states(s, s.demand("high"), 7);
  const std::shared_ptr<const GnnModel> gnn = model_for(s, "high");
  const GnnNetwork& net = move ? gnn->move : gnn->pickup;
  const GcnAdjacency adjacency = gcn_adjacency(*s.graph);
  GnnFeatures features(*s.graph, s.taxis);
  const int batch = static_cast<int>(bench.range(0));
  const FeatureShape& shape = features.shape();
  std::vector<float> node(static_cast<size_t>(batch) * shape.node_values()), global(static_cast<size_t>(batch) * shape.global());
  Controls u(s.taxis);
  for (int b = 0; b < batch; ++b) {
    const State& x = states[b % states.size()];
    GreedyPolicy::decide_all(*s.graph, x, u.data());
    features.compute(x, 0, u.data(), node.data() + static_cast<size_t>(b) * shape.node_values(),
                     global.data() + static_cast<size_t>(b) * shape.global());
  }
  std::vector<float> out(static_cast<size_t>(batch) * net.architecture().outputs);
  GnnNetwork::Workspace ws;
  for (auto _ : bench) {
    net.forward(adjacency, node.data(), global.data(), batch, out.data(), ws);
    benchmark::DoNotOptimize(out.data());
  }
  bench.counters["per_state_us"] =
      benchmark::Counter(static_cast<double>(batch), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void BM_MoveForward(benchmark::State& bench) { network_forward(bench, true); }
void BM_PickupForward(benchmark::State& bench) { network_forward(bench, false); }
BENCHMARK(BM_MoveForward)->Arg(1)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PickupForward)->Arg(1)->Arg(32)->Unit(benchmark::kMicrosecond);

// Online play: threads, samples, lookahead, demand level (0 low, 1 medium, 2 high: the
// states and the model of that level).
void BM_OnlinePlayDefaultMap(benchmark::State& bench) {
  const Scenario& s = default_scenario();
  const std::string level = std::vector<std::string>{"low", "medium", "high"}.at(bench.range(3));
  const DemandModel& d = s.demand(level);
  const std::vector<State> states = decision_states(s, d, 7);
  const PolicyEnv env = policy_env(s, *s.model, d, 1);
  RolloutOptions o;
  o.lookahead_s = 0;  // t steps, whatever the epoch
  o.samples = static_cast<int>(bench.range(1));
  o.lookahead = static_cast<int>(bench.range(2));
  o.threads = static_cast<int>(bench.range(0));
  RolloutPolicy online(env, o, BasePolicy(std::make_unique<GnnPolicy>(*s.model, model_for(s, level), s.taxis), "gnn"));
  time_decisions(bench, online, states);
  bench.counters["traj_steps_per_s"] =
      benchmark::Counter(static_cast<double>(online.stats().steps), benchmark::Counter::kIsRate);
  bench.counters["states"] = static_cast<double>(states.size());
}
BENCHMARK(BM_OnlinePlayDefaultMap)
    ->Args({1, 200, 10, 2})
    ->Args({2, 200, 10, 2})
    ->Args({2, 100, 10, 2})
    ->Args({2, 50, 10, 2})
    ->Args({2, 200, 10, 1})
    ->Args({2, 200, 10, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The policies `fleetplay eval` knows, but SUMO's dispatchers.
const PolicyRegistry& eval_registry() {
  static const PolicyRegistry registry = [] {
    PolicyRegistry r;
    register_core_policies(r);
    register_learned_policies(r);
    return r;
  }();
  return registry;
}

// Rollout and online play as `fleetplay eval` builds them (the registry, every parameter at
// its default, the model world's one-minute epochs, 2 threads) on the same states: the
// decision times the defaults compare at. Policy (0 rollout, 1 online-play at its default,
// the GNN for the first 3 lookahead steps, 2 online-play with the GNN at every step, the
// paper's), demand level.
void BM_AtDefaultsDefaultMap(benchmark::State& bench) {
  const PolicyRegistry& registry = eval_registry();
  const Scenario& s = default_scenario();
  const std::string level = std::vector<std::string>{"low", "medium", "high"}.at(bench.range(1));
  const std::string name = bench.range(0) == 0 ? "rollout" : "online-play";
  const DemandModel& d = s.demand(level);
  PolicyEnv env = policy_env(s, *s.model, d, 2);
  if (bench.range(0) == 2) env.params.set("online-play.gnn_steps", "all");
  const std::unique_ptr<Policy> policy = registry.make(name, env);
  time_decisions(bench, *policy, decision_states(s, d, 7));
  bench.SetLabel(name + (bench.range(0) == 2 ? " gnn_steps=all " : " ") + level);
}
BENCHMARK(BM_AtDefaultsDefaultMap)
    ->ArgsProduct({{0, 1, 2}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// SF large as world sumo plans it (8-s epochs, turns, the lights' waits, its lookahead
// defaults), medium demand, 2 threads: rollout-ce 500 over auction-cover (0) and online play
// over the committed city network (1) as eval builds them, on the same states: "online play
// at no more decision time than rollout-ce" (issue 35) measured in one run. Online play's
// gnn_steps and samples: the second and third arguments (0: its default, 3 and 200).
void BM_AtSumoDefaultsLargeMap(benchmark::State& bench) {
  const PolicyRegistry& registry = eval_registry();
  const std::string dir = std::string(FLEETPLAY_SOURCE_DIR) + "/";
  if (!std::filesystem::exists(dir + "build/sf/mission-large.net.xml")) {
    bench.SkipWithError("build/sf/ nets missing: run tools/build_sf_scenarios.sh");
    return;
  }
  static const Scenario s = [&] {
    ScenarioConfig c = load_scenario_config(dir + "configs/sf-mission-large.toml",
                                            {&registry, {"model", "sumo", "sumo-scenario"},
                                             {"sumo:greedyClosest", "sumo:greedy", "sumo:greedyShared", "sumo:routeExtension"}, {}});
    WorldInfo sumo_planning;  // what world sumo changes, without SUMO
    sumo_planning.adjust = apply_sumo_table;
    sumo_planning.policy_defaults = short_epoch_lookahead_defaults();
    c.params.set("rollout-ce.base", "auction-cover");
    c.params.set("rollout-ce.samples", "500");
    c.params.set("online-play.model", dir + "models/city/sf-mission-large-sumo");
    return build_scenario(for_world(c, sumo_planning, registry));
  }();
  const std::string name = bench.range(0) == 0 ? "rollout-ce" : "online-play";
  const DemandModel& d = s.demand("medium");
  PolicyEnv env = policy_env(s, *s.model, d, 2);
  if (bench.range(1) > 0) env.params.set("online-play.gnn_steps", std::to_string(bench.range(1)));
  if (bench.range(2) > 0) env.params.set("online-play.samples", std::to_string(bench.range(2)));
  const std::unique_ptr<Policy> policy = registry.make(name, env);
  const std::vector<State> states = decision_states(s, d, 7);
  time_all_decisions(bench, *policy, states);  // every state: their decisions differ several-fold
  bench.counters["states"] = static_cast<double>(states.size());
  bench.SetLabel(name);
}
BENCHMARK(BM_AtSumoDefaultsLargeMap)
    ->Args({0, 0, 0})
    ->Args({1, 0, 0})
    ->Args({1, 2, 0})
    ->Args({1, 1, 0})
    ->Args({1, 3, 140})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace fleetplay

BENCHMARK_MAIN();
