// fleetplay: taxi fleet dispatch by multiagent rollout on SUMO street maps. The program
// itself, for both mains: fleetplay (main.cc) and fleetplay-mpi (mpi_farm.cc).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/commands.h"
#include "learn/torch_runtime.h"
#include "sumo/sumo_version.h"
#include "util/input_error.h"
#include "util/interrupt.h"

int fleetplay_main(int argc, char** argv) {
  using namespace fleetplay;
  CLI::App app{"fleetplay — dispatch a fleet of autonomous taxis on a SUMO street map by multiagent rollout.\n"
               "Without a subcommand, `fleetplay run` is run on the embedded default scenario."};
  app.require_subcommand(0, 1);
  bool version = false;
  app.add_flag("--version", version, "print the versions of fleetplay, SUMO and libtorch");
  // Every subcommand: `fleetplay --help` lists them in this order; without one, run.
  const std::vector<Command (*)(CLI::App&)> commands = {
      add_run_command,    add_eval_command,       add_graph_command,  add_import_map_command,
      add_import_trips_command, add_demand_command, add_check_routes_command, add_gen_data_command,
      add_train_command,  add_models_command,     add_report_command, add_sweep_command,
      add_dispatch_command, add_reference_command};
  std::vector<std::pair<CLI::App*, Command>> subcommands;
  for (auto add : commands) {
    Command command = add(app);
    subcommands.emplace_back(app.get_subcommands([](CLI::App*) { return true; }).back(), std::move(command));
  }
  set_command_line(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  // For the test that keeps the README's commands valid: options checked, nothing run.
  if (std::getenv("FLEETPLAY_PARSE_ONLY")) return 0;
  try {
    if (version) {
      std::printf("fleetplay 0.1\n%s\n%s\n", linked_sumo_version().c_str(), init_torch_runtime(0).c_str());
      return 0;
    }
    for (const auto& [sub, command] : subcommands)
      if (sub->parsed()) return command();
    return subcommands.front().second();  // run
  } catch (const Interrupted&) {
    std::fprintf(stderr, "fleetplay: interrupted\n");
    return interrupted_exit_code();
  } catch (const InputError& e) {
    std::fprintf(stderr, "fleetplay: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fleetplay: error: %s\n", e.what());
    return 1;
  }
}
