// The SUMO .net.xml reader and the street graph built from it (restriction to the largest
// strongly connected part, all-pairs shortest paths, with and without the net's turns).
#include "fuzz_support.h"
#include "graph/sumo_net.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fleetplay;
  if (size > 200000) return -1;  // the all-pairs tables grow as nodes^2: keep runs fast
  try {
    const SumoNet net = parse_sumo_net(std::string(reinterpret_cast<const char*>(data), size), "fuzz.net.xml");
    if (net.junctions.size() > 2000) return 0;
    const StreetGraph graph(net, GraphOptions{});
    (void)graph.distance(0, graph.num_nodes() - 1);
    GraphOptions turns;  // world sumo's: free flow over the net's permitted turns
    turns.edge_time = EdgeTime::kFreeFlow;
    turns.epoch_s = 8;
    turns.turns = true;
    const StreetGraph turn_graph(net, turns);
    (void)turn_graph.travel_s(0, turn_graph.num_nodes() - 1);
  } catch (const InputError&) {
  }
  return 0;
}
