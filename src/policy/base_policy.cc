#include "policy/base_policy.h"

#include "policy/greedy.h"
#include "util/input_error.h"

namespace fleetplay {

BasePolicy::BasePolicy(std::unique_ptr<Policy> policy, const std::string& name)
    : policy_(std::move(policy)), name_(name) {
  if (!policy_ || !policy_->clone())
    throw InputError("policy '" + name + "' cannot serve as a base policy (it is clairvoyant or not deterministic)");
  greedy_ = dynamic_cast<const GreedyPolicy*>(policy_.get()) != nullptr;
}

BasePolicy BasePolicy::copy() const { return BasePolicy(policy_->clone(), name_); }

}  // namespace fleetplay
