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
  explicit GreedyPolicy(const PlanningModel& model) : model_(&model) {}
  void decide(const State& state, Rng& rng, Controls& out) override;
  // The greedy control of one agent, given how many requests at its node are already
  // being boarded by earlier agents.
  static Control control_for(const StreetGraph& g, const State& state, int l, int boarded_here);
  // decide() without the virtual call, for the rollout hot path.
  static void decide_all(const StreetGraph& g, const State& state, Control* out);

 private:
  const PlanningModel* model_;
};

}  // namespace fleetplay
