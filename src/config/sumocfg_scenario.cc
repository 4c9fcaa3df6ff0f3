#include "config/sumocfg_scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sumo_files/sumocfg.h"
#include "util/input_error.h"

namespace fleetplay {

TaxiScenarioFiles sumocfg_taxi_files(const std::string& sumocfg) {
  return read_taxi_scenario_files(sumocfg_files(sumocfg, "route-files"));
}

ScenarioConfig sumocfg_scenario_config(const std::string& sumocfg, const ScenarioConfig& base,
                                       const std::string& demand_file) {
  namespace fs = std::filesystem;
  const std::string cfg = fs::absolute(sumocfg).lexically_normal().string();
  const TaxiScenarioFiles files = sumocfg_taxi_files(cfg);
  const bool random_taxis = !sumocfg_option(cfg, "device.taxi.probability").empty();
  if (files.taxi_vehicles == 0 && !random_taxis)
    throw InputError(cfg, 0, "the scenario has no taxi: no vehicle or vType of its route files has the parameter "
                             "has.taxi.device=true and it sets no device.taxi.probability; fleetplay dispatches a "
                             "scenario's own taxis");
  if (files.taxi_containers > 0)
    throw InputError(cfg, 0, std::to_string(files.taxi_containers) +
                                 " container(s) of its route files ride a taxi; fleetplay dispatches persons only");
  ScenarioConfig c = base;
  c.path = "";
  c.name = fs::path(cfg).parent_path().filename().string() + "/" + fs::path(cfg).stem().string();
  c.net = sumocfg_net_file(cfg);
  c.sumo.sumocfg = cfg;
  c.world = "sumo-scenario";
  c.epoch_s = base.sumo.epoch_s;
  c.edge_time = base.sumo.edge_time;
  c.turns = base.sumo.turns;
  c.signal_delays = base.sumo.signal_delays;
  // The taxis stop as long as the scenario's types say (SUMO's default: 60 s); fleetplay
  // plans with that and does not change the scenario.
  c.dropoff_s = files.dropoff_s >= 0 ? files.dropoff_s : 60;
  c.taxis = std::max(files.taxi_vehicles, 1);
  const double begin = sumocfg_seconds(cfg, "begin", 0);
  double end = sumocfg_seconds(cfg, "end", -1);
  if (end < 0) end = (files.rides.empty() ? begin : std::max(begin, files.rides.back().depart_s)) + kScenarioTail_s;
  if (end <= begin) throw InputError(cfg, 0, "its end (" + std::to_string(end) + " s) is not after its begin");
  c.horizon = std::max(1, static_cast<int>(std::ceil((end - begin) / c.epoch_s - 1e-9)));
  c.demand_file = demand_file.empty() ? "" : fs::absolute(demand_file).string();
  c.demand_levels.clear();
  c.synthetic_requests_per_hour.clear();
  c.synthetic_order.clear();
  c.online_demand = demand_file.empty();
  return c;
}

}  // namespace fleetplay
