#pragma once
// The `fleetplay` subcommands. Each registers its options on a CLI11 app and returns the
// function that runs it (exit code).
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <functional>
#include <string>

#include "config/scenario_config.h"
#include "scenario/build_scenario.h"

namespace fleetplay {

using Command = std::function<int()>;

// The program's arguments as main received them (worker processes re-use them).
const std::vector<std::string>& command_line();
void set_command_line(int argc, char** argv);

Command add_run_command(CLI::App& app);
Command add_eval_command(CLI::App& app);
Command add_graph_command(CLI::App& app);
Command add_import_map_command(CLI::App& app);
Command add_import_trips_command(CLI::App& app);
Command add_demand_command(CLI::App& app);
Command add_check_routes_command(CLI::App& app);
Command add_gen_data_command(CLI::App& app);
Command add_train_command(CLI::App& app);
Command add_models_command(CLI::App& app);
Command add_report_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_dispatch_command(CLI::App& app);
Command add_reference_command(CLI::App& app);
// The Markdown of `fleetplay reference`.
std::string configuration_reference();

// For the test that keeps the README's commands valid (FLEETPLAY_CHECK_ONLY set): run and
// eval check their options, scenario and policies, then stop before the work.
inline bool check_only() { return std::getenv("FLEETPLAY_CHECK_ONLY") != nullptr; }

// "a,b,,c" -> {a, b, c}: the items of a list option, empty ones dropped.
std::vector<std::string> split_nonempty(const std::string& s, char separator);

// "greedy, rollout, ..." with one-line summaries and their keys, and the worlds' own
// dispatchers, for --help.
std::string policy_help();
// --world: one of the registered worlds, their summaries in its help after `what`.
CLI::Option* add_world_option(CLI::App& cmd, std::string& world, const std::string& what);

// Options shared by run and eval: --config, --sumocfg, --seed, --taxis, --horizon, --param.
struct ScenarioOptions {
  std::string config;
  std::string sumocfg;       // a SUMO user's scenario (world sumo-scenario)
  std::string demand_file;   // with sumocfg: the demand it plans with ("" = learnt online)
  long seed = -1;
  int taxis = 0, horizon = 0;
  double max_wait_min = -1;
  bool unplanned_max_wait = false;
  std::vector<std::string> params;
  std::vector<std::string> sets;  // scenario-file keys, TABLE.KEY=VALUE
  void add_to(CLI::App& cmd);
  // --sumocfg, for the commands that can run a user's scenario.
  void add_sumocfg_to(CLI::App& cmd);
  // Loads the config (the embedded default when none is given) and applies overrides.
  ScenarioConfig load() const;
  // That, as world `world` runs it (for_world).
  ScenarioConfig load_for(const std::string& world) const;
};

}  // namespace fleetplay
