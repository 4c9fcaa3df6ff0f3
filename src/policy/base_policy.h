#pragma once
// A policy as the rollout's lookahead uses it (the base policy mu of Sec. III-A): one
// independent copy per lookahead thread, and batched calls, one per level of the tree of
// sampled futures. Any registered policy whose clone() gives a copy can be one (rollout.base=NAME);
// such policies are deterministic, so the fixed stream handed to them changes nothing.
#include <memory>
#include <string>

#include "policy/policy.h"

namespace fleetplay {

class BasePolicy {
 public:
  // Throws InputError when `policy` cannot serve as a base policy (its clone() is null).
  BasePolicy(std::unique_ptr<Policy> policy, const std::string& name);
  BasePolicy copy() const;
  const std::string& name() const { return name_; }
  int preferred_batch() const { return policy_->preferred_batch(); }
  // Looks up the policy's fused step for `model` (Policy::fused_step), kept by copies.
  void bind(const PlanningModel& model) { fused_ = policy_->fused_step(model); }
  // The bound fused step; nullptr: controls(), then PlanningModel::step.
  Policy::FusedStep fused_step() const { return fused_; }

  void controls(const State& state, Control* out) {
    const State* one = &state;
    policy_->decide_batch(&one, 1, rng_, out);
  }
  // states[i]'s controls in out[i*m .. i*m+m).
  void controls(const State* const* states, int n, Control* out) { policy_->decide_batch(states, n, rng_, out); }

 private:
  std::unique_ptr<Policy> policy_;
  std::string name_;
  Policy::FusedStep fused_ = nullptr;
  Rng rng_{0};
};

}  // namespace fleetplay
