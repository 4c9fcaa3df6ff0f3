// `fleetplay check-routes`: how far the planning model's travel times are from what SUMO
// can drive. For random pairs of junctions, the planned time (the planning model's epochs,
// and the free-flow seconds of its path) against SUMO's own route (Simulation::findRoute
// with the taxi type) from where a taxi parks at one junction to a street entering the
// other. Turn restrictions and lane permissions that the street graph ignores show up as
// pairs SUMO cannot route and as SUMO routes longer than the plan. SUMO's router counts no
// traffic light: with [sumo] signal_delays the plan is longer than its route by the lights'
// mean waits (by design: tools/driven_times.py compares both with what vehicles drive).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/registries.h"
#include "run/evaluation.h"
#include "run/ride_edges.h"
#include "run/sumo_launch.h"
#include "run/sumo_world.h"
#include "sumo/sumo_bridge.h"
#include "util/input_error.h"
#include "util/rng.h"
#include "util/temporary_folder.h"

namespace fleetplay {
namespace {

// results.csv's nearest-rank rule, on an unsorted copy; 0 for no pairs.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return nearest_rank_quantile(v, q);
}

}  // namespace

Command add_check_routes_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("check-routes",
                                 "Compare the planning model's travel times with SUMO's routes for random junction pairs");
  auto opts = std::make_shared<ScenarioOptions>();
  auto pairs = std::make_shared<int>(1000);
  auto no_turns = std::make_shared<bool>(false);
  auto no_signals = std::make_shared<bool>(false);
  opts->add_to(*cmd);
  opts->add_sumocfg_to(*cmd);
  cmd->add_flag("--no-turns", *no_turns, "plan on the street graph alone, ignoring the net's lane connections (the old planning)");
  cmd->add_flag("--no-signal-delays", *no_signals,
                "plan without the traffic lights' mean waits (SUMO's router leaves them out too)");
  cmd->add_option("--pairs", *pairs, "random (from, to) junction pairs (default 1000)")->check(CLI::Range(1, 1000000));
  return [=] {
    ScenarioConfig config = apply_sumo_table(opts->load());  // SUMO's planning model, whatever run.world says
    if (*no_turns) config.turns = false;
    if (*no_signals) config.signal_delays = false;
    const Scenario scenario = build_scenario(config);
    const StreetGraph& g = *scenario.graph;
    SumoWorldOptions so = sumo_world_options(config);
    ensure_sumo_home();
    check_sumo_inputs(scenario, so);
    const TemporaryFolder sumo_out("fleetplay-routes");  // SUMO's outputs, not kept
    const std::string& out_dir = sumo_out.path();
    std::unique_ptr<SumoBridge> sumo = make_sumo_bridge("libsumo");
    try {
      sumo->start(sumo_launch(scenario, so, "traci", config.seed, out_dir));
    } catch (const SumoError& e) {
      throw InputError(std::string("SUMO failed to start: ") + e.what());
    }
    const std::vector<int> parking = parking_edges(g);
    std::vector<std::vector<int>> entering(g.num_nodes());
    for (int e = 0; e < g.num_edges(); ++e) entering[g.edge(e).to].push_back(e);
    Rng rng(config.seed);
    std::vector<double> err_epochs, err_free_flow, ratio_epochs, ratio_free_flow, err_s, ratio_s;
    int unroutable = 0, longer = 0, plan_outside = 0;
    for (int p = 0; p < *pairs; ++p) {
      const int i = static_cast<int>(rng.below(g.num_nodes()));
      int j = static_cast<int>(rng.below(g.num_nodes() - 1));
      if (j >= i) ++j;
      // SUMO: from the end of the street the taxi parks on at i to the end of the best street
      // entering j (the taxi stands at the end of its first street: that one is not driven).
      const std::string& from = g.edge(parking[i]).id;
      const double first = sumo->edge_travel_time(from);
      double sumo_s = -1;
      for (int e : entering[j]) {
        const double t = g.edge(e).id == from ? 0.0 : sumo->route_time(from, g.edge(e).id, so.vtype);
        if (t >= 0 && (sumo_s < 0 || t - first < sumo_s)) sumo_s = t - first;
      }
      if (sumo_s < 0) {
        ++unroutable;
        continue;
      }
      // Pairs the plan connects only on the street graph (a junction outside what SUMO can
      // drive around in: requests there are refused, taxis never sent) are counted apart.
      if (g.turn_aware() && !g.turn_routed(i, j)) {
        ++plan_outside;
        continue;
      }
      double free_flow = 0;
      for (int v = i; v != j;) {
        const int h = g.next_hop(v, j);
        const GraphEdge& e = g.edge(g.edge_between(v, h));
        free_flow += e.length_m / e.speed_ms;
        v = h;
      }
      const double planned = g.distance(i, j) * scenario.epoch_s;
      sumo_s = std::max(sumo_s, 1.0);
      err_s.push_back(std::fabs(g.travel_s(i, j) - sumo_s) / sumo_s);
      ratio_s.push_back(g.travel_s(i, j) / sumo_s);
      err_epochs.push_back(std::fabs(planned - sumo_s) / sumo_s);
      err_free_flow.push_back(std::fabs(free_flow - sumo_s) / sumo_s);
      ratio_epochs.push_back(planned / sumo_s);
      ratio_free_flow.push_back(free_flow / sumo_s);
      longer += sumo_s > 1.2 * free_flow;
    }
    sumo->close();
    std::printf("scenario     %s (%d nodes, %d edges), epochs of %.0f s, %s\n", scenario.name.c_str(), g.num_nodes(),
                g.num_edges(), scenario.epoch_s,
                !g.turn_aware()         ? "planning on the street graph alone"
                : config.signal_delays ? "planning over the net's permitted turns and its traffic lights' mean waits"
                                       : "planning over the net's permitted turns");
    std::printf("pairs        %d: %d SUMO cannot route (%.1f%%); SUMO's route > 1.2x the planned path's free flow in %d\n",
                *pairs, unroutable, 100.0 * unroutable / *pairs, longer);
    if (g.turn_aware())
      std::printf("pairs        %d SUMO routes but the plan has no permitted way for (left out below)\n", plan_outside);
    std::printf("rel. error   planned epochs x epoch vs SUMO: median %.1f%%, p95 %.1f%% (planned / SUMO: median %.2f)\n",
                100 * quantile(err_epochs, 0.5), 100 * quantile(err_epochs, 0.95), quantile(ratio_epochs, 0.5));
    std::printf("rel. error   planned seconds vs SUMO: median %.1f%%, p95 %.1f%% (planned / SUMO: median %.2f)\n",
                100 * quantile(err_s, 0.5), 100 * quantile(err_s, 0.95), quantile(ratio_s, 0.5));
    std::printf("rel. error   planned path free flow vs SUMO: median %.1f%%, p95 %.1f%% (planned / SUMO: median %.2f)\n",
                100 * quantile(err_free_flow, 0.5), 100 * quantile(err_free_flow, 0.95), quantile(ratio_free_flow, 0.5));
    return 0;
  };
}

}  // namespace fleetplay
