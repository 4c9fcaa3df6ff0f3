#include "policy/cover_assignment.h"

#include <algorithm>
#include <cassert>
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
  if (k >= static_cast<size_t>(kMemoFromTaxis)) {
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
  if (static_cast<int>(identity_.size()) < f) {
    identity_.resize(f);
    for (int i = 0; i < f; ++i) identity_[i] = i;
  }
  assign(identity_.data(), nodes, f, taken);
}

void CoverAssignment::assign(const int32_t* ids, const int32_t* nodes, int f, std::vector<int32_t>& taken) {
  if (tables_->distances_id != g_->distances_id()) {
    tables_ = make_tables(*g_, tables_->spots);
    memo_ = Memo();
    recent_.clear();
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
  // This call's taxis by id (ascending: the last is the largest), and the remembered answer
  // that differs in the fewest of them.
  assert(std::is_sorted(ids, ids + f) && std::adjacent_find(ids, ids + f) == ids + f);
  const int bound = ids[f - 1] + 1;
  if (static_cast<int>(node_of_.size()) < bound) {
    node_of_.resize(bound, -1);
    index_of_.resize(bound);
    dirty_.resize(bound);
    sent_.resize(bound);
    for (Answer& a : recent_) a.node_of.resize(bound, -1);
  }
  const int ids_known = static_cast<int>(node_of_.size());
  for (int i = 0; i < f; ++i) node_of_[ids[i]] = nodes[i], index_of_[ids[i]] = i;
  const Answer* nearest = nullptr;
  int fewest = f / kRepairFrom + 4;  // more changed taxis than this: solving costs less
  for (const Answer& a : recent_) {
    int differ = 0;
    for (int from = 0; from < ids_known && differ < fewest; from += 64) {  // blocks, to stop early
      const int to = std::min(ids_known, from + 64);
      for (int l = from; l < to; ++l) differ += a.node_of[l] != node_of_[l];
    }
    if (differ < fewest) fewest = differ, nearest = &a;
  }
  if (!nearest || !repair(*nearest, ids, nodes, f, taken)) solve(nodes, f, taken);
  remember(ids, taken);
  for (int i = 0; i < f; ++i) node_of_[ids[i]] = -1;
  slot.nodes.assign(nodes, nodes + f);
  slot.taken = taken;
}

void CoverAssignment::remember(const int32_t* ids, const std::vector<int32_t>& taken) {
  if (static_cast<int>(recent_.size()) < kRecent) {
    recent_.emplace_back();
    recent_next_ = static_cast<int>(recent_.size()) - 1;
  }
  Answer& a = recent_[recent_next_];
  recent_next_ = (recent_next_ + 1) % kRecent;
  a.node_of = node_of_;
  a.taker.resize(taken.size());
  for (size_t c = 0; c < taken.size(); ++c) a.taker[c] = ids[taken[c]];
  a.taker_distance.assign(taken_distance_.begin(), taken_distance_.begin() + taken.size());
}

// The answer for this call's taxis from one for taxis that differ in a few (`changed`: a
// node other than there, or idle in one call only). Spot by spot both answers take the
// nearest taxi not yet sent; a taxi outside `changed` has the same distance in both and,
// while the answers agree, the same standing. So the remembered spot's taxi, if unchanged,
// stays nearest unless a changed one not yet sent is nearer (or as near with a lower id);
// where the answers part, both taxis join `changed`; a spot whose remembered taxi changed
// (or that had none) is solved on its own (nearest_not_sent). False (no answer) where
// `changed` grows past the point where solving costs less.
bool CoverAssignment::repair(const Answer& from, const int32_t* ids, const int32_t* nodes, int f,
                             std::vector<int32_t>& taken) {
  const Tables& t = *tables_;
  const size_t spots = t.spots.size();
  const int k = std::min(f, static_cast<int>(spots));
  const size_t limit = static_cast<size_t>(f / kRepairFrom + 4);
  const int ids_known = static_cast<int>(node_of_.size());
  changed_.clear();
  for (int l = 0; l < ids_known; ++l) {
    dirty_[l] = from.node_of[l] != node_of_[l];
    if (dirty_[l] && node_of_[l] >= 0) changed_.push_back(l);
  }
  not_sent_.resize(f);
  not_sent_place_.resize(f);
  for (int i = 0; i < f; ++i) sent_[ids[i]] = 0, not_sent_[i] = i, not_sent_place_[i] = i;
  if (!t.nearest_nodes.empty()) {  // per node its taxis not yet sent: how many, the first
    waiting_at_.resize(g_->num_nodes());
    first_at_.resize(g_->num_nodes(), -1);
    next_at_same_.resize(f);
    for (int i = f - 1; i >= 0; --i) {
      ++waiting_at_[nodes[i]];
      next_at_same_[i] = first_at_[nodes[i]];
      first_at_[nodes[i]] = i;
    }
  }
  taken.resize(k);
  taken_distance_.resize(k);
  auto distance = [&](int32_t id, int c) { return t.distance(node_of_[id], c); };
  const int known = static_cast<int>(from.taker.size());
  // contested_[c]: a changed taxi is as near spot c as the taxi it took there (one pass over
  // each changed taxi's distances); elsewhere that taxi, if unchanged, is the answer.
  const int compared = std::min(k, known);
  contested_.assign(compared, 0);
  const int32_t* taker_distance = from.taker_distance.data();
  auto contest = [&](int32_t id, int after) {
    const int32_t* row = t.row(node_of_[id]);
    uint8_t* hot = contested_.data();
    for (int c = after; c < compared; ++c) hot[c] |= row[c] <= taker_distance[c];
  };
  for (const int32_t id : changed_) contest(id, 0);
  for (int c = 0; c < k; ++c) {
    const int32_t was = c < known ? from.taker[c] : -1;
    int32_t best = -1, nearest = INT32_MAX;
    if (was >= 0 && !dirty_[was]) {
      best = was, nearest = taker_distance[c];
      if (contested_[c])
        for (const int32_t id : changed_) {
          if (sent_[id]) continue;
          const int32_t d = distance(id, c);
          if (d < nearest || (d == nearest && id < best)) best = id, nearest = d;
        }
    } else {
      best = nearest_not_sent(c, ids, nodes, f);
      nearest = distance(best, c);
    }
    if (best != was) {
      if (was >= 0 && !dirty_[was]) {
        dirty_[was] = 1;
        if (node_of_[was] >= 0) changed_.push_back(was), contest(was, c + 1);
      }
      dirty_[best] = 1;  // sent here, not there: never a candidate again, so not in changed_
      if (changed_.size() > limit) {
        clear_waiting(nodes, f);
        return false;
      }
    }
    sent_[best] = 1;
    const int32_t i = index_of_[best], last = not_sent_.back();
    not_sent_[not_sent_place_[i]] = last;
    not_sent_place_[last] = not_sent_place_[i];
    not_sent_.pop_back();
    taken[c] = i;
    taken_distance_[c] = nearest;
    if (!t.nearest_nodes.empty()) --waiting_at_[node_of_[best]];
  }
  clear_waiting(nodes, f);
  return true;
}

void CoverAssignment::clear_waiting(const int32_t* nodes, int f) {
  if (!tables_->nearest_nodes.empty())
    for (int i = 0; i < f; ++i) waiting_at_[nodes[i]] = 0, first_at_[nodes[i]] = -1;
}

// Spot c's nearest taxi not yet sent, the lowest id on ties: along the spot's nodes nearest
// first (waiting_at_: each node's taxis not yet sent) to the first distance with one, then
// the first such taxi at a node at that distance; or, without the spots' node orders or
// where the walk gets longer than the taxis not yet sent (late spots), a scan of those.
int32_t CoverAssignment::nearest_not_sent(int c, const int32_t* ids, const int32_t* nodes, int f) {
  const Tables& t = *tables_;
  if (!t.nearest_nodes.empty()) {
    // The first taxi not yet sent at node v (first_at_, then next_at_same_).
    auto first_not_sent = [&](int32_t v) {
      int32_t i = first_at_[v];
      while (sent_[ids[i]]) i = next_at_same_[i];
      first_at_[v] = i;  // the ones passed over stay sent
      return i;
    };
    const int n = g_->num_nodes();
    const int32_t* order = t.nearest_nodes.data() + static_cast<size_t>(c) * n;
    const int32_t* distance = t.nearest_distances.data() + static_cast<size_t>(c) * n;
    const int limit = std::min(n, static_cast<int>(not_sent_.size()));
    int j = 0;
    while (j < limit && waiting_at_[order[j]] == 0) ++j;
    if (j < limit) {
      int32_t best = first_not_sent(order[j]);
      for (const int32_t d = distance[j]; ++j < n && distance[j] == d;)
        if (waiting_at_[order[j]] > 0) best = std::min(best, first_not_sent(order[j]));
      return ids[best];
    }
  }
  int32_t best = -1, nearest = INT32_MAX;
  for (const int32_t i : not_sent_) {
    const int32_t d = t.distance(nodes[i], c);
    if (d < nearest || (d == nearest && i < best)) best = i, nearest = d;
  }
  return ids[best];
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
    const int32_t* row = t.row(nodes[i]);
    for (int c = 0; c < k; ++c) by_spot_[static_cast<size_t>(c) * f + i] = row[c];
  }
  taken_mask_.assign(f, 0);
  taken_distance_.resize(k);
  for (int c = 0; c < k; ++c) {
    const int32_t* d = by_spot_.data() + static_cast<size_t>(c) * f;
    int32_t nearest = INT32_MAX;
    for (int i = 0; i < f; ++i) nearest = std::min(nearest, d[i] | taken_mask_[i]);
    int best = 0;
    while ((d[best] | taken_mask_[best]) != nearest) ++best;  // the lowest index at that distance
    taken[c] = best;
    taken_distance_[c] = nearest;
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
  taken_distance_.resize(k);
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
      taken_distance_[c] = distance[j];
      for (const int32_t d = distance[j]; ++j < n && distance[j] == d;)
        if (head_[order[j]] < head_[from]) from = order[j];
    } else {
      from = held_[0];
      int32_t nearest = t.distance(from, c);
      for (size_t h = 1; h < held_.size(); ++h) {
        const int v = held_[h];
        const int32_t d = t.distance(v, c);
        if (d < nearest || (d == nearest && head_[v] < head_[from])) from = v, nearest = d;
      }
      taken_distance_[c] = nearest;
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
