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
  const Command run = add_run_command(app);
  const Command eval = add_eval_command(app);
  const Command graph = add_graph_command(app);
  const Command import_map = add_import_map_command(app);
  const Command import_trips = add_import_trips_command(app);
  const Command demand = add_demand_command(app);
  const Command check_routes = add_check_routes_command(app);
  const Command gen_data = add_gen_data_command(app);
  const Command train = add_train_command(app);
  const Command models = add_models_command(app);
  const Command report = add_report_command(app);
  const Command sweep = add_sweep_command(app);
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
    if (app.got_subcommand("eval")) return eval();
    if (app.got_subcommand("graph")) return graph();
    if (app.got_subcommand("import-map")) return import_map();
    if (app.got_subcommand("import-trips")) return import_trips();
    if (app.got_subcommand("demand")) return demand();
    if (app.got_subcommand("check-routes")) return check_routes();
    if (app.got_subcommand("gen-data")) return gen_data();
    if (app.got_subcommand("train")) return train();
    if (app.got_subcommand("models")) return models();
    if (app.got_subcommand("report")) return report();
    if (app.got_subcommand("sweep")) return sweep();
    return run();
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
