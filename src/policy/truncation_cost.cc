#include "policy/truncation_cost.h"

#include <algorithm>

namespace fleetplay {

int64_t TruncationCost::operator()(const State& st) {
  const int64_t waiting = static_cast<int64_t>(st.outstanding.size());
  if (kind_ == TerminalCost::kCount || waiting == 0) return waiting;
  const size_t m = st.agents.size();
  free_at_.resize(m);
  free_node_.resize(m);
  for (size_t j = 0; j < m; ++j) {
    const Agent& a = st.agents[j];
    free_at_[j] = a.tau > 0 ? a.tau : a.transit;
    free_node_[j] = a.tau > 0 ? a.dropoff : a.node;
  }
  return kind_ == TerminalCost::kNearest && m > 0 ? nearest_first(st) : oldest_first(st);
}

int64_t TruncationCost::oldest_first(const State& st) {
  const StreetGraph& g = model_->graph();
  const size_t m = st.agents.size();
  int64_t total = static_cast<int64_t>(st.outstanding.size());
  for (const Request& r : st.outstanding) {
    int64_t best = StreetGraph::kUnreachable;
    size_t by = 0;
    for (size_t j = 0; j < m; ++j) {
      const int64_t reach = free_at_[j] + static_cast<int64_t>(g.distance(free_node_[j], r.pickup));
      if (reach < best) best = reach, by = j;
    }
    total += serve(st, r, by, best);
  }
  return total;
}

int64_t TruncationCost::nearest_first(const State& st) {
  const StreetGraph& g = model_->graph();
  const size_t m = st.agents.size(), n = st.outstanding.size();
  int64_t total = static_cast<int64_t>(n);
  waiting_.assign(n, 1);
  for (size_t left = n; left > 0;) {
    size_t by = 0;  // the taxi free first (the lower index on ties)
    for (size_t j = 1; j < m; ++j)
      if (free_at_[j] < free_at_[by]) by = j;
    int64_t nearest = 0;
    size_t which = n;  // its nearest waiting request (the oldest on ties)
    for (size_t i = 0; i < n; ++i) {
      if (!waiting_[i]) continue;
      const int64_t d = g.distance(free_node_[by], st.outstanding[i].pickup);
      if (which == n || d < nearest) nearest = d, which = i;
    }
    const Request& r = st.outstanding[which];
    waiting_[which] = 0;
    --left;
    total += serve(st, r, by, free_at_[by] + nearest);
    if (nearest >= StreetGraph::kUnreachable) free_at_[by] = StreetGraph::kUnreachable;  // reaches nothing more
  }
  return total;
}

int64_t TruncationCost::serve(const State& st, const Request& r, size_t by, int64_t reach) {
  // A request that would leave before its taxi comes costs its wait until then and leaving,
  // and takes no taxi.
  const Abandonment& leave = model_->abandonment();
  if (leave.on()) {
    const int64_t stays = std::max<int64_t>(0, leave.max_wait - (st.time - r.arrival));
    if (reach > stays) return stays + leave.cost;
  }
  if (reach < StreetGraph::kUnreachable) {
    // Busy boarding (one epoch), then with the trip; free again at r's dropoff.
    free_at_[by] = static_cast<int32_t>(std::min<int64_t>(StreetGraph::kUnreachable, reach + 1 + model_->trip_epochs(r)));
    free_node_[by] = r.dropoff;
  }
  return reach;
}

}  // namespace fleetplay
