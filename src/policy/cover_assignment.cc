#include "policy/cover_assignment.h"

#include <algorithm>
#include <cstdint>

#include "graph/street_graph.h"

namespace fleetplay {

CoverAssignment::CoverAssignment(const StreetGraph& g, std::vector<int32_t> spots)
    : g_(&g), tables_(make_tables(g, std::move(spots))) {}

std::shared_ptr<const CoverAssignment::Tables> CoverAssignment::make_tables(const StreetGraph& g,
                                                                            std::vector<int32_t> spots) {
  auto t = std::make_shared<Tables>();
  const int n = g.num_nodes();
  const size_t k = spots.size();
  t->to_spot.resize(static_cast<size_t>(n) * k);
  for (int v = 0; v < n; ++v)
    for (size_t c = 0; c < k; ++c) t->to_spot[v * k + c] = g.distance(v, spots[c]);
  if (k >= static_cast<size_t>(kWalkFromTaxis)) {
    t->nearest_nodes.resize(static_cast<size_t>(n) * k);
    t->nearest_distances.resize(static_cast<size_t>(n) * k);
    const int32_t* d = t->to_spot.data();
    for (size_t c = 0; c < k; ++c) {
      int32_t* order = t->nearest_nodes.data() + c * n;
      for (int v = 0; v < n; ++v) order[v] = v;
      std::stable_sort(order, order + n, [&](int32_t a, int32_t b) { return d[a * k + c] < d[b * k + c]; });
      for (int i = 0; i < n; ++i) t->nearest_distances[c * n + i] = d[order[i] * k + c];
    }
  }
  t->spots = std::move(spots);
  t->distances_id = g.distances_id();
  return t;
}

const std::vector<int32_t>& CoverAssignment::spots() const {
  static const std::vector<int32_t> none;
  return tables_ ? tables_->spots : none;
}

void CoverAssignment::assign(const int32_t* nodes, int f, std::vector<int32_t>& taken) {
  if (tables_->distances_id != g_->distances_id()) {
    tables_ = make_tables(*g_, tables_->spots);
    memo_ = Memo();
  }
  if (f < kMemoFromTaxis) return solve(nodes, f, taken);
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the nodes
  for (int i = 0; i < f; ++i) h = (h ^ static_cast<uint32_t>(nodes[i])) * 1099511628211ull;
  if (memo_.slots.empty()) memo_.slots.resize(kMemoSlots);
  Memo::Slot& slot = memo_.slots[(h >> 20) % kMemoSlots];
  if (slot.nodes.size() == static_cast<size_t>(f) && std::equal(nodes, nodes + f, slot.nodes.begin())) {
    taken = slot.taken;
    return;
  }
  solve(nodes, f, taken);
  slot.nodes.assign(nodes, nodes + f);
  slot.taken = taken;
}

void CoverAssignment::solve(const int32_t* nodes, int f, std::vector<int32_t>& taken) {
  const Tables& t = *tables_;
  if (f >= kWalkFromTaxis && !t.nearest_nodes.empty()) return walk(nodes, f, taken);
  const size_t spots = t.spots.size();
  const int k = std::min(f, static_cast<int>(spots));
  taken.resize(k);
  // by_spot_[c * f + i]: taxi i's way to spot c. Each taxi's row is read once, and each
  // spot's scan below is one contiguous pass the compiler vectorises; a taken taxi's
  // entries are masked to the largest value (above kUnreachable) instead of removed.
  by_spot_.resize(static_cast<size_t>(k) * f);
  for (int i = 0; i < f; ++i) {
    const int32_t* row = t.to_spot.data() + static_cast<size_t>(nodes[i]) * spots;
    for (int c = 0; c < k; ++c) by_spot_[static_cast<size_t>(c) * f + i] = row[c];
  }
  taken_mask_.assign(f, 0);
  for (int c = 0; c < k; ++c) {
    const int32_t* d = by_spot_.data() + static_cast<size_t>(c) * f;
    int32_t nearest = INT32_MAX;
    for (int i = 0; i < f; ++i) nearest = std::min(nearest, d[i] | taken_mask_[i]);
    int best = 0;
    while ((d[best] | taken_mask_[best]) != nearest) ++best;  // the lowest index at that distance
    taken[c] = best;
    taken_mask_[best] = INT32_MAX;
  }
}

// The scan's answer by another way: spot by spot along its nodes nearest first, to the
// first distance at which a node holds a taxi not yet sent; of the nodes at that distance
// the one whose next such taxi has the lowest index gives it (a node's taxis go lowest
// index first, as they are equally near). A walk longer than the nodes still holding taxis
// gives way to a scan of those nodes: late spots, whose near nodes earlier spots emptied.
void CoverAssignment::walk(const int32_t* nodes, int f, std::vector<int32_t>& taken) {
  const Tables& t = *tables_;
  const int n = g_->num_nodes();
  const size_t spots = t.spots.size();
  const int k = std::min(f, static_cast<int>(spots));
  taken.resize(k);
  // The taxis by node, lowest index first (a counting sort): node v's are
  // taxis_by_node_[next_at_[v] .. end_at_[v]), head_[v] the first not yet sent (INT32_MAX: none).
  end_at_.assign(n, 0);
  for (int i = 0; i < f; ++i) ++end_at_[nodes[i]];
  next_at_.resize(n);
  for (int v = 0, sum = 0; v < n; ++v) next_at_[v] = sum, sum += end_at_[v], end_at_[v] = next_at_[v];
  taxis_by_node_.resize(f);
  for (int i = 0; i < f; ++i) taxis_by_node_[end_at_[nodes[i]]++] = i;
  head_.assign(n, INT32_MAX);
  for (int i = f - 1; i >= 0; --i) head_[nodes[i]] = i;
  // The nodes still holding a taxi, and where each is in that list.
  held_.clear();
  place_.resize(n);
  for (int v = 0; v < n; ++v)
    if (head_[v] != INT32_MAX) place_[v] = static_cast<int32_t>(held_.size()), held_.push_back(v);
  for (int c = 0; c < k; ++c) {
    const int32_t* order = t.nearest_nodes.data() + static_cast<size_t>(c) * n;
    const int32_t* distance = t.nearest_distances.data() + static_cast<size_t>(c) * n;
    const int limit = std::min(n, static_cast<int>(held_.size()));
    int j = 0;
    while (j < limit && head_[order[j]] == INT32_MAX) ++j;
    int from;
    if (j < limit) {
      from = order[j];
      for (const int32_t d = distance[j]; ++j < n && distance[j] == d;)
        if (head_[order[j]] < head_[from]) from = order[j];
    } else {
      from = held_[0];
      int32_t nearest = t.to_spot[static_cast<size_t>(from) * spots + c];
      for (size_t h = 1; h < held_.size(); ++h) {
        const int v = held_[h];
        const int32_t d = t.to_spot[static_cast<size_t>(v) * spots + c];
        if (d < nearest || (d == nearest && head_[v] < head_[from])) from = v, nearest = d;
      }
    }
    taken[c] = head_[from];
    if (++next_at_[from] < end_at_[from]) {
      head_[from] = taxis_by_node_[next_at_[from]];
    } else {
      head_[from] = INT32_MAX;
      const int last = held_.back();
      held_[place_[from]] = last;
      place_[last] = place_[from];
      held_.pop_back();
    }
  }
}

}  // namespace fleetplay
