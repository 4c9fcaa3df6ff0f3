#include "graph/nearest_node_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetplay {

NearestNodeIndex::NearestNodeIndex(const std::vector<GraphNode>& nodes) {
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  x0_ = y0_ = std::numeric_limits<double>::infinity();
  for (const auto& v : nodes) {
    x0_ = std::min(x0_, v.x);
    y0_ = std::min(y0_, v.y);
    x1 = std::max(x1, v.x);
    y1 = std::max(y1, v.y);
  }
  const double area = std::max(1.0, (x1 - x0_) * (y1 - y0_));
  // About one node per cell, but never more than 4096 cells a side: a map of a few far-apart
  // junctions (a long thin net) must not ask for a grid of billions of cells.
  cell_ = std::max({1.0, std::sqrt(area / nodes.size()), (x1 - x0_) / 4096, (y1 - y0_) / 4096});
  w_ = static_cast<int>((x1 - x0_) / cell_) + 1;
  h_ = static_cast<int>((y1 - y0_) / cell_) + 1;
  std::vector<int32_t> cell(nodes.size());
  offset_.assign(static_cast<size_t>(w_) * h_ + 1, 0);
  for (size_t i = 0; i < nodes.size(); ++i) {
    const int cx = static_cast<int>((nodes[i].x - x0_) / cell_);
    const int cy = static_cast<int>((nodes[i].y - y0_) / cell_);
    cell[i] = cy * w_ + cx;
    ++offset_[cell[i] + 1];
  }
  for (size_t c = 1; c < offset_.size(); ++c) offset_[c] += offset_[c - 1];
  order_.resize(nodes.size());
  std::vector<int32_t> fill(offset_.begin(), offset_.end() - 1);
  for (size_t i = 0; i < nodes.size(); ++i) order_[fill[cell[i]]++] = static_cast<int32_t>(i);
}

int NearestNodeIndex::nearest(const std::vector<GraphNode>& nodes, double x, double y, double* distance_m) const {
  const int cx = std::clamp(static_cast<int>(std::floor((x - x0_) / cell_)), 0, w_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor((y - y0_) / cell_)), 0, h_ - 1);
  // Distance from the query to the clamped cell: rings start there.
  const double outside = std::max({0.0, x0_ - x, x - (x0_ + w_ * cell_),
                                   y0_ - y, y - (y0_ + h_ * cell_)});
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int ring = 0;; ++ring) {
    for (int gy = cy - ring; gy <= cy + ring; ++gy) {
      if (gy < 0 || gy >= h_) continue;
      const bool edge_row = (gy == cy - ring || gy == cy + ring);
      for (int gx = cx - ring; gx <= cx + ring; gx += edge_row ? 1 : 2 * ring) {
        if (gx >= 0 && gx < w_) {
          const int c = gy * w_ + gx;
          for (int k = offset_[c]; k < offset_[c + 1]; ++k) {
            const GraphNode& v = nodes[order_[k]];
            const double d2 = (v.x - x) * (v.x - x) + (v.y - y) * (v.y - y);
            if (d2 < best_d2 || (d2 == best_d2 && order_[k] < best)) {
              best_d2 = d2;
              best = order_[k];
            }
          }
        }
        if (ring == 0) break;
      }
    }
    // Every node not yet seen lies at least max(ring * cell, outside) away.
    const double reach = std::max(ring * cell_, outside);
    if (best >= 0 && reach * reach >= best_d2) break;
    if (ring > w_ + h_) break;
  }
  if (distance_m) *distance_m = std::sqrt(best_d2);
  return best;
}

}  // namespace fleetplay
