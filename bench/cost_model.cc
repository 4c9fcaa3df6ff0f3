// The cost model of issue 39: one decision's time as a function of the fleet m, the waiting
// requests R and the map's junctions n, each varied alone on synthetic states (seeded): m
// taxis at random junctions, every other one free and the rest busy for 1-10 epochs,
// R requests waiting at random junctions; the lookahead's futures one request an epoch on
// average, uniform over the junctions (the same on every map, so that n alone changes). Policies: the auction (one assignment), greedy, and
// rollout-ce over the auction with S trajectories x t = 10 (its time is linear in S: the
// output is per 100 trajectories). tools/cost_model.py fits the exponents and draws the
// log-log charts (BENCHMARKS.md).
//   Args: map (0 default grid, 1 SF small, 2 SF large, 3 SF whole), m, R, policy (0 auction,
//   1 greedy, 2 rollout-ce).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>

#include "decision_states.h"
#include "policy/auction.h"
#include "policy/greedy.h"
#include "policy/rollout.h"
#include "demand/categorical.h"
#include "util/rng.h"

namespace fleetplay {
namespace {

constexpr int kSamples = 40;  // rollout-ce trajectories per candidate, kept small for m = 80

const char* const kConfigs[] = {"configs/default.toml", "configs/sf-mission-small.toml",
                                "configs/sf-mission-large.toml", "configs/sf-whole.toml"};

const Scenario* map_scenario(int map) {
  static std::map<int, std::unique_ptr<Scenario>> built;
  auto& s = built[map];
  if (!s) {
    const std::string path = std::string(FLEETPLAY_SOURCE_DIR) + "/" + kConfigs[map];
    try {
      s = std::make_unique<Scenario>(bench_scenario(path));
    } catch (const std::exception&) {
      return nullptr;  // an SF net not built (tools/build_sf_scenarios.sh)
    }
  }
  return s.get();
}

// Eight states of m taxis and R waiting requests on the map, drawn with `seed`.
std::vector<State> synthetic_states(const StreetGraph& g, int m, int r, uint64_t seed) {
  Rng rng(seed);
  std::vector<State> states(8);
  for (State& x : states) {
    x.time = 0;
    x.agents.resize(m);
    for (int l = 0; l < m; ++l) {
      Agent& a = x.agents[l];
      a.node = static_cast<int32_t>(rng.below(g.num_nodes()));
      if (l % 2 == 1) {
        a.tau = 1 + static_cast<int32_t>(rng.below(10));
        a.dropoff = a.node;
      }
    }
    for (int q = 0; q < r; ++q)
      x.outstanding.push_back(Request{q, static_cast<int32_t>(rng.below(g.num_nodes())),
                                      static_cast<int32_t>(rng.below(g.num_nodes())), 0});
    x.next_request_id = r;
  }
  return states;
}

void BM_Decision(benchmark::State& bench) {
  const int map = static_cast<int>(bench.range(0)), m = static_cast<int>(bench.range(1)),
            r = static_cast<int>(bench.range(2)), policy = static_cast<int>(bench.range(3));
  const Scenario* s = map_scenario(map);
  if (!s) {
    bench.SkipWithError("the map's net is missing: run tools/build_sf_scenarios.sh");
    return;
  }
  const int n = s->graph->num_nodes();
  DemandModel d;
  d.name = "uniform";
  d.epoch_s = s->epoch_s;
  d.eta = Categorical({0.25, 0.5, 0.25});
  d.pickup = Categorical(std::vector<double>(n, 1.0 / n));
  d.dropoff = Categorical(std::vector<double>(n, 1.0 / n));
  const std::vector<State> states = synthetic_states(*s->graph, m, r, 7);
  PolicyEnv env;
  env.model = s->model.get();
  env.demand = &d;
  env.horizon = 1000;
  std::unique_ptr<Policy> p;
  if (policy == 0) p = std::make_unique<AuctionPolicy>(*s->graph);
  if (policy == 1) p = std::make_unique<GreedyPolicy>(*s->model);
  if (policy == 2) {
    RolloutOptions o;
    o.samples = kSamples;
    o.threads = 1;
    o.futures = Futures::kCertaintyEquivalent;
    p = std::make_unique<RolloutPolicy>(env, o, BasePolicy(std::make_unique<AuctionPolicy>(*s->graph), "auction"));
  }
  time_decisions(bench, *p, states);
  bench.counters["n"] = n;
  bench.counters["samples"] = policy == 2 ? kSamples : 0;
}

// m at R = m on SF large; R at m = 15 on SF large; n at m = R = 15 over the four maps.
void Grid(benchmark::internal::Benchmark* b) {
  for (int policy : {0, 1, 2}) {
    for (int m : {5, 10, 15, 20, 40, 80}) b->Args({2, m, m, policy});
    for (int r : {5, 10, 20, 40, 80}) b->Args({2, 15, r, policy});  // R = 15: the m sweep's
    for (int map : {0, 1, 3}) b->Args({map, 15, 15, policy});        // SF large: the m sweep's
  }
}
BENCHMARK(BM_Decision)->Apply(Grid)->Unit(benchmark::kMicrosecond)->MinTime(0.3);

}  // namespace
}  // namespace fleetplay

BENCHMARK_MAIN();
