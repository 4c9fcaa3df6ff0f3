#include "run/ride_edges.h"

namespace fleetplay {

std::vector<int> parking_edges(const StreetGraph& g) {
  std::vector<int> in_edge(g.num_nodes(), -1);
  for (int e = 0; e < g.num_edges(); ++e)
    if (in_edge[g.edge(e).to] < 0) in_edge[g.edge(e).to] = e;
  return in_edge;
}

RideEdges ride_edges(const StreetGraph& g, int pickup, int dropoff, const std::vector<int>& parking) {
  if (pickup == dropoff) return {g.neighbour_edge(pickup, 0), parking[dropoff]};
  RideEdges r{g.edge_between(pickup, g.next_hop(pickup, dropoff)), -1};
  for (int v = pickup; v != dropoff;) {
    const int h = g.next_hop(v, dropoff);
    r.dropoff_edge = g.edge_between(v, h);
    v = h;
  }
  return r;
}

}  // namespace fleetplay
