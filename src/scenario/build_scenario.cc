#include "scenario/build_scenario.h"

#include <filesystem>
#include <stdexcept>

#include "demand/online_demand.h"
#include "sumo_files/sumocfg.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

// An error in a file the scenario names also says which scenario named it, and how.
template <class Read>
auto named_by(const ScenarioConfig& c, const char* key, Read&& read) {
  try {
    return read();
  } catch (const InputError& e) {
    if (c.path.empty()) throw;
    throw InputError(std::string(e.what()) + " (" + key + " of " + c.path + ")");
  }
}

}  // namespace

Scenario build_scenario(const ScenarioConfig& c) {
  Scenario s;
  s.name = c.name;
  s.net_path = c.net;
  s.taxis = c.taxis;
  s.horizon = c.horizon;
  s.epoch_s = c.epoch_s;
  s.params = c.params;
  GraphOptions options;
  options.edge_time = c.edge_time;
  options.epoch_s = c.epoch_s;
  options.vehicle_class = c.vehicle_class;
  options.min_kept_fraction = c.min_kept_fraction;
  options.turns = c.turns;
  options.signal_delays = c.signal_delays;
  // SUMO runs the lights' programs of the configuration's additional files where they
  // replace the net's (Bologna's "utopia" programs: other cycles than its net's). A missing
  // configuration is world sumo's error (check_sumo_inputs), not the graph's.
  if (c.signal_delays && !c.sumo.sumocfg.empty() && c.sumo.light_programs == "loaded-last" &&
      std::filesystem::exists(c.sumo.sumocfg))
    options.signal_program_files = named_by(c, "sumo.sumocfg", [&] { return sumocfg_additional_files(c.sumo.sumocfg); });
  auto graph = std::make_shared<StreetGraph>(named_by(c, "scenario.net", [&] { return load_street_graph(c.net, options); }));
  s.graph = graph;
  s.dropoff_s = c.dropoff_s;
  s.max_wait_min = c.max_wait_min;
  s.abandon_cost_min = c.abandon_cost_min >= 0 ? c.abandon_cost_min : c.max_wait_min;
  s.plan_max_wait = c.plan_max_wait;
  s.model = std::make_shared<PlanningModel>(*graph, dropoff_epochs(c.dropoff_s, c.epoch_s),
                                            s.plan_max_wait ? abandonment(s) : Abandonment{});
  if (!c.demand_file.empty()) {
    std::vector<DemandModel> all = named_by(c, "demand.file", [&] { return read_demand_file(c.demand_file, *graph); });
    // Every model of the file can be asked for by name (--demand h07); the levels are the
    // ones run and eval use by default.
    for (auto& m : all) {
      try {
        s.demands.push_back(rescale_epoch(m, c.epoch_s));
      } catch (const std::invalid_argument& e) {
        throw InputError(c.demand_file, 0, e.what());
      }
    }
    for (const auto& level : c.demand_levels)
      s.demand(level);  // throws for a level the file lacks
    s.levels = c.demand_levels;
  }
  if (c.online_demand) s.demands.push_back(OnlineDemand(graph->num_nodes(), c.epoch_s, c.max_per_epoch).model());
  for (const auto& level : c.synthetic_order) {
    const double rate = c.synthetic_requests_per_hour.at(level);
    const double mean = rate * c.epoch_s / 3600.0;
    if (mean >= c.max_per_epoch)
      throw InputError(c.path, 0, "demand level '" + level + "': " + std::to_string(rate) +
                                      " requests per hour exceed max_per_epoch per epoch");
    s.demands.push_back(synthetic_demand(*graph, rate, c.epoch_s, c.max_per_epoch, level));
  }
  return s;
}

}  // namespace fleetplay
