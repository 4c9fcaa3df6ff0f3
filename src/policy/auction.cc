#include "policy/auction.h"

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
  if (f == 0 || r == 0) return;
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
