#pragma once
// Where the repository's data is (configs/, nets/, models/, sumo_scenarios/):
// $FLEETPLAY_DATA_DIR, else the source tree the program was built from.
#include <string>

namespace fleetplay {

std::string data_dir();

}  // namespace fleetplay
