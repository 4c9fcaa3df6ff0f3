#pragma once
// The paper's base policy (Sec. IV-C): every available taxi moves towards its nearest
// outstanding request and picks it up when standing on it, without coordination between
// taxis (two may chase the same request). Only boarding is exclusive: a taxi does not try
// to board a request an earlier taxi boards in the same epoch.
// Ties: the nearer request, then the older one; moves follow the graph's deterministic
// next hop.
#include "policy/policy.h"

namespace fleetplay {

// Greedy's look at the waiting requests from `node` (dist: its row of travel times): how many
// wait there, and the nearest other one (its index, -1 if none; the older wins ties). One
// pass without early exit: keys are distance - 1 unsigned, so the 0 of a request here never
// wins and one compare tests 0 < d < best.
struct GreedyScan {
  int at_node = 0;
  int nearest = -1;
};
inline GreedyScan greedy_scan(const int32_t* dist, int32_t node, const Request* requests, size_t n) {
  GreedyScan s;
  uint32_t best_key = static_cast<uint32_t>(StreetGraph::kUnreachable) - 1u;
  for (size_t i = 0; i < n; ++i) {
    const int32_t p = requests[i].pickup;
    s.at_node += p == node;
    const uint32_t key = static_cast<uint32_t>(dist[p]) - 1u;
    if (key < best_key) {
      best_key = key;
      s.nearest = static_cast<int>(i);
    }
  }
  return s;
}

class GreedyPolicy : public Policy {
 public:
  explicit GreedyPolicy(const PlanningModel& model) : g_(&model.graph()) {}
  void decide(const State& state, Rng& rng, Controls& out) override;
  std::unique_ptr<Policy> clone() const override { return std::make_unique<GreedyPolicy>(*this); }
  void decide_batch(const State* const* states, int n, Rng& rng, Control* out) override;
  // greedy_step (policy/greedy_step.h) where it covers the model.
  FusedStep fused_step(const PlanningModel& model) const override;

  // The greedy control of agent l, given the controls of the agents before it (earlier[0..l)):
  // it does not try to board a request they board.
  static Control control_for(const StreetGraph& g, const State& state, int l, const Control* earlier);
  // Every agent's control without a virtual call (tests, benchmarks).
  static void decide_all(const StreetGraph& g, const State& state, Control* out);

 private:
  const StreetGraph* g_;
};

}  // namespace fleetplay
