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
//
// Where the memo has no answer, the lookahead's calls still mostly differ from a recent one
// in a few taxis (the same step of the trajectory before, with another first control): a
// fleet remembers its last kRecent answers by taxi (ids) and, from the one nearest, repeats
// each spot's taxi unless one of the taxis that differ is nearer, solving anew only the
// spots whose taxi is gone (see repair()).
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
  // takes, for the first min(f, spots) spots. ids[0..f) name the taxis, ascending (a taxi
  // keeps its id from call to call; the answers depend on the nodes alone); without ids,
  // a taxi is its index.
  void assign(const int32_t* ids, const int32_t* nodes, int f, std::vector<int32_t>& taken);
  void assign(const int32_t* nodes, int f, std::vector<int32_t>& taken);

 private:
  struct Tables {  // immutable after construction: clones share them
    std::vector<int32_t> spots;
    std::vector<int32_t> to_spot;  // [v * spots + c] = distance(v, spots[c])
    // Per spot c, every node nearest first (ties: the lower node): [c * nodes + i]. Only
    // with kMemoFromTaxis spots or more (a fleet that large walks, or repairs answers).
    std::vector<int32_t> nearest_nodes, nearest_distances;  // the node, its distance to the spot
    uint64_t distances_id = 0;     // the graph's tables to_spot was read from
    const int32_t* row(int32_t v) const { return to_spot.data() + static_cast<size_t>(v) * spots.size(); }
    int32_t distance(int32_t v, int c) const { return row(v)[c]; }
  };
  static std::shared_ptr<const Tables> make_tables(const StreetGraph& g, std::vector<int32_t> spots);
  void solve(const int32_t* nodes, int f, std::vector<int32_t>& taken);
  void walk(const int32_t* nodes, int f, std::vector<int32_t>& taken);
  // One remembered answer by taxi: node_of[id] (-1: not idle), taker[c] the id spot c took
  // and taker_distance[c] its way there.
  struct Answer {
    std::vector<int32_t> node_of, taker, taker_distance;
  };
  bool repair(const Answer& from, const int32_t* ids, const int32_t* nodes, int f, std::vector<int32_t>& taken);
  int32_t nearest_not_sent(int c, const int32_t* ids, const int32_t* nodes, int f);
  void clear_waiting(const int32_t* nodes, int f);
  void remember(const int32_t* ids, const std::vector<int32_t>& taken);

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
  static constexpr int kRepairFrom = 4;  // repaired where fewer than a quarter of the taxis (+4) changed
  static constexpr int kRecent = 40;  // answers kept to repair: a lookahead's steps and a few more

  const StreetGraph* g_ = nullptr;
  std::shared_ptr<const Tables> tables_;  // made again (and the memo emptied) when g_'s distances change
  std::vector<int32_t> by_spot_, taken_mask_;  // per call
  // walk(): the taxis by node, per node the first not yet sent, the nodes holding one.
  std::vector<int32_t> next_at_, end_at_, taxis_by_node_, head_, held_, place_;
  Memo memo_;
  // repair(): the answers kept (a ring), this call's taxis by id.
  std::vector<Answer> recent_;
  int recent_next_ = 0;
  std::vector<int32_t> node_of_, index_of_, identity_, changed_, waiting_at_, first_at_, next_at_same_, not_sent_,
      not_sent_place_;
  std::vector<int32_t> taken_distance_;  // per spot, the way of its taxi (solve, walk, repair)
  std::vector<uint8_t> dirty_, sent_, contested_;
};

}  // namespace fleetplay
