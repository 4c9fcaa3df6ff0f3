#pragma once
// Travel times from every junction to a small working set of targets, in a table of their
// own (a row per junction, a column per target): the gathers a base policy makes at each
// step of each lookahead trajectory (every free taxi's distance to every waiting request's
// pickup) then read a few cache lines per taxi instead of a line of the graph's n x n table
// per pair, which beyond a few hundred junctions no cache level holds (SF large: 2.4 MB;
// the pairs' misses were a fifth of a rollout decision over auction, perf). The lookahead's
// pickups repeat: the waiting requests and the futures' arrivals of one decision.
//
// A column is filled the first time its target is asked for; the table keeps at most
// kMaxColumns (32 at first, twice as many each time it fills up) and starts afresh when full. It follows the graph's
// distances_id(): new edge times empty it. A copy is a cache of its own.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fleetplay {

class StreetGraph;

class DistanceColumns {
 public:
  explicit DistanceColumns(const StreetGraph& g) : g_(&g) {}

  // The column of each of targets[0..k) in slots[0..k), filling the missing ones; rows
  // read afterwards (row()) are valid until the next call. False (and nothing written)
  // where k > kMaxColumns: the caller reads the graph's own table.
  bool columns(const int32_t* targets, int k, int32_t* slots);
  // Junction v's travel times to the targets, by column: row(v)[slots[i]] = distance(v, targets[i]).
  const int32_t* row(int32_t v) const { return table_.data() + static_cast<size_t>(v) * stride_; }

  static constexpr int kMaxColumns = 1024;

 private:
  void start(int stride);  // an empty table of `stride` columns
  int32_t fill(int32_t target);

  const StreetGraph* g_;
  uint64_t distances_id_ = 0;  // of the graph's tables the columns hold
  int stride_ = 0, used_ = 0;
  std::vector<int32_t> table_;      // [v * stride_ + c]
  std::vector<int32_t> column_of_;  // by target node, -1 without a column
};

}  // namespace fleetplay
