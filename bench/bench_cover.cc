// Sending the auction's idle taxis to the cover spots (auction-cover's second half, which a
// rollout over it runs at every step of every trajectory): the whole SF extract, as many
// spots as taxis (100, or an operator's 500), 95% of them idle at random nodes, one of them
// moved to another node before each call (so that CoverAssignment's memo does not answer;
// the lookahead's typical call, which it repairs from a remembered answer), or every one of
// them (BM_CoverAssignment/N/0: the cost of solving), against the plain scan (spots x
// taxis) it replaced.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <vector>

#include "policy/cover_assignment.h"
#include "policy/cover_targets.h"
#include "scenario/build_scenario.h"
#include "decision_states.h"
#include "util/rng.h"

namespace fleetplay {
namespace {

struct CoverCase {
  const Scenario* scenario = nullptr;
  std::vector<int32_t> spots;
  std::vector<int32_t> taxi_nodes;
};

// The next call's idle taxis: one of them elsewhere.
void move_one(const CoverCase& c, std::vector<int32_t>& nodes, Rng& rng) {
  nodes[rng.below(static_cast<uint32_t>(nodes.size()))] = static_cast<int32_t>(rng.below(c.scenario->graph->num_nodes()));
}

// fleet: 100 (the scenario's) or 500.
const CoverCase* whole_map_case(int fleet) {
  if (!std::filesystem::exists(std::string(FLEETPLAY_SOURCE_DIR) + "/build/sf/whole.net.xml")) return nullptr;
  static const Scenario s = bench_scenario(std::string(FLEETPLAY_SOURCE_DIR) + "/configs/sf-whole.toml");
  auto make = [](int m) {
    CoverCase out;
    out.scenario = &s;
    out.spots = cover_targets(*s.graph, s.demand("medium").pickup, m);
    Rng rng(3);
    out.taxi_nodes.resize(m * 95 / 100);
    for (int32_t& v : out.taxi_nodes) v = static_cast<int32_t>(rng.below(s.graph->num_nodes()));
    return out;
  };
  static const CoverCase c100 = make(100), c500 = make(500);
  return fleet == 500 ? &c500 : &c100;
}

// range(1): taxis moved before each call, 1 (repaired) or 0 for every one (solved).
void BM_CoverAssignment(benchmark::State& bench) {
  const CoverCase* c = whole_map_case(static_cast<int>(bench.range(0)));
  if (!c) return bench.SkipWithError("build/sf/whole.net.xml missing: run tools/build_sf_scenarios.sh");
  CoverAssignment cover(*c->scenario->graph, c->spots);
  std::vector<int32_t> taken, nodes = c->taxi_nodes;
  const size_t moved = bench.range(1) > 0 ? static_cast<size_t>(bench.range(1)) : nodes.size();
  Rng rng(4);
  for (auto _ : bench) {
    for (size_t i = 0; i < moved; ++i) move_one(*c, nodes, rng);
    cover.assign(nodes.data(), static_cast<int>(nodes.size()), taken);
    benchmark::DoNotOptimize(taken.data());
  }
}
BENCHMARK(BM_CoverAssignment)->Args({100, 1})->Args({500, 1})->Args({100, 0})->Args({500, 0});

// The plain scan: spot by spot over every taxi, distances from the spots' table.
void BM_CoverPlainScan(benchmark::State& bench) {
  const CoverCase* c = whole_map_case(static_cast<int>(bench.range(0)));
  if (!c) return bench.SkipWithError("build/sf/whole.net.xml missing: run tools/build_sf_scenarios.sh");
  const StreetGraph& g = *c->scenario->graph;
  const size_t k = c->spots.size();
  std::vector<int32_t> to_spot(static_cast<size_t>(g.num_nodes()) * k);
  for (int v = 0; v < g.num_nodes(); ++v)
    for (size_t s = 0; s < k; ++s) to_spot[v * k + s] = g.distance(v, c->spots[s]);
  std::vector<int32_t> taken;
  std::vector<uint8_t> sent;
  std::vector<int32_t> nodes = c->taxi_nodes;
  Rng rng(4);
  for (auto _ : bench) {
    move_one(*c, nodes, rng);
    const int f = static_cast<int>(nodes.size());
    sent.assign(f, 0);
    taken.clear();
    for (size_t s = 0; s < k && static_cast<int>(s) < f; ++s) {
      int best = -1;
      int32_t best_d = 0;
      for (int t = 0; t < f; ++t) {
        if (sent[t]) continue;
        const int32_t d = to_spot[static_cast<size_t>(nodes[t]) * k + s];
        if (best < 0 || d < best_d) best = t, best_d = d;
      }
      sent[best] = 1;
      taken.push_back(best);
    }
    benchmark::DoNotOptimize(taken.data());
  }
}
BENCHMARK(BM_CoverPlainScan)->Arg(100)->Arg(500);

}  // namespace
}  // namespace fleetplay

BENCHMARK_MAIN();
