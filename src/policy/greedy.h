#pragma once
// The paper's base policy (Sec. IV-C): every available taxi moves towards its nearest
// outstanding request and picks it up when standing on it, without coordination between
// taxis (two may chase the same request). Only boarding is exclusive: a taxi does not try
// to board a request an earlier taxi boards in the same epoch.
// Ties: the nearer request, then the older one; moves follow the graph's deterministic
// next hop.
#include "policy/policy.h"

namespace fleetplay {

class GreedyPolicy : public Policy {
 public:
  explicit GreedyPolicy(const PlanningModel& model) : g_(&model.graph()) {}
  void decide(const State& state, Rng& rng, Controls& out) override;
  std::unique_ptr<Policy> clone() const override { return std::make_unique<GreedyPolicy>(*this); }
  void decide_batch(const State* const* states, int n, Rng& rng, Control* out) override;

  // The greedy control of agent l, given the controls of the agents before it (earlier[0..l)):
  // it does not try to board a request they board.
  static Control control_for(const StreetGraph& g, const State& state, int l, const Control* earlier);
  // Every agent's control without a virtual call (tests, benchmarks).
  static void decide_all(const StreetGraph& g, const State& state, Control* out);

 private:
  const StreetGraph* g_;
};

}  // namespace fleetplay
