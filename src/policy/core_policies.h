#pragma once
// The planning core's policies: greedy, rollout (and its rollout-ce preset), auction (and
// auction-cover), tss, oracle. Registered by an explicit call; core_policies() is a
// registry holding just them (tests, and tools that need no SUMO and no torch).
#include <memory>
#include <string>

#include "policy/registry.h"
#include "policy/rollout.h"

namespace fleetplay {

// The rollout-type policy `name` over `base`, its options read by `table` (the one `name`
// was registered with).
std::unique_ptr<Policy> make_rollout(const PolicyEnv& env, const std::string& name, const BasePolicy& base,
                                     const OptionTable<RolloutOptions>& table);
// rollout's and rollout-ce's option tables (their presets' defaults).
const OptionTable<RolloutOptions>& rollout_table();
const OptionTable<RolloutOptions>& rollout_ce_table();

void register_core_policies(PolicyRegistry& registry);
const PolicyRegistry& core_policies();

}  // namespace fleetplay
