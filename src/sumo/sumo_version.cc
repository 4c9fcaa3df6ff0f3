#include "sumo/sumo_version.h"

#include <libsumo/libsumo.h>

namespace fleetplay {
std::string linked_sumo_version() { return libsumo::Simulation::getVersion().second; }
}  // namespace fleetplay
