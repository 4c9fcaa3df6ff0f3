#include <gtest/gtest.h>

#include <vector>

#include "graph/distance_columns.h"
#include "graph/street_graph.h"
#include "test_support.h"

namespace fleetplay {
namespace {

// Every junction's row at every target's column against the graph's own table.
void expect_rows_match(const StreetGraph& g, const DistanceColumns& cols, const std::vector<int32_t>& targets,
                       const std::vector<int32_t>& slots) {
  for (size_t i = 0; i < targets.size(); ++i)
    for (int v = 0; v < g.num_nodes(); ++v)
      ASSERT_EQ(cols.row(v)[slots[i]], g.distance(v, targets[i])) << v << " -> " << targets[i];
}

TEST(DistanceColumns, RowsHoldEachJunctionsTimesToTheTargets) {
  const StreetGraph g = testing::grid_graph(3, 3);
  DistanceColumns cols(g);
  const std::vector<int32_t> targets = {4, 0, 4, 8};
  std::vector<int32_t> slots(targets.size(), -1);
  ASSERT_TRUE(cols.columns(targets.data(), 4, slots.data()));
  EXPECT_EQ(slots[0], slots[2]);  // one column per target
  EXPECT_NE(slots[0], slots[1]);
  expect_rows_match(g, cols, targets, slots);
  EXPECT_EQ(cols.row(0)[slots[3]], 4);  // corner to corner of the 3 x 3 grid
}

TEST(DistanceColumns, StaysRightWhenItFillsUpAndGrows) {
  const StreetGraph g = testing::grid_graph(9, 9);  // 81 targets: more than the first 32 columns
  DistanceColumns cols(g);
  // One target a call, then all in one call, then a few again: every call's slots right.
  for (int32_t t = 0; t < g.num_nodes(); ++t) {
    int32_t slot = -1;
    ASSERT_TRUE(cols.columns(&t, 1, &slot));
    for (int v = 0; v < g.num_nodes(); ++v) ASSERT_EQ(cols.row(v)[slot], g.distance(v, t));
  }
  std::vector<int32_t> all(g.num_nodes());
  for (int t = 0; t < g.num_nodes(); ++t) all[t] = (t * 7) % g.num_nodes();
  std::vector<int32_t> slots(all.size());
  ASSERT_TRUE(cols.columns(all.data(), static_cast<int>(all.size()), slots.data()));
  expect_rows_match(g, cols, all, slots);
  const std::vector<int32_t> few = {80, 3, 80};
  std::vector<int32_t> few_slots(3);
  ASSERT_TRUE(cols.columns(few.data(), 3, few_slots.data()));
  expect_rows_match(g, cols, few, few_slots);
}

TEST(DistanceColumns, DeclinesMoreTargetsThanItHolds) {
  const StreetGraph g = testing::grid_graph(2, 2);
  DistanceColumns cols(g);
  const std::vector<int32_t> many(DistanceColumns::kMaxColumns + 1, 3);
  std::vector<int32_t> slots(many.size(), -7);
  EXPECT_FALSE(cols.columns(many.data(), static_cast<int>(many.size()), slots.data()));
  EXPECT_EQ(slots[0], -7);
}

TEST(DistanceColumns, FollowsNewEdgeTimes) {
  StreetGraph g = testing::grid_graph(1, 3);  // 0 - 1 - 2, two-way
  const StreetGraph copy = g;
  EXPECT_EQ(copy.distances_id(), g.distances_id());  // the same tables
  DistanceColumns cols(g);
  const int32_t target = 2;
  int32_t slot = -1;
  ASSERT_TRUE(cols.columns(&target, 1, &slot));
  EXPECT_EQ(cols.row(0)[slot], 2);
  std::vector<int32_t> epochs(g.num_edges(), 1);
  epochs[g.edge_between(1, 2)] = 5;  // a jam from 1 to 2
  ASSERT_TRUE(g.set_edge_epochs(epochs));
  EXPECT_NE(copy.distances_id(), g.distances_id());
  ASSERT_TRUE(cols.columns(&target, 1, &slot));
  EXPECT_EQ(cols.row(0)[slot], 6);
  EXPECT_EQ(cols.row(1)[slot], 5);
}

}  // namespace
}  // namespace fleetplay
