#pragma once
// The taxis the auction leaves without a request, sent to the cover spots (cover_targets(),
// greedy order): spot by spot, the most useful first, each taking the nearest idle taxi not
// yet sent (the lowest index on ties).
//
// As a rollout base this runs at every step of every trajectory, where solving it each time
// (spots x taxis) made rollout over auction-cover 8x slower than over auction with 100 taxis
// on the whole SF extract. The answer depends only on the idle taxis' nodes, and the
// lookahead's trajectories meet the same ones again and again (70-80% of its calls there):
// a fleet of more than a few taxis remembers its last answers, keyed by those nodes, and
// gives the same answer as solving (tests/cover_assignment_test.cc). Solving itself is
// a pass over a spot-major copy of the taxis' distances per spot (spots x taxis), or, for
// an operator's fleet, a walk over each spot's nodes nearest first to the first node with a
// taxi not yet sent, or over the nodes still holding one where that is shorter: with 100
// taxis the walk saved no more than 10% (bench/bench_cover.cc), with 500 idle taxis it
// reads a tenth of the scan's 250,000 (38 us a call against 316 us). New edge times (StreetGraph::distances_id) renew
// the tables.
#include <cstdint>
#include <memory>
#include <vector>

namespace fleetplay {

class StreetGraph;

class CoverAssignment {
 public:
  CoverAssignment() = default;
  CoverAssignment(const StreetGraph& g, std::vector<int32_t> spots);

  bool empty() const { return !tables_ || tables_->spots.empty(); }
  const std::vector<int32_t>& spots() const;
  // Idle taxis at nodes[0..f): taken[c] is the index (into nodes) of the taxi spot c
  // takes, for the first min(f, spots) spots.
  void assign(const int32_t* nodes, int f, std::vector<int32_t>& taken);

 private:
  struct Tables {  // immutable after construction: clones share them
    std::vector<int32_t> spots;
    std::vector<int32_t> to_spot;  // [v * spots + c] = distance(v, spots[c])
    // Per spot c, every node nearest first (ties: the lower node): [c * nodes + i]. Only
    // with kWalkFromTaxis spots or more (a fleet that large walks).
    std::vector<int32_t> nearest_nodes, nearest_distances;  // the node, its distance to the spot
    uint64_t distances_id = 0;     // the graph's tables to_spot was read from
  };
  static std::shared_ptr<const Tables> make_tables(const StreetGraph& g, std::vector<int32_t> spots);
  void solve(const int32_t* nodes, int f, std::vector<int32_t>& taken);
  void walk(const int32_t* nodes, int f, std::vector<int32_t>& taken);

  // The remembered answers: a slot per hash of the nodes, the nodes themselves to compare.
  // A cache: a copy starts empty.
  struct Memo {
    struct Slot {
      std::vector<int32_t> nodes, taken;
    };
    std::vector<Slot> slots;
    Memo() = default;
    Memo(const Memo&) {}
    Memo& operator=(const Memo&) { slots.clear(); return *this; }
  };
  static constexpr int kMemoSlots = 4096;
  static constexpr int kMemoFromTaxis = 16;  // below, solving costs less than remembering
  static constexpr int kWalkFromTaxis = 200;  // from here the walk reads less than the scan

  const StreetGraph* g_ = nullptr;
  std::shared_ptr<const Tables> tables_;  // made again (and the memo emptied) when g_'s distances change
  std::vector<int32_t> by_spot_, taken_mask_;  // per call
  // walk(): the taxis by node, per node the first not yet sent, the nodes holding one.
  std::vector<int32_t> next_at_, end_at_, taxis_by_node_, head_, held_, place_;
  Memo memo_;
};

}  // namespace fleetplay
