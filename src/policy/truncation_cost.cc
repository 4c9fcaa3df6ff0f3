#include "policy/truncation_cost.h"

#include <algorithm>

namespace fleetplay {

int64_t TruncationCost::operator()(const State& st) {
  const int64_t waiting = static_cast<int64_t>(st.outstanding.size());
  if (kind_ == TerminalCost::kCount || waiting == 0) return waiting;
  const StreetGraph& g = model_->graph();
  const size_t m = st.agents.size();
  free_at_.resize(m);
  free_node_.resize(m);
  for (size_t j = 0; j < m; ++j) {
    const Agent& a = st.agents[j];
    free_at_[j] = a.tau > 0 ? a.tau : a.transit;
    free_node_[j] = a.tau > 0 ? a.dropoff : a.node;
  }
  int64_t total = waiting;
  const Abandonment& leave = model_->abandonment();
  for (const Request& r : st.outstanding) {  // oldest first
    int64_t best = StreetGraph::kUnreachable;
    size_t by = 0;
    for (size_t j = 0; j < m; ++j) {
      const int64_t reach = free_at_[j] + static_cast<int64_t>(g.distance(free_node_[j], r.pickup));
      if (reach < best) best = reach, by = j;
    }
    // A request that would leave before a taxi comes costs its wait until then and leaving.
    if (leave.on()) {
      const int64_t left = std::max<int64_t>(0, leave.max_wait - (st.time - r.arrival));
      if (best > left) {
        total += left + leave.cost;
        continue;
      }
    }
    total += best;
    if (best < StreetGraph::kUnreachable) {
      // Busy boarding (one epoch), then with the trip; free again at r's dropoff.
      free_at_[by] = static_cast<int32_t>(best + 1 + model_->trip_epochs(r.pickup, r.dropoff));
      free_node_[by] = r.dropoff;
    }
  }
  return total;
}

}  // namespace fleetplay
