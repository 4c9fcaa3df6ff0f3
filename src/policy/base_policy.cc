#include "policy/base_policy.h"

#include "util/input_error.h"

namespace fleetplay {

BasePolicy::BasePolicy(std::unique_ptr<Policy> policy, const std::string& name)
    : policy_(std::move(policy)), name_(name) {
  if (!policy_ || !policy_->clone())
    throw InputError("policy '" + name + "' cannot serve as a base policy (it is clairvoyant or not deterministic)");
}

BasePolicy BasePolicy::copy() const {
  BasePolicy c(policy_->clone(), name_);
  c.fused_ = fused_;
  return c;
}

}  // namespace fleetplay
