#pragma once
#include <string>

namespace fleetplay {
// The version of the linked libsumo ("SUMO 1.15.0").
std::string linked_sumo_version();
}  // namespace fleetplay
