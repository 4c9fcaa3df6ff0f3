#include "run/sumo_launch.h"

#include <filesystem>

#include "sumo_files/sumocfg.h"
#include "run/ride_edges.h"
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

namespace {

// A user's SUMO configuration as the co-simulation loads it: its additional files from
// copies in `out_dir` (the outputs they declare, e.g. detectors' files, are written
// beside the file that declares them: so there, never into the scenario's folder), plus
// `vtype_file` (fleetplay's taxi type; "" for none) unless the configuration loads it already.
std::vector<std::string> user_config_args(const std::string& sumocfg, const std::string& vtype_file,
                                          const std::string& out_dir) {
  SumoWorldOptions options;
  options.sumocfg = sumocfg;
  options.vtype_file = vtype_file;
  const std::vector<std::string> additional = sumocfg_additional_files(options.sumocfg);
  const std::string copies = out_dir + "/sumo-additional";
  fs::create_directories(copies);
  std::string list;
  bool has_vtype_file = false;
  for (const std::string& f : additional) {
    has_vtype_file = has_vtype_file || (!options.vtype_file.empty() && fs::exists(options.vtype_file) &&
                                        fs::equivalent(f, options.vtype_file));
    const std::string copy = copies + "/" + fs::path(f).filename().string();
    fs::copy_file(f, copy, fs::copy_options::overwrite_existing);
    list += (list.empty() ? "" : ",") + copy;
  }
  if (!has_vtype_file && !options.vtype_file.empty()) list += (list.empty() ? "" : ",") + options.vtype_file;
  std::vector<std::string> args = {"-c", options.sumocfg, "--log", out_dir + "/sumo-log.txt"};
  if (!list.empty()) args.insert(args.end(), {"--additional-files", list});
  return args;
}

}  // namespace

bool sumocfg_loads_routes(const std::string& sumocfg) {
  if (sumocfg.empty() || !fs::exists(sumocfg)) return false;
  try {
    return !sumocfg_files(sumocfg, "route-files").empty();
  } catch (const InputError&) {
    return false;
  }
}

SumoLaunch sumo_launch(const Scenario& scenario, const SumoWorldOptions& options, const std::string& dispatcher,
                       uint64_t seed, const std::string& out_dir) {
  SumoLaunch launch;
  launch.gui = options.gui;
  launch.gui_delay_ms = options.gui_delay_ms;
  launch.gui_quit = options.gui_quit;
  launch.gui_settings = options.gui_settings;
  launch.connect = options.connect;
  if (!options.sumocfg.empty()) launch.args = user_config_args(options.sumocfg, options.vtype_file, out_dir);
  else launch.args = {"-n", scenario.net_path, "-a", options.vtype_file};
  const std::vector<std::string> common = {
      "--device.taxi.dispatch-algorithm", dispatcher,
      "--device.taxi.dispatch-period", std::to_string(scenario.epoch_s),
      "--device.taxi.idle-algorithm", "stop",
      "--seed", std::to_string(seed % 2147483647),
      "--begin", "0", "--step-length", std::to_string(kSumoStep_s),
      "--tripinfo-output", out_dir + "/tripinfo.xml", "--tripinfo-output.write-unfinished", "true",
      "--no-step-log", "true", "--duration-log.disable", "true", "--no-warnings", options.verbose ? "false" : "true"};
  launch.args.insert(launch.args.end(), common.begin(), common.end());
  launch.args.insert(launch.args.end(), options.extra_args.begin(), options.extra_args.end());
  return launch;
}

SumoLaunch sumo_scenario_launch(const std::string& sumocfg, const SumoWorldOptions& options, double epoch_s,
                                 const long* seed, const std::string& out_dir) {
  SumoLaunch launch;
  launch.gui = options.gui;
  launch.gui_delay_ms = options.gui_delay_ms;
  launch.gui_quit = options.gui_quit;
  launch.gui_settings = options.gui_settings;
  launch.connect = options.connect;
  launch.order = options.order;
  if (!options.connect.empty()) return launch;  // the user's SUMO runs with its own options
  launch.args = user_config_args(sumocfg, "", out_dir);
  const bool ours = options.dispatcher == "traci";
  launch.args.insert(launch.args.end(), {"--device.taxi.dispatch-algorithm", options.dispatcher});
  // SUMO's dispatcher runs as often as fleetplay decides, unless the scenario says otherwise
  // (its default, 60 s, would leave each person up to a minute unseen).
  if (!ours && sumocfg_option(sumocfg, "device.taxi.dispatch-period").empty())
    launch.args.insert(launch.args.end(), {"--device.taxi.dispatch-period", std::to_string(epoch_s)});
  // fleetplay's idle taxis stay where they are sent (SUMO's "stop"), whatever the scenario says.
  if (ours) launch.args.insert(launch.args.end(), {"--device.taxi.idle-algorithm", "stop"});
  if (seed) launch.args.insert(launch.args.end(), {"--seed", std::to_string(*seed % 2147483647)});
  const std::vector<std::string> common = {
      "--tripinfo-output", out_dir + "/tripinfo.xml", "--tripinfo-output.write-unfinished", "true",
      "--no-step-log", "true", "--duration-log.disable", "true", "--no-warnings", options.verbose ? "false" : "true"};
  launch.args.insert(launch.args.end(), common.begin(), common.end());
  launch.args.insert(launch.args.end(), options.extra_args.begin(), options.extra_args.end());
  return launch;
}

}  // namespace fleetplay
