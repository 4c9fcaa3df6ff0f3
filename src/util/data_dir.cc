#include "util/data_dir.h"

#include <cstdlib>

#ifndef FLEETPLAY_DATA_DIR
#define FLEETPLAY_DATA_DIR "."
#endif

namespace fleetplay {

std::string data_dir() {
  if (const char* dir = std::getenv("FLEETPLAY_DATA_DIR")) return dir;
  return FLEETPLAY_DATA_DIR;
}

}  // namespace fleetplay
