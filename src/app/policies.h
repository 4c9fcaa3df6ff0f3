#pragma once
// Every policy the fleetplay program offers, assembled by explicit registration calls: the
// planning core's, SUMO's own dispatchers (world sumo), and the learned ones as they come.
#include <memory>
#include <string>

#include "policy/registry.h"
#include "run/scenario.h"
#include "run/sumo_world.h"

namespace fleetplay {

const PolicyRegistry& fleetplay_policies();

// switching.* parameters make gnn and online-play adaptive; for runs of other policies only
// they would do nothing: InputError then (a user asking for switching must get it).
void refuse_unused_switching_params(const PolicyParams& params, const std::vector<std::string>& policies);

// --param POLICY.KEY=VALUE for a policy the run does not use (neither one of `policies` nor
// a base policy one of them names, e.g. rollout.base=auction) would do nothing: InputError.
// Only the command line's: a scenario file's [policies.*] tables serve many runs.
void refuse_unused_params(const std::vector<std::string>& assignments, const PolicyParams& params,
                          const std::vector<std::string>& policies);

// The world `name` ("model" or "sumo") of `scenario`; throws InputError for another name.
std::unique_ptr<World> make_world(const std::string& name, const Scenario& scenario, const SumoWorldOptions& sumo);

}  // namespace fleetplay
