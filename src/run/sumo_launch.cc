#include "run/sumo_launch.h"

#include <filesystem>

#include "util/input_error.h"

namespace fleetplay {
namespace fs = std::filesystem;

void check_sumo_inputs(const Scenario& scenario, const SumoWorldOptions& options) {
  if (!options.sumocfg.empty() && !fs::exists(options.sumocfg))
    throw InputError(options.sumocfg, 0, "cannot open the SUMO configuration");
  if (options.sumocfg.empty() && !fs::exists(scenario.net_path))
    throw InputError(scenario.net_path, 0, "cannot open the SUMO network");
  if (options.sumocfg.empty() && !fs::exists(options.vtype_file))
    throw InputError(options.vtype_file, 0, "cannot open the taxi type file");
}

SumoLaunch sumo_launch(const Scenario& scenario, const SumoWorldOptions& options, const std::string& dispatcher,
                       uint64_t seed, const std::string& tripinfo_path) {
  SumoLaunch launch;
  launch.gui = options.gui;
  launch.connect = options.connect;
  if (!options.sumocfg.empty()) launch.args = {"-c", options.sumocfg};
  else launch.args = {"-n", scenario.net_path, "-a", options.vtype_file};
  const std::vector<std::string> common = {
      "--device.taxi.dispatch-algorithm", dispatcher,
      "--device.taxi.dispatch-period", std::to_string(scenario.epoch_s),
      "--device.taxi.idle-algorithm", "stop",
      "--seed", std::to_string(seed % 2147483647),
      "--begin", "0", "--step-length", "1",
      "--tripinfo-output", tripinfo_path, "--tripinfo-output.write-unfinished", "true",
      "--no-step-log", "true", "--duration-log.disable", "true", "--no-warnings", options.verbose ? "false" : "true"};
  launch.args.insert(launch.args.end(), common.begin(), common.end());
  launch.args.insert(launch.args.end(), options.extra_args.begin(), options.extra_args.end());
  return launch;
}

}  // namespace fleetplay
