#pragma once
// The planning core's policies: greedy, rollout (and its rollout-ce preset), auction, tss,
// oracle. Registered by an explicit call; core_policies() is a registry holding just them
// (tests, and tools that need no SUMO and no torch).
#include "policy/registry.h"

namespace fleetplay {

void register_core_policies(PolicyRegistry& registry);
const PolicyRegistry& core_policies();

}  // namespace fleetplay
