#include "run/ride_edges.h"

#include <algorithm>

namespace fleetplay {

RideEdges ride_edges(const StreetGraph& g, int pickup, int dropoff, const std::vector<int>& parking) {
  RideEdges r{-1, parking[dropoff], 0};
  if (pickup == dropoff) {
    r.pickup_edge = g.neighbour_edge(pickup, 0);
  } else {
    r.pickup_edge = g.edge_between(pickup, g.next_hop(pickup, dropoff));
    for (int v = pickup; v != dropoff;) {
      const int h = g.next_hop(v, dropoff);
      r.dropoff_edge = g.edge_between(v, h);
      v = h;
    }
  }
  if (g.edge(r.dropoff_edge).length_m < kMinHoldLength_m) r.dropoff_edge = parking[dropoff];
  if (g.edge(r.pickup_edge).length_m < kMinHoldLength_m) {
    // Another street out of the junction, else the parking edge into it (waiting at its
    // end) unless the ride would then start where it ends.
    for (int k = 0; k < g.out_degree(pickup); ++k) {
      const int e = g.neighbour_edge(pickup, k);
      if (g.edge(e).length_m >= kMinHoldLength_m && e != r.dropoff_edge) {
        r.pickup_edge = e;
        break;
      }
    }
  }
  r.pickup_pos = pickup_position(g.edge(r.pickup_edge));
  if (g.edge(r.pickup_edge).length_m < kMinHoldLength_m && parking[pickup] != r.dropoff_edge &&
      g.edge(parking[pickup]).length_m >= kMinHoldLength_m) {
    r.pickup_edge = parking[pickup];
    r.pickup_pos = std::max(0.0, g.edge(r.pickup_edge).length_m - 5.0);
  }
  return r;
}

}  // namespace fleetplay
