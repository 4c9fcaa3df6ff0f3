#pragma once
// What SUMO can drive between streets: the net's normal edges joined by its lane
// connections (turn restrictions, u-turns where the net has them, lane permissions of the
// vehicle class), each turn with its junction passage time. The street graph plans on
// intersections (the paper's state); this graph gives it travel times that a SUMO vehicle
// can actually achieve, and tells which streets SUMO can drive back from.
#include <cstdint>
#include <vector>

#include "graph/sumo_net.h"

namespace fleetplay {

class TurnGraph {
 public:
  // Streets are net.edges, by index; turns are net.connections, each costing its passage and,
  // with signal_delays, its mean wait at a traffic light.
  explicit TurnGraph(const SumoNet& net, bool signal_delays = false);

  int num_streets() const { return static_cast<int>(offset_.size()) - 1; }
  // Whether SUMO lets the vehicle class turn from the end of street `from` into `to`.
  bool permits(int from, int to) const {
    for (int k = offset_[from]; k < offset_[from + 1]; ++k)
      if (to_[k] == to) return true;
    return false;
  }
  int num_turns() const { return static_cast<int>(to_.size()); }

  // Per street whether it lies in the largest set of streets that can all reach each other
  // by permitted turns: a vehicle on any other street can get stuck or never come back.
  std::vector<char> largest_component() const;

  // Dijkstra from standing at the end of `source`: seconds[f] to reach the end of street f
  // (its whole length driven in street_s[f], plus each turn's passage), infinity where
  // unreachable; first[f] the first street after `source` on that way (f itself when the
  // source turns straight into it). Ties go to the lower street index.
  void shortest_from(int source, const std::vector<double>& street_s, std::vector<double>& seconds,
                     std::vector<int32_t>& first) const;

 private:
  std::vector<int32_t> offset_, to_;  // turns out of each street (CSR)
  std::vector<double> passage_s_;
};

}  // namespace fleetplay
