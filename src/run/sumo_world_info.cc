// World "sumo" as the registry knows it: its options from the scenario's [sumo] table and
// the command's settings, its regime's defaults, SUMO's own dispatchers.
#include <filesystem>

#include "policy/rollout_options.h"
#include "run/sumo_launch.h"
#include "run/sumo_world.h"
#include "util/data_dir.h"

namespace fleetplay {
namespace fs = std::filesystem;

SumoWorldOptions sumo_world_options(const ScenarioConfig& config) {
  SumoWorldOptions o;
  o.bridge = config.sumo.bridge;
  o.sumocfg = config.sumo.sumocfg;
  o.vtype_file = config.sumo.vtype_file;
  o.vtype = config.sumo.vtype;
  // Unset: street times follow SUMO's where there is traffic to follow (docs/decisions.md),
  // free flow on an otherwise empty net.
  o.refresh_edge_times_s = config.sumo.refresh_edge_times_s >= 0 ? config.sumo.refresh_edge_times_s
                           : sumocfg_loads_routes(config.sumo.sumocfg) ? kBackgroundRefresh_s
                                                                        : 0.0;
  return o;
}

std::vector<WorldDispatcher> sumo_dispatchers() {
  const std::pair<const char*, const char*> algorithms[] = {
      {"greedyClosest", "SUMO's dispatcher: the reservation with the shortest travel time to pickup first"},
      {"greedy", "SUMO's dispatcher: reservations in order, each to the closest free taxi"},
      {"greedyShared", "SUMO's greedy dispatcher with ride sharing"},
      {"routeExtension", "SUMO's dispatcher extending taxi routes with reservations on the way"}};
  std::vector<WorldDispatcher> d;
  for (const auto& [algorithm, summary] : algorithms) d.push_back({std::string("sumo:") + algorithm, algorithm, summary});
  return d;
}

SumoWorldOptions sumo_world_options(const ScenarioConfig& config, const WorldSettings& s) {
  SumoWorldOptions o = sumo_world_options(config);
  if (!s.bridge.empty()) o.bridge = s.bridge;
  if (s.gui || !s.connect.empty()) o.bridge = "traci";
  if (!s.dispatcher.empty()) o.dispatcher = s.dispatcher;
  o.gui = s.gui;
  o.gui_delay_ms = s.gui_delay_ms;
  o.gui_quit = s.gui_quit;
  if (s.gui) o.gui_settings = (fs::path(data_dir()) / "sumo_scenarios" / "fleetplay.view.xml").string();
  o.screenshot = s.screenshot;
  o.screenshot_s = s.screenshot_s;
  o.connect = s.connect;
  o.order = s.order;
  o.out_dir = s.out_dir;
  o.verbose = s.verbose;
  return o;
}

void register_sumo_world(WorldRegistry& registry) {
  WorldInfo w;
  w.name = "sumo";
  w.summary = "SUMO moves the taxis (its [sumo] epochs, free-flow street times, turns and lights); fleetplay places "
              "the taxis and injects the requests";
  w.simulator = true;
  w.thread_safe = false;  // libsumo holds one simulation per process
  w.dispatchers = sumo_dispatchers();
  w.policy_defaults = short_epoch_lookahead_defaults();
  w.adjust = apply_sumo_table;
  w.make = [](const Scenario& scenario, const ScenarioConfig& config, const WorldSettings& s) -> std::unique_ptr<World> {
    return std::make_unique<SumoWorld>(scenario, sumo_world_options(config, s));
  };
  registry.add(std::move(w));
}

}  // namespace fleetplay
