#pragma once
// Instantaneous assignment (the paper's "Inst. assign." baseline, Sec. IV-F): every epoch,
// available taxis are matched to outstanding requests by shortest-path travel time with
// Bertsekas' auction algorithm; matched taxis head for (and board) their request,
// unmatched taxis stay. No look at future requests. With cover targets (`auction-cover`)
// the f unmatched taxis instead head for the first f cover targets, each target in order
// taking the nearest of them not yet sent: where the next requests are most likely reached
// from.
#include <cstdint>
#include <utility>
#include <vector>

#include "policy/cover_assignment.h"
#include "policy/policy.h"

namespace fleetplay {

// Forward auction for the asymmetric assignment problem with persons <= objects, every
// person assigned, maximising the total integer benefit. Benefits are scaled by
// (persons + 1) and bids raise prices by at least 1, which makes the result exactly
// optimal (Bertsekas 1988, eps < 1/persons). Unassigned objects keep price 0, which keeps
// the asymmetric case optimal too. Reuses its buffers between calls.
//
// With many more objects than persons (100 free taxis, 14 requests bidding) a bid that scans
// every object is the cost: each person first bids among its `persons + 4` best objects,
// and scans them all only when that bid could differ: when its second-best value there is
// not above the best benefit outside them (prices only rise, so no outside object is
// worth more). Every bid, so the result, is the one of the full scan (tests:
// Auction.CandidateBidsGiveTheFullScansAssignment).
class AuctionSolver {
 public:
  // Problems with fewer objects than `candidates_from` scan every object in every bid.
  explicit AuctionSolver(int candidates_from = kCandidatesFrom) : candidates_from_(candidates_from) {}
  // benefit[i * objects + j]; assignment[i] = object of person i. Returns the total benefit.
  int64_t solve(int persons, int objects, const int64_t* benefit, int32_t* assignment);

  static constexpr int kCandidatesFrom = 32;
  static constexpr int kExtraCandidates = 4;

 private:
  // Person i's best `k` objects in index order (candidates_), and the best benefit outside
  // them times `scale` (outside_), from its benefits `a`.
  void pick_candidates(int i, int objects, const int64_t* a, int k, int64_t scale);
  static constexpr int kFullScanBids = 3;

  int candidates_from_;
  std::vector<int64_t> price_, outside_;
  std::vector<int32_t> owner_, queue_, candidates_, order_, bids_;
};

// The assignment of available taxis to outstanding requests, as a policy (and as a rollout
// base policy: deterministic, clonable).
class AuctionPolicy : public Policy {
 public:
  explicit AuctionPolicy(const StreetGraph& g) : g_(&g) {}
  // Unmatched taxis head for `cover` (cover_targets(), greedy order) instead of staying.
  AuctionPolicy(const StreetGraph& g, std::vector<int32_t> cover);
  void decide(const State& state, Rng& rng, Controls& out) override;
  std::unique_ptr<Policy> clone() const override { return std::make_unique<AuctionPolicy>(*this); }
  void decide_batch(const State* const* states, int n, Rng& rng, Control* out) override;

  // The assignment's controls for every agent of `state`.
  void controls(const State& state, Control* out);
  // Request index (into state.outstanding) matched to each agent, -1 if none, from the
  // last call.
  const std::vector<int32_t>& matched() const { return matched_; }

 private:
  void send_idle_to_cover(const State& state, Control* out);

  const StreetGraph* g_;
  CoverAssignment cover_;
  AuctionSolver solver_;
  std::vector<int32_t> taxis_, assignment_, matched_, idle_, idle_nodes_, taken_;
  std::vector<int64_t> benefit_;
  std::vector<const int32_t*> rows_;  // each free taxi's row of travel times
};

}  // namespace fleetplay
