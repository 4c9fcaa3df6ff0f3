#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/run_command.h"
#include "app/registries.h"
#include "demand/cabspotting.h"
#include "demand/hourly_demand.h"
#include "run/demand_schedule.h"
#include "run/evaluation.h"
#include "run/fleet_writer.h"
#include "run/hourly_report.h"
#include "run/replay.h"
#include "run/requests_writer.h"
#include "run/results_writer.h"
#include "run/run_episode.h"
#include "run/switches_writer.h"
#include "sumo/sumo_bridge.h"
#include "util/input_error.h"
#include "util/interrupt.h"
#include "util/output_dir.h"
#include "util/progress.h"

namespace fleetplay {
namespace {

// A number of minutes as a person writes it: 5, 2.5.
std::string minutes_text(double min) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", min);
  return buf;
}

}  // namespace

void add_run_options(CLI::App& cmd, RunOptions& o) {
  o.scenario.add_to(cmd);
  o.scenario.add_sumocfg_to(cmd);
  cmd.add_option("--replay", o.replay, "replay real trips (trips.csv of import-trips) as the requests instead of sampling");
  cmd.add_option("--replay-start", o.replay_start, "local start of the replayed window, \"YYYY-MM-DD HH:MM\"");
  cmd.add_option("--replay-hours", o.replay_hours,
                  "with --replay: how long to replay, in hours (e.g. 24 for a whole day; default: the scenario's horizon)")
      ->check(CLI::Range(1.0 / 60, 24.0 * 366));
  o.utc_offset_option = cmd.add_option("--utc-offset", o.utc_offset, "local time minus UTC in hours for --replay-start (San Francisco 2008: -7)");
  cmd.add_option("--write-routes", o.routes,
                  "also write the episode's taxis and requests as a SUMO route file, for SUMO alone to serve");
  cmd.add_option("--policy", o.policy,
                  "dispatch policy (default: the scenario's run.policy; greedy for a --sumocfg without --config), or a world's own dispatcher:" + policy_help());
  cmd.add_option("--demand", o.demand,
                  "demand level (default: medium if the scenario has it, else its first); with --sumocfg, what the "
                  "lookahead plans with: online (learnt from the reservations so far, the default) or a demand file "
                  "(fleetplay demand --from-routes; its model of the hour)");
  cmd.add_option("--demand-schedule", o.schedule,
                  "demand that changes during the run, \"MINUTE:LEVEL,...\" (e.g. \"0:low,30:high\"); policies plan "
                  "with the first piece's model");
  add_world_option(cmd, o.world, "what moves the taxis (default: run.world)");
  cmd.add_option("--bridge", o.bridge, "world sumo: libsumo (in-process) or traci (a separate sumo); default: sumo.bridge")
      ->check(CLI::IsMember({"libsumo", "traci"}));
  cmd.add_flag("--gui", o.gui, "show the run live in sumo-gui (through TraCI; implies world sumo)");
  o.gui_delay_option = cmd.add_option("--gui-delay", o.gui_delay, "with --gui: milliseconds per simulated second (default 50: 20x real time)")
      ->check(CLI::Range(0, 100000));
  cmd.add_flag("--gui-quit", o.gui_quit, "with --gui: close sumo-gui at the end (default: it stays open until closed)");
  cmd.add_option("--gui-screenshot", o.screenshot, "with --gui: save a PNG of sumo-gui's view (TraCI's gui.screenshot)");
  cmd.add_option("--gui-screenshot-at", o.screenshot_min, "with --gui-screenshot: the simulated minute (default: half way)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--connect", o.connect, "use a running SUMO server at host:port (TraCI; implies world sumo)");
  cmd.add_flag("--verbose", o.verbose, "log SUMO warnings and teleports");
  cmd.add_option("--out", o.out, "folder for results.csv (one row) and SUMO's outputs (tripinfo.xml)");
  cmd.add_option("--compare", o.compare,
                 "also run these policies or world dispatchers on the very same taxis and requests and print their "
                 "waits beside the run's: none, or POLICY,...; default: the world's first own dispatcher (world "
                 "sumo: sumo:greedyClosest), none elsewhere");
}

