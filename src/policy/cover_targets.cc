#include "policy/cover_targets.h"

#include <algorithm>
#include <limits>

#include "demand/categorical.h"
#include "graph/street_graph.h"

namespace fleetplay {

std::vector<int32_t> cover_targets(const StreetGraph& g, const Categorical& pickup, int k) {
  const int n = g.num_nodes();
  std::vector<int32_t> support;
  std::vector<double> weight;
  for (int v = 0; v < std::min(n, pickup.size()); ++v)
    if (pickup.probability(v) > 0) support.push_back(v), weight.push_back(pickup.probability(v));
  std::vector<int32_t> targets;
  if (support.empty()) return targets;
  // Travel time from the nearest chosen target to each pickup node (unreachable: a large cap,
  // so that the first targets go where most of the demand can be reached from).
  const double cap = 1e9;
  std::vector<double> nearest(support.size(), cap);
  std::vector<uint8_t> chosen(n, 0);
  for (int round = 0; round < k && round < n; ++round) {
    int best = -1;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int t = 0; t < n; ++t) {
      if (chosen[t]) continue;
      const int32_t* row = g.distance_row(t);
      double cost = 0;
      for (size_t s = 0; s < support.size() && cost < best_cost; ++s) {
        const int32_t d = row[support[s]];
        const double reach = d >= StreetGraph::kUnreachable ? cap : static_cast<double>(d);
        cost += weight[s] * std::min(nearest[s], reach);
      }
      if (cost < best_cost) best_cost = cost, best = t;  // lower index on ties
    }
    if (best < 0) break;
    chosen[best] = 1;
    targets.push_back(best);
    const int32_t* row = g.distance_row(best);
    for (size_t s = 0; s < support.size(); ++s) {
      const int32_t d = row[support[s]];
      if (d < StreetGraph::kUnreachable) nearest[s] = std::min(nearest[s], static_cast<double>(d));
    }
  }
  return targets;
}

}  // namespace fleetplay
