#include <cstdlib>
#include <filesystem>

#include "sumo/sumo_bridge.h"
#include "util/input_error.h"

namespace fleetplay {

std::unique_ptr<SumoBridge> make_sumo_bridge(const std::string& kind) {
  if (kind == "libsumo") return make_libsumo_bridge();
  if (kind == "traci") return make_traci_bridge();
  throw InputError("unknown bridge '" + kind + "' (expected libsumo or traci)");
}

std::string ensure_sumo_home() {
  const char* home = std::getenv("SUMO_HOME");
  if (home && *home) {
    if (!std::filesystem::exists(std::string(home) + "/data/xsd"))
      throw InputError("SUMO_HOME=" + std::string(home) + " holds no SUMO data (data/xsd missing): set it to SUMO's folder, e.g. /usr/share/sumo");
    return home;
  }
  if (std::filesystem::exists("/usr/share/sumo/data/xsd")) {
    setenv("SUMO_HOME", "/usr/share/sumo", 1);
    return "/usr/share/sumo";
  }
  throw InputError("SUMO_HOME is not set and /usr/share/sumo is missing: install the Debian packages sumo and sumo-tools");
}

}  // namespace fleetplay