int run_command(RunOptions o) {
  handle_interrupts();
  if (!o.scenario.sumocfg.empty() && !o.demand.empty() && o.demand != "online") o.scenario.demand_file = o.demand;
  ScenarioConfig loaded = o.scenario.load();
  // An option that would do nothing is refused: the run must be what the user asked for.
  const WorldRegistry& worlds = fleetplay_worlds();
  const bool needs_simulator = o.gui || !o.connect.empty();
  const WorldInfo* simulator = worlds.first_simulator();
  const WorldInfo& world_info = worlds.get(!o.world.empty()                     ? o.world
                                           : needs_simulator && simulator && !worlds.get(loaded.world).simulator
                                               ? simulator->name
                                               : loaded.world);
  const std::string& world_name = world_info.name;
  auto refuse_unless = [](bool ok, const std::string& what) {
    if (!ok) throw InputError(what);
  };
  if (!o.scenario.sumocfg.empty() && world_name != loaded.world)
    throw InputError("--sumocfg runs a SUMO user's scenario in world " + loaded.world + ", not --world " + world_name);
  if (world_info.own_demand) {
    refuse_unless(o.replay.empty() && o.schedule.empty() && o.routes.empty(),
                  "--replay, --demand-schedule and --write-routes make requests; world " + world_name +
                      " serves the scenario's own persons");
    refuse_unless(o.scenario.taxis == 0, "--taxis sets fleetplay's fleet; world " + world_name + " has the scenario's own");
  }
  if (!world_info.simulator) {
    const std::string not_here = ": it needs a world with a simulator (" + (simulator ? simulator->name : std::string("none")) +
                                 "), not --world " + world_name;
    refuse_unless(!o.gui, "--gui shows SUMO" + not_here);
    refuse_unless(o.connect.empty(), "--connect joins a SUMO server" + not_here);
    refuse_unless(o.bridge.empty(), "--bridge chooses how to talk to SUMO" + not_here);
    refuse_unless(!o.verbose, "--verbose logs SUMO's warnings and teleports" + not_here);
  }
  refuse_unless(o.gui || (!o.gui_quit && (!o.gui_delay_option || o.gui_delay_option->count() == 0) && o.screenshot.empty()),
                "--gui-delay, --gui-quit and --gui-screenshot go with --gui");
  refuse_unless(!o.screenshot.empty() || o.screenshot_min < 0, "--gui-screenshot-at goes with --gui-screenshot");
  refuse_unless(!o.replay.empty() || o.replay_start.empty(), "--replay-start goes with --replay");
  refuse_unless(!o.replay.empty() || o.replay_hours == 0, "--replay-hours goes with --replay");
  refuse_unless(!o.replay.empty() || (!o.utc_offset_option || o.utc_offset_option->count() == 0), "--utc-offset goes with --replay");
  refuse_unless(o.replay_hours == 0 || o.scenario.horizon == 0, "--replay-hours and --horizon both set the length: give one");
  if (o.replay_hours > 0) loaded.horizon = std::max(1, static_cast<int>(std::lround(o.replay_hours * 3600.0 / loaded.epoch_s)));
  refuse_unless(o.replay.empty() || !o.replay_start.empty(), "--replay needs --replay-start \"YYYY-MM-DD HH:MM\"");
  refuse_unless(o.schedule.empty() || o.demand.empty(), "--demand-schedule and --demand both choose the demand: give one");
  refuse_unless(o.schedule.empty() || o.replay.empty(),
                "--demand-schedule samples requests, --replay replays real ones: give one");
  // The replayed window's local start, and its time of day (the clock of proactive
  // switching's forecast, unless given).
  int y = 0, mo = 0, day = 0, h = 0, mi = 0;
  if (!o.replay.empty() && std::sscanf(o.replay_start.c_str(), "%d-%d-%d %d:%d", &y, &mo, &day, &h, &mi) != 5)
    throw InputError("--replay-start expects \"YYYY-MM-DD HH:MM\", got '" + o.replay_start + "'");
  const double replay_clock_s = h * 3600.0 + mi * 60.0;
  if (!o.replay.empty() && loaded.params.has("switching.forecast") && !loaded.params.has("switching.clock_h"))
    loaded.params.set("switching.clock_h", replay_clock_s / 3600.0);
  const ScenarioConfig config = for_world(loaded, world_info, fleetplay_policies());
  const std::string policy_name = o.policy.empty() ? config.policy : o.policy;
  const bool simulated = world_info.simulator;
  const PolicyRegistry& registry = fleetplay_policies();
  check_controllers({policy_name}, registry, worlds, world_info);
  refuse_unused_switching_params(config.params, {policy_name});
  refuse_unused_params(o.scenario.params, config.params, {policy_name});
  const Scenario scenario = build_scenario(config);
  std::string level = !o.schedule.empty() ? o.schedule : o.scenario.demand_file.empty() ? o.demand : std::string();
  if (level == "online" && world_info.own_demand) level.clear();
  if (level.empty()) {
    const auto names = scenario.demand_names();
    level = std::find(names.begin(), names.end(), "medium") != names.end() ? "medium" : names.front();
  }
  const DemandSchedule demand_schedule = parse_demand_schedule(level, scenario);
  level = demand_schedule.label;
  const DemandModel& d = demand_schedule.first();
  const uint64_t seed = episode_seed(config.seed, 0);
  EpisodeDraw draw = draw_for(world_info, scenario, demand_schedule, seed);
  if (!o.replay.empty()) {
    char date[16];
    std::snprintf(date, sizeof date, "%04d-%02d-%02d", y, mo, day);
    const double start = local_midnight(date, o.utc_offset) + replay_clock_s;
    draw = replay_draw(scenario, read_trips_csv(o.replay, scenario.graph->num_nodes()), start, seed);
  }
  if (!o.routes.empty()) write_sumo_routes(o.routes, scenario, draw, config.sumo.vtype);
  const int threads = std::max(1u, std::thread::hardware_concurrency());
  WorldSettings settings;
  settings.bridge = o.bridge;
  settings.gui = o.gui;
  settings.gui_delay_ms = o.gui_delay;
  settings.gui_quit = o.gui_quit;
  if (!o.screenshot.empty()) {
    settings.screenshot = std::filesystem::absolute(o.screenshot).string();
    settings.screenshot_s = o.screenshot_min >= 0 ? o.screenshot_min * 60.0 : scenario.horizon * scenario.epoch_s / 2;
  }
  settings.connect = o.connect;
  settings.order = o.order;
  settings.tripinfo = o.tripinfo;
  settings.out_dir = o.out;
  settings.verbose = o.verbose;
  settings.seed_simulator = o.scenario.seed >= 0;  // a scenario of its own keeps its SUMO seed unless asked
  if (o.verbose) std::fprintf(stderr, "sumo: logging SUMO's warnings, teleports and every control not carried out (--verbose)\n");
  const std::string bridge_name = o.gui || !o.connect.empty() ? "traci" : !o.bridge.empty() ? o.bridge : config.sumo.bridge;
  Controller controller = make_controller(world_info, registry, policy_name, scenario, config, settings,
                                          [&](const World& w) { return policy_env(scenario, w, d, threads); });
  // What runs beside it on the same requests (checked before the run starts).
  std::vector<std::string> compared;
  if (o.compare == "default") {
    if (!world_info.dispatchers.empty() && o.connect.empty() && !o.gui) compared = {world_info.dispatchers.front().name};
  } else if (o.compare != "none") {
    compared = split_nonempty(o.compare, ',');
    check_controllers(compared, registry, worlds, world_info);
    refuse_unless(o.connect.empty(), "--compare runs the same requests again: a SUMO of --connect runs once");
  }
  if (check_only()) return 0;
  EpisodeOptions episode;
  episode.seed = seed;
  // Runs over two simulated hours report every hour (requests, memory, wall time).
  HourlyReport hourly(scenario.epoch_s, o.replay.empty() ? -1 : replay_clock_s, stdout);
  if (scenario.horizon * scenario.epoch_s > 2 * 3600.0) episode.observers.push_back(&hourly);
  episode.progress = Progress::stderr_is_terminal();  // an epoch counter for long runs
  if (!o.out.empty()) create_output_dir(o.out);
  EpisodeResult r;
  int exit_code = 0;
  try {
    r = run_episode(*controller.world, *controller.policy, draw, episode, &r);
  } catch (const SumoError& e) {
    std::fprintf(stderr, "fleetplay: SUMO failed during the run: %s\n", e.what());
    exit_code = 1;  // what was measured so far is still reported and written
  } catch (const Interrupted&) {
    std::fprintf(stderr, "fleetplay: interrupted; what was measured until then follows\n");
    exit_code = interrupted_exit_code();
  }
  const ResultRow row = make_row(scenario.name, world_name, level, policy_name, 0, seed, r);
  std::printf("scenario   %s (%d nodes, %d edges), world %s%s\n", scenario.name.c_str(), scenario.graph->num_nodes(),
              scenario.graph->num_edges(), world_name.c_str(),
              simulated ? (" through " + bridge_name + (o.gui ? " + sumo-gui" : "")).c_str() : "");
  if (world_info.own_demand)
    std::printf("fleet      the scenario's own taxis, at most %d epochs of %.0f s (to its end)\n", scenario.horizon,
                scenario.epoch_s);
  else
    std::printf("fleet      %d taxis, horizon %d epochs of %.0f s\n", scenario.taxis, scenario.horizon, scenario.epoch_s);
  if (demand_schedule.changes()) {
    std::printf("demand     schedule");
    for (const auto& piece : demand_schedule.pieces)
      std::printf(" %s from minute %g (%.1f requests/hour)", piece.demand->name.c_str(), piece.start_min,
                  piece.demand->requests_per_hour());
    std::printf("\n");
  } else if (world_info.own_demand) {
    std::printf("demand     the scenario's persons; planned with %s\n",
                config.online_demand ? "the demand learnt from their reservations so far"
                                     : ("the models of " + config.demand_file + " (the hour's)").c_str());
  } else {
    std::printf("demand     %s: %.1f requests/hour expected\n", level.c_str(), d.requests_per_hour());
  }
  std::printf("policy     %s, seed %llu (episode seed %llu)\n", policy_name.c_str(),
              static_cast<unsigned long long>(config.seed), static_cast<unsigned long long>(seed));
  std::printf("requests   %d, served %d (%.0f%%)%s%s\n", r.requests, r.served,
              r.requests ? 100.0 * r.served / r.requests : 100.0,
              scenario.max_wait_min > 0
                  ? (", " + std::to_string(r.abandoned) + " left after waiting " + minutes_text(scenario.max_wait_min) + " min" + (scenario.plan_max_wait ? "" : " (not planned for)")).c_str()
                  : "",
              r.rejected ? (", " + std::to_string(r.rejected) + " rejected (SUMO cannot serve them: see the warnings)").c_str() : "");
  std::printf("wait       total %.1f min, mean %.2f min, p90 %.2f min per request\n", row.total_wait_min,
              row.mean_wait_min, row.p90_wait_min);
  std::printf("decisions  %.3f ms mean, %.3f ms max\n", r.decision_ms_mean, r.decision_ms_max);
  std::printf("fleet      %s\n", describe_fleet(r.fleet).c_str());
  for (const ModelSwitch& s : r.switches) std::printf("model      %s\n", describe_switch(s).c_str());
  if (r.policy_fallbacks)
    std::printf("fallbacks  %d decisions made by %s's fallback rule (see the warning above)\n", r.policy_fallbacks,
                policy_name.c_str());
  if (r.illegal_controls)
    std::printf("illegal    %d controls the planning model does not allow (a bug of policy %s: the taxis stayed)\n",
                r.illegal_controls, policy_name.c_str());
  if (simulated)
    std::printf("drift      %d taxi-epochs where SUMO's taxi and the planning state disagreed%s\n", r.state_drift,
                r.state_drift ? " (a bug: please report it)" : "");
  if (r.teleports) std::printf("teleports  %d (SUMO moved a stuck taxi)\n", r.teleports);
  if (r.unhonoured_controls)
    std::printf("controls   %d not carried out as given (a street too short to park on, a refused dispatch; "
                "--verbose lists them)\n", r.unhonoured_controls);
  if (r.detoured_moves)
    std::printf("detours    %d moves SUMO drove by a longer way than the street asked for (--verbose lists them)\n",
                r.detoured_moves);
  if (simulated)
    std::printf("timing     %.3f s wall for the episode, %.3f s inside SUMO, controller %.2f ms per simulated minute\n",
                r.wall_s, r.simulator_s, 1000.0 * (r.wall_s - r.simulator_s) / (scenario.horizon * scenario.epoch_s / 60.0));
  // The same taxis and requests under each compared controller (its own world, no --out).
  for (const std::string& other : compared) {
    WorldSettings quiet = settings;
    quiet.out_dir.clear();
    quiet.gui = false;
    quiet.screenshot.clear();
    Controller c = make_controller(world_info, registry, other, scenario, config, quiet,
                                   [&](const World& w) { return policy_env(scenario, w, d, threads); });
    EpisodeOptions plain;
    plain.seed = seed;
    const EpisodeResult cr = run_episode(*c.world, *c.policy, draw, plain);
    const ResultRow crow = make_row(scenario.name, world_name, level, other, 0, seed, cr);
    std::printf("compare    %s on the same requests: total %.1f min, mean %.2f min (%s waits %s)\n", other.c_str(),
                crow.total_wait_min, crow.mean_wait_min, policy_name.c_str(),
                crow.total_wait_min > 0 ? (std::to_string(static_cast<int>(std::lround(100.0 * row.total_wait_min /
                                                                                            crow.total_wait_min))) +
                                           "% of that")
                                              .c_str()
                                        : "the same");
  }
  if (!o.out.empty()) {
    write_results_csv(o.out + "/results.csv", {row});
    write_requests_csv(o.out + "/requests.csv", *scenario.graph, level, policy_name, 0, r.request_log);
    std::ofstream(o.out + "/fleet.csv") << kFleetHeader << "\n" << format_fleet_row(level, policy_name, 0, world_name, r);
    // An adaptive run writes the file even when it never switched: no file would read as "not asked".
    const bool adaptive = !r.switches.empty() || policy_name == "switching" || config.params.has("switching.library");
    if (adaptive) write_switches_csv(o.out + "/switches.csv", level, policy_name, 0, r.switches);
    std::printf("wrote      %s/results.csv, %s/requests.csv%s%s\n", o.out.c_str(), o.out.c_str(),
                adaptive ? (", " + o.out + "/switches.csv").c_str() : "", simulated ? " and SUMO's tripinfo.xml" : "");
  }
  return exit_code;
}

Command add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run one episode of a scenario (in SUMO or in the planning model) and print its summary");
  auto o = std::make_shared<RunOptions>();
  add_run_options(*cmd, *o);
  return [o] { return run_command(*o); };
}

}  // namespace fleetplay
