#include "policy/auction.h"

#include <algorithm>
#include <limits>

namespace fleetplay {

int64_t AuctionSolver::solve(int persons, int objects, const int64_t* benefit, int32_t* assignment) {
  const int64_t scale = persons + 1;
  price_.assign(objects, 0);
  owner_.assign(objects, -1);
  queue_.clear();
  for (int i = persons - 1; i >= 0; --i) {
    queue_.push_back(i);
    assignment[i] = -1;
  }
  constexpr int64_t kNone = std::numeric_limits<int64_t>::min() / 4;
  while (!queue_.empty()) {
    const int i = queue_.back();  // lowest unassigned person first
    queue_.pop_back();
    const int64_t* a = benefit + static_cast<size_t>(i) * objects;
    int best = -1;
    int64_t v1 = kNone, v2 = kNone;
    for (int j = 0; j < objects; ++j) {
      const int64_t v = a[j] * scale - price_[j];
      if (v > v1) {
        v2 = v1;
        v1 = v;
        best = j;
      } else if (v > v2) {
        v2 = v;
      }
    }
    // With a single object there is no competitor: raise by eps alone.
    price_[best] += (v2 == kNone ? 0 : v1 - v2) + 1;
    if (owner_[best] >= 0) {
      assignment[owner_[best]] = -1;
      queue_.push_back(owner_[best]);
    }
    owner_[best] = i;
    assignment[i] = best;
  }
  int64_t total = 0;
  for (int i = 0; i < persons; ++i) total += benefit[static_cast<size_t>(i) * objects + assignment[i]];
  return total;
}

AuctionPolicy::AuctionPolicy(const StreetGraph& g, std::vector<int32_t> cover) : g_(&g), cover_(std::move(cover)) {
  const size_t k = cover_.size();
  to_cover_.resize(static_cast<size_t>(g.num_nodes()) * k);
  for (int v = 0; v < g.num_nodes(); ++v)
    for (size_t c = 0; c < k; ++c) to_cover_[v * k + c] = g.distance(v, cover_[c]);
}

void AuctionPolicy::controls(const State& state, Control* out) {
  const int m = static_cast<int>(state.agents.size());
  const int r = static_cast<int>(state.outstanding.size());
  matched_.assign(m, -1);
  taxis_.clear();
  for (int l = 0; l < m; ++l) {
    out[l] = Control::stay();
    if (state.agents[l].available()) taxis_.push_back(l);
  }
  const int f = static_cast<int>(taxis_.size());
  if (f == 0) return;
  if (r == 0) {
    send_idle_to_cover(state, out);
    return;
  }
  const bool taxis_bid = f <= r;
  const int persons = taxis_bid ? f : r, objects = taxis_bid ? r : f;
  benefit_.resize(static_cast<size_t>(persons) * objects);
  for (int t = 0; t < f; ++t) {
    const int32_t* dist = g_->distance_row(state.agents[taxis_[t]].node);
    for (int q = 0; q < r; ++q) {
      const int64_t b = -static_cast<int64_t>(dist[state.outstanding[q].pickup]);
      benefit_[taxis_bid ? static_cast<size_t>(t) * r + q : static_cast<size_t>(q) * f + t] = b;
    }
  }
  assignment_.resize(persons);
  solver_.solve(persons, objects, benefit_.data(), assignment_.data());
  for (int p = 0; p < persons; ++p) {
    const int t = taxis_bid ? p : assignment_[p];
    const int q = taxis_bid ? assignment_[p] : p;
    const int l = taxis_[t];
    matched_[l] = q;
    const Request& req = state.outstanding[q];
    const int32_t node = state.agents[l].node;
    out[l] = node == req.pickup ? Control::pickup(req.id) : move_toward(*g_, state.agents[l], req.pickup);
  }
  send_idle_to_cover(state, out);
}

void AuctionPolicy::send_idle_to_cover(const State& state, Control* out) {
  if (cover_.empty()) return;
  idle_.clear();
  for (int l : taxis_)
    if (matched_[l] < 0) idle_.push_back(l);
  const int f = static_cast<int>(idle_.size());
  const int k = std::min(f, static_cast<int>(cover_.size()));
  if (k == 0) return;
  // Spot by spot in greedy order (the most useful first), each the nearest idle taxi not yet
  // sent: O(k f). The auction for this square assignment cost 4x the plain auction's decision
  // as a rollout base (its price wars over taxis at equal distances).
  sent_.assign(f, 0);
  for (int c = 0; c < k; ++c) {
    int best = -1;
    int32_t best_d = 0;
    for (int t = 0; t < f; ++t) {
      if (sent_[t]) continue;
      const int32_t d = to_cover_[static_cast<size_t>(state.agents[idle_[t]].node) * cover_.size() + c];
      if (best < 0 || d < best_d) best = t, best_d = d;
    }
    sent_[best] = 1;
    const int l = idle_[best];
    if (state.agents[l].node != cover_[c]) out[l] = move_toward(*g_, state.agents[l], cover_[c]);
  }
}

void AuctionPolicy::decide(const State& state, Rng& /*rng*/, Controls& out) {
  out.resize(state.agents.size());
  controls(state, out.data());
}

void AuctionPolicy::decide_batch(const State* const* states, int n, Rng& /*rng*/, Control* out) {
  for (int i = 0; i < n; ++i) {
    controls(*states[i], out);
    out += states[i]->agents.size();
  }
}

}  // namespace fleetplay
