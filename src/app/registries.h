#pragma once
// Every policy and world the fleetplay program offers, assembled by explicit registration
// calls: the planning core's policies, the learned ones, the model world and the SUMO world
// (with SUMO's own dispatchers).
#include <string>
#include <vector>

#include "config/scenario_config.h"
#include "policy/registry.h"
#include "run/world_registry.h"

namespace fleetplay {

const PolicyRegistry& fleetplay_policies();
const WorldRegistry& fleetplay_worlds();
// What a scenario file may name: those policies and worlds, and the worlds' dispatchers.
ConfigVocabulary fleetplay_vocabulary();

// switching.* parameters change the network of a policy that declares a `switching` option
// (gnn, online-play) or of the switching policy; for runs of other policies only they would
// do nothing: InputError then (a user asking for switching must get it).
void refuse_unused_switching_params(const PolicyParams& params, const std::vector<std::string>& policies);

// --param POLICY.KEY=VALUE for a policy the run does not use (neither one of `policies` nor
// a base policy one of them names, e.g. rollout.base=auction) would do nothing: InputError.
// Only the command line's: a scenario file's [policies.*] tables serve many runs.
void refuse_unused_params(const std::vector<std::string>& assignments, const PolicyParams& params,
                          const std::vector<std::string>& policies);

}  // namespace fleetplay
