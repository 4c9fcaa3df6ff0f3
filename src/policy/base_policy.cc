#include "policy/base_policy.h"

#include <algorithm>

#include "util/input_error.h"

namespace fleetplay {

BasePolicy::BasePolicy(std::unique_ptr<Policy> policy, const std::string& name)
    : policy_(std::move(policy)), name_(name) {
  if (!policy_ || !policy_->clone())
    throw InputError("policy '" + name + "' cannot serve as a base policy (it is clairvoyant or not deterministic)");
}

BasePolicy BasePolicy::copy() const { return BasePolicy(policy_->clone(), name_); }

void Policy::decide_batch(const State* const* states, int n, Rng& rng, Control* out) {
  for (int i = 0; i < n; ++i) {
    decide(*states[i], rng, batch_controls_);
    const size_t m = states[i]->agents.size();
    batch_controls_.resize(m);
    std::copy(batch_controls_.begin(), batch_controls_.end(), out);
    out += m;
  }
}

}  // namespace fleetplay
