#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/registries.h"
#include "graph/street_graph.h"
#include "run/report.h"
#include "util/input_error.h"

namespace fleetplay {

Command add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Write DIR/report.md with pictures for an evaluation's (or a run's) --out folder: "
                                           "table, wait distributions, waits by hour, a map of long waits, decision times");
  auto results = std::make_shared<std::string>();
  auto config = std::make_shared<std::string>();
  auto net = std::make_shared<std::string>();
  cmd->add_option("--results", *results, "the folder eval --out (or run --out) wrote: results.csv, requests.csv")->required();
  cmd->add_option("--config", *config, "the scenario it ran (its net draws the map; default: the embedded downtown grid)");
  cmd->add_option("--net", *net, "the SUMO network for the map instead of the scenario's");
  return [=] {
    if (!config->empty() && !net->empty()) throw InputError("--config and --net both name the map: give one");
    const std::string net_path =
        !net->empty() ? *net : load_scenario_config(config->empty() ? default_config_path() : *config, fleetplay_vocabulary()).net;
    const StreetGraph graph = load_street_graph(net_path);
    const ReportOutcome r = write_report(*results, &graph);
    for (const std::string& note : r.notes) std::fprintf(stderr, "fleetplay: report: %s\n", note.c_str());
    std::printf("wrote %s with %zu pictures in %s/report/\n", r.page.c_str(), r.pictures.size(), results->c_str());
    return 0;
  };
}

}  // namespace fleetplay
