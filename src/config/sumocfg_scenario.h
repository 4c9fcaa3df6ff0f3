#pragma once
// The scenario of a SUMO user's own configuration, with no scenario file of fleetplay's: the
// street graph from its net, its taxis and persons its own (read from its route files), the
// horizon from its begin and end, and the demand either learnt online or a demand file's.
#include <string>

#include "config/scenario_config.h"
#include "sumo_files/taxi_rides.h"

namespace fleetplay {

// `base` gives what the configuration cannot: the [sumo] settings (epoch, turns, lights, the
// bridge), the policies' parameters and the seed (the embedded default's, or a scenario
// file's). `demand_file` "": learnt online. InputError names the configuration and what it
// lacks: a net, any taxi (no vehicle or vType with has.taxi.device, no
// device.taxi.probability), or persons fleetplay can serve (containers that ride taxis are
// refused: fleetplay dispatches persons).
ScenarioConfig sumocfg_scenario_config(const std::string& sumocfg, const ScenarioConfig& base,
                                       const std::string& demand_file);
// What the configuration's route files say about taxis.
TaxiScenarioFiles sumocfg_taxi_files(const std::string& sumocfg);

// How long past the last person's departure a configuration without an end runs at most
// (the episode ends earlier once every person has arrived).
constexpr double kScenarioTail_s = 7200;

}  // namespace fleetplay
