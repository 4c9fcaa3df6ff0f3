// The in-process bridge: libsumo. One simulation per process (start/close may repeat).
#include <libsumo/libsumo.h>

#include <cstdlib>

#include "sumo/sumo_bridge.h"

namespace API = libsumo;
#define BRIDGE_CLASS LibsumoBridge
#define BRIDGE_NAME "libsumo"
#include "sumo/bridge_impl.inc"

namespace fleetplay {

void LibsumoBridge::start(const SumoLaunch& launch) {
  if (!launch.connect.empty() || launch.gui)
    throw SumoError("the libsumo bridge runs SUMO in-process: use --bridge traci for --gui or a remote SUMO");
  std::vector<std::string> cmd = {"sumo"};
  cmd.insert(cmd.end(), launch.args.begin(), launch.args.end());
  guarded("starting SUMO (libsumo)", [&] { API::Simulation::start(cmd); });
  running_ = true;
}

void LibsumoBridge::after_close() {}

std::unique_ptr<SumoBridge> make_libsumo_bridge() { return std::make_unique<LibsumoBridge>(); }

}  // namespace fleetplay
