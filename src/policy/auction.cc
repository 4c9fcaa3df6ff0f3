#include "policy/auction.h"

namespace fleetplay {

AuctionPolicy::AuctionPolicy(const StreetGraph& g) : g_(&g), columns_(g) {}

AuctionPolicy::AuctionPolicy(const StreetGraph& g, std::vector<int32_t> cover)
    : g_(&g), cover_(g, std::move(cover)), columns_(g) {}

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
  const bool taxis_bid = f <= r;  // the fewer are the persons
  const int persons = taxis_bid ? f : r, objects = taxis_bid ? r : f;
  // cost = travel time; the persons' rows written in order, one loop per layout. The
  // taxis' times to the pickups come from a table of the pickups' own (graph/distance_columns.h).
  cost_.resize(static_cast<size_t>(persons) * objects);
  if (rows_.size() < static_cast<size_t>(f)) rows_.resize(f);  // grown only: most calls need no fill
  pickups_.resize(r);
  slots_.resize(r);
  for (int q = 0; q < r; ++q) pickups_[q] = state.outstanding[q].pickup;
  const int32_t* slot = slots_.data();
  if (columns_.columns(pickups_.data(), r, slots_.data())) {
    for (int t = 0; t < f; ++t) rows_[t] = columns_.row(state.agents[taxis_[t]].node);
  } else {  // more pickups than the table holds
    for (int t = 0; t < f; ++t) rows_[t] = g_->distance_row(state.agents[taxis_[t]].node);
    slot = pickups_.data();
  }
  int32_t* c = cost_.data();
  if (taxis_bid) {
    for (int t = 0; t < f; ++t)
      for (int q = 0; q < r; ++q) *c++ = rows_[t][slot[q]];
  } else {
    for (int q = 0; q < r; ++q) {
      const int32_t p = slot[q];
      for (int t = 0; t < f; ++t) *c++ = rows_[t][p];
    }
  }
  assignment_.resize(persons);
  solver_.solve_costs(persons, objects, cost_.data(), assignment_.data());
  for (int p = 0; p < persons; ++p) {
    const int t = taxis_bid ? p : assignment_[p];
    const int q = taxis_bid ? assignment_[p] : p;
    const int l = taxis_[t];
    matched_[l] = q;
    const Request& req = state.outstanding[q];
    const int32_t node = state.agents[l].node;
    const bool commit = commit_ && rows_[t][slot[q]] <= commit_within_;
    out[l] = node == req.pickup ? Control::pickup(req.id)
             : commit           ? Control::dispatch(req.id)
                                : move_toward(*g_, state.agents[l], req.pickup);
  }
  send_idle_to_cover(state, out);
}

void AuctionPolicy::send_idle_to_cover(const State& state, Control* out) {
  if (cover_.empty()) return;
  idle_.clear();
  idle_nodes_.clear();
  for (int l : taxis_)
    if (matched_[l] < 0) idle_.push_back(l), idle_nodes_.push_back(state.agents[l].node);
  cover_.assign(idle_.data(), idle_nodes_.data(), static_cast<int>(idle_.size()), taken_);
  const std::vector<int32_t>& spots = cover_.spots();
  for (size_t c = 0; c < taken_.size(); ++c) {
    const int l = idle_[taken_[c]];
    if (state.agents[l].node != spots[c]) out[l] = move_toward(*g_, state.agents[l], spots[c]);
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
