#pragma once
// A Scenario from a scenario file's configuration: the street graph, the planning model and
// the demand models.
#include "config/scenario_config.h"
#include "scenario/scenario.h"

namespace fleetplay {

// Throws InputError naming the file (and the scenario key that named it) that fails.
Scenario build_scenario(const ScenarioConfig& config);

}  // namespace fleetplay
