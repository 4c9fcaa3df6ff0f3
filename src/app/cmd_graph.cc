#include <algorithm>
#include <cstdio>

#include "app/commands.h"
#include "graph/street_graph.h"
#include "util/input_error.h"

namespace fleetplay {

Command add_graph_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("graph", "Print the street graph of a SUMO network: nodes, edges, components, degrees");
  auto net = std::make_shared<std::string>();
  auto epoch = std::make_shared<double>(60);
  auto free_flow = std::make_shared<bool>(false);
  auto turns = std::make_shared<bool>(false);
  auto signals = std::make_shared<bool>(false);
  cmd->add_option("--net", *net, "SUMO network (.net.xml)")->required();
  cmd->add_option("--epoch-s", *epoch, "decision epoch in seconds (for --free-flow)")->check(CLI::PositiveNumber);
  cmd->add_flag("--free-flow", *free_flow, "edge times from SUMO free-flow travel time instead of one epoch per edge");
  cmd->add_flag("--turns", *turns, "with --free-flow: distances over the lane connections SUMO permits (world sumo's default)");
  cmd->add_flag("--signal-delays", *signals, "with --turns: each turn through a traffic light also costs its mean wait there");
  return [=] {
    if (*turns && !*free_flow) throw InputError("--turns needs --free-flow (one-epoch streets ignore turns)");
    if (*signals && !*turns) throw InputError("--signal-delays needs --turns (the waits are the turns' own)");
    GraphOptions options;
    options.epoch_s = *epoch;
    options.edge_time = *free_flow ? EdgeTime::kFreeFlow : EdgeTime::kOneEpoch;
    options.turns = *turns;
    options.signal_delays = *signals;
    const StreetGraph g = load_street_graph(*net, options);
    const GraphReport& r = g.report();
    int min_out = 1 << 30, max_out = 0, min_in = 1 << 30, max_in = 0, one_way = 0, max_epochs = 0;
    std::vector<int> in_degree(g.num_nodes(), 0);
    for (const auto& e : g.edges()) {
      ++in_degree[e.to];
      if (g.edge_between(e.to, e.from) < 0) ++one_way;
      max_epochs = std::max(max_epochs, static_cast<int>(e.epochs));
    }
    for (int i = 0; i < g.num_nodes(); ++i) {
      min_out = std::min(min_out, g.out_degree(i));
      max_out = std::max(max_out, g.out_degree(i));
      min_in = std::min(min_in, in_degree[i]);
      max_in = std::max(max_in, in_degree[i]);
    }
    int diameter = 0;
    for (int i = 0; i < g.num_nodes(); ++i)
      for (int j = 0; j < g.num_nodes(); ++j) diameter = std::max(diameter, g.distance(i, j));
    std::printf("network      %s\n", net->c_str());
    std::printf("read         %d junctions, %d drivable edges (%d internal/special and %d forbidden edges skipped)\n",
                r.junctions_read, r.edges_read, r.skipped_internal_edges, r.skipped_forbidden_edges);
    std::printf("components   %d strongly connected (largest %d", r.components,
                r.component_sizes.empty() ? 0 : r.component_sizes[0]);
    for (size_t c = 1; c < std::min<size_t>(r.component_sizes.size(), 5); ++c) std::printf(", %d", r.component_sizes[c]);
    std::printf("%s), %d junctions without drivable edges\n", r.component_sizes.size() > 5 ? ", ..." : "", r.isolated_junctions);
    std::printf("dropped      %d nodes and %d edges outside the largest component; %d self-loops, %d parallel edges\n",
                r.dropped_nodes, r.dropped_edges, r.self_loops, r.parallel_edges);
    std::printf("graph        %d nodes, %d directed edges (%d one-way)\n", g.num_nodes(), g.num_edges(), one_way);
    std::printf("out-degree   min %d, mean %.2f, max %d\n", min_out, double(g.num_edges()) / g.num_nodes(), max_out);
    std::printf("in-degree    min %d, mean %.2f, max %d\n", min_in, double(g.num_edges()) / g.num_nodes(), max_in);
    if (*turns && !r.turn_aware) std::printf("turns        none in the net: distances on the street graph alone\n");
    if (r.turn_aware)
      std::printf("turns        %d permitted turns (%d through a traffic light%s); %d of the graph's streets outside what "
                  "SUMO can drive around in; %ld of %ld junction pairs without a permitted way (street-graph distance)\n",
                  r.turns, r.signalled_turns, *signals ? ", with its mean wait" : "", r.streets_outside_turns,
                  r.pairs_without_turn_route,
                  static_cast<long>(g.num_nodes()) * (g.num_nodes() - 1));
    std::printf("edge epochs  max %d (%s, epoch %.0f s); diameter %d epochs\n", max_epochs,
                *free_flow ? "free-flow" : "one epoch per edge", *epoch, diameter);
    return 0;
  };
}

}  // namespace fleetplay
