#pragma once
// Instantaneous assignment (the paper's "Inst. assign." baseline, Sec. IV-F): every epoch,
// available taxis are matched to outstanding requests by shortest-path travel time, an
// optimal assignment (the paper solves it by Bertsekas' auction, whose name the policy
// keeps; fleetplay by shortest augmenting paths, policy/assignment_solver.h); matched taxis
// head for (and board) their request, unmatched taxis stay. No look at future requests.
// With cover targets (`auction-cover`) the f unmatched taxis instead head for the first f
// cover targets, each target in order taking the nearest of them not yet sent: where the
// next requests are most likely reached from.
#include <climits>
#include <cstdint>
#include <utility>
#include <vector>

#include "graph/distance_columns.h"
#include "policy/assignment_solver.h"
#include "policy/cover_assignment.h"
#include "policy/policy.h"

namespace fleetplay {

// The assignment of available taxis to outstanding requests, as a policy (and as a rollout
// base policy: deterministic, clonable).
class AuctionPolicy : public Policy {
 public:
  explicit AuctionPolicy(const StreetGraph& g);
  // Unmatched taxis head for `cover` (cover_targets(), greedy order) instead of staying.
  AuctionPolicy(const StreetGraph& g, std::vector<int32_t> cover);
  void decide(const State& state, Rng& rng, Controls& out) override;
  std::unique_ptr<Policy> clone() const override { return std::make_unique<AuctionPolicy>(*this); }
  void decide_batch(const State* const* states, int n, Rng& rng, Control* out) override;

  // Matched taxis sent to their requests at once (Control::dispatch: busy until the
  // dropoff) instead of moved one junction toward them (`auction.dispatch = committed`);
  // with `within` (epochs of the planned drive), only those that near their request
  // (`auction.commit_within_s`): a farther one moves and may be matched anew, as without
  // commitment.
  void commit_matches(bool on, int32_t within = INT32_MAX) { commit_ = on, commit_within_ = within; }
  // The assignment's controls for every agent of `state`.
  void controls(const State& state, Control* out);
  // Request index (into state.outstanding) matched to each agent, -1 if none, from the
  // last call.
  const std::vector<int32_t>& matched() const { return matched_; }

 private:
  void send_idle_to_cover(const State& state, Control* out);

  const StreetGraph* g_;
  bool commit_ = false;
  int32_t commit_within_ = INT32_MAX;
  CoverAssignment cover_;
  AssignmentSolver solver_;
  DistanceColumns columns_;  // taxis' travel times to the pickups
  std::vector<int32_t> taxis_, assignment_, matched_, idle_, idle_nodes_, taken_;
  std::vector<int32_t> cost_;  // persons x objects travel times
  std::vector<const int32_t*> rows_;  // each free taxi's row of travel times (columns_ or the graph's)
  std::vector<int32_t> pickups_, slots_;  // per request: its pickup, its column in rows_
};

}  // namespace fleetplay
