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

}  // namespace fleetplay
