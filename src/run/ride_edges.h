#pragma once
// Where requests and taxis sit on SUMO's edges, and when the requests appear, shared by
// the co-simulation and the route files for SUMO alone so that both serve exactly the same
// persons.
#include <vector>

#include "graph/street_graph.h"

namespace fleetplay {

// Per node an edge entering it: taxis standing "at" a junction park at its end
// (StreetGraph::parking_edge).
inline std::vector<int> parking_edges(const StreetGraph& g) {
  return std::vector<int>(g.parking_edges().begin(), g.parking_edges().end());
}

// A person at the pickup junction stands near the start of the first street of the
// shortest path to the dropoff and rides to the end of its last street. Where one of those
// streets is too short to stop on, the junction's parking edge serves instead (the person
// then waits near its end).
struct RideEdges {
  int pickup_edge, dropoff_edge;
  double pickup_pos;  // metres along the pickup edge
};
RideEdges ride_edges(const StreetGraph& g, int pickup, int dropoff, const std::vector<int>& parking);

// SUMO's step (--step-length): the co-simulation's clock runs in whole seconds.
constexpr int kSumoStep_s = 1;

// When the requests of epoch k (the planning model's arrivals during it) appear as SUMO
// persons: at its end, the step at whose end SUMO's own dispatcher runs (every epoch, on
// multiples of its period). The controller decides one step later, when SUMO has
// registered their reservations: so both learn of a request and send a taxi at the same
// instant. (Added at the epoch's start with the controller deciding on the epochs, a
// request waited a whole epoch unseen by the controller and no time for SUMO's dispatcher.)
inline double appear_time_s(int k, double epoch_s) { return (k + 1) * epoch_s; }
inline double decision_time_s(int k, double epoch_s) { return k * epoch_s + kSumoStep_s; }

// Positions on those edges.
inline double parking_position(const GraphEdge& e) { return e.length_m > 2.0 ? e.length_m - 1.0 : e.length_m / 2; }
inline double pickup_position(const GraphEdge& e) { return e.length_m > 10.0 ? 5.0 : e.length_m / 2; }

}  // namespace fleetplay
