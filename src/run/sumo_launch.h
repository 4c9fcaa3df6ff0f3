#pragma once
// How the co-simulation starts SUMO: the files it loads, the taxi device under our
// dispatcher ("traci") or SUMO's own, the outputs the metrics are read from.
#include <cstdint>
#include <string>

#include "scenario/scenario.h"
#include "run/sumo_world.h"
#include "sumo/sumo_bridge.h"

namespace fleetplay {

// Throws InputError naming the configuration, net or taxi type file that is missing.
void check_sumo_inputs(const Scenario& scenario, const SumoWorldOptions& options);

// Whether a SUMO configuration loads route files (vehicles of its own: background traffic).
// False for a configuration that cannot be read (check_sumo_inputs says why).
bool sumocfg_loads_routes(const std::string& sumocfg);

// SUMO's command line for one episode writing its outputs (tripinfo.xml, SUMO's log, the
// outputs a user's configuration declares) into `out_dir`.
SumoLaunch sumo_launch(const Scenario& scenario, const SumoWorldOptions& options, const std::string& dispatcher,
                       uint64_t seed, const std::string& out_dir);

// SUMO's command line for one episode of a user's own scenario (`sumocfg` as it is): its
// fleet and persons, dispatched by options.dispatcher ("traci": fleetplay), writing
// tripinfo.xml into `out_dir`; SUMO's --seed only when `seed` is given. With
// options.connect, nothing: the user's SUMO is running already.
SumoLaunch sumo_scenario_launch(const std::string& sumocfg, const SumoWorldOptions& options, double epoch_s,
                                 const long* seed, const std::string& out_dir);

}  // namespace fleetplay
