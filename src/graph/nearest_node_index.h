#pragma once
// The junction nearest to a point: a uniform grid of about one junction per cell, searched
// ring by ring from the point's cell.
#include <cstdint>
#include <string>
#include <vector>

namespace fleetplay {

struct GraphNode {
  std::string id;  // SUMO junction id
  double x = 0, y = 0;
};

class NearestNodeIndex {
 public:
  NearestNodeIndex() = default;
  explicit NearestNodeIndex(const std::vector<GraphNode>& nodes);
  // Index into `nodes` (the ones it was built on) nearest to (x, y), ties to the lower index;
  // its distance in metres in `distance_m`. -1 when there are none.
  int nearest(const std::vector<GraphNode>& nodes, double x, double y, double* distance_m = nullptr) const;

 private:
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int w_ = 1, h_ = 1;
  std::vector<int32_t> offset_, order_;  // per cell, its nodes in order_
};

}  // namespace fleetplay
