#include "policy/cover_assignment.h"

#include <gtest/gtest.h>

#include <vector>

#include "graph/street_graph.h"
#include "test_support.h"
#include "util/rng.h"

namespace fleetplay {
namespace {

// The definition: spot by spot, the nearest taxi not yet sent, the lowest index on ties.
std::vector<int32_t> plain_scan(const StreetGraph& g, const std::vector<int32_t>& spots, const std::vector<int32_t>& nodes) {
  std::vector<int32_t> taken;
  std::vector<bool> sent(nodes.size(), false);
  for (size_t c = 0; c < spots.size() && c < nodes.size(); ++c) {
    int best = -1;
    for (size_t i = 0; i < nodes.size(); ++i)
      if (!sent[i] && (best < 0 || g.distance(nodes[i], spots[c]) < g.distance(nodes[best], spots[c])))
        best = static_cast<int>(i);
    sent[best] = true;
    taken.push_back(best);
  }
  return taken;
}

// On the 3x3 grid (0 1 2 / 3 4 5 / 6 7 8): spot 8 takes the taxi at 5 (one away), spot 0
// the first of the two at 1 (a tie broken by index), spot 4 the other one at 1.
TEST(CoverAssignment, NearestTaxiPerSpotInOrder) {
  const StreetGraph g = testing::grid_graph(3, 3);
  CoverAssignment cover(g, {8, 0, 4});
  std::vector<int32_t> taken;
  const std::vector<int32_t> nodes = {1, 5, 1, 6};
  cover.assign(nodes.data(), 4, taken);
  EXPECT_EQ(taken, (std::vector<int32_t>{1, 0, 2}));
  // Fewer taxis than spots: only the first spots are served.
  cover.assign(nodes.data(), 1, taken);
  EXPECT_EQ(taken, (std::vector<int32_t>{0}));
}

// The walk over each spot's nearest nodes and its fallback scan give the plain scan's
// answer: taxis piled on a node, parked on spots, spread out, more and fewer than spots.
TEST(CoverAssignment, AgreesWithThePlainScan) {
  const StreetGraph g = testing::grid_graph(6, 7);
  Rng rng(5);
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<int32_t> spots;
    const int k = 1 + rng.below(20);
    while (static_cast<int>(spots.size()) < k) {
      const int32_t v = rng.below(g.num_nodes());
      if (std::find(spots.begin(), spots.end(), v) == spots.end()) spots.push_back(v);
    }
    CoverAssignment cover(g, spots);
    std::vector<int32_t> nodes(1 + rng.below(30)), taken;
    for (int32_t& v : nodes)
      v = rng.below(3) == 0 ? spots[rng.below(k)] : (rng.below(4) == 0 ? 0 : rng.below(g.num_nodes()));
    for (int repeat = 0; repeat < 2; ++repeat) {  // scratch left from a call changes nothing
      cover.assign(nodes.data(), static_cast<int>(nodes.size()), taken);
      ASSERT_EQ(taken, plain_scan(g, spots, nodes)) << "trial " << trial;
    }
  }
}

// An operator's fleet (200 idle taxis or more) walks each spot's nodes nearest first instead
// of scanning every taxi: the same answer, ties included (a grid's distances tie a lot).
TEST(CoverAssignment, AFleetThatWalksAgreesWithThePlainScan) {
  const StreetGraph g = testing::grid_graph(20, 20);
  Rng rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<int32_t> spots;
    const int k = 200 + rng.below(150);
    while (static_cast<int>(spots.size()) < k) {
      const int32_t v = rng.below(g.num_nodes());
      if (std::find(spots.begin(), spots.end(), v) == spots.end()) spots.push_back(v);
    }
    CoverAssignment cover(g, spots);
    std::vector<int32_t> nodes(200 + rng.below(250)), taken;
    for (int32_t& v : nodes) v = rng.below(3) == 0 ? spots[rng.below(k)] : rng.below(g.num_nodes());
    cover.assign(nodes.data(), static_cast<int>(nodes.size()), taken);
    ASSERT_EQ(taken, plain_scan(g, spots, nodes)) << "trial " << trial;
  }
}

// The lookahead's calls: a fleet that changes a few taxis from call to call (moved, or
// joining and leaving the idle ones), answered from remembered answers by taxi id and
// repaired: the plain scan's answer every time, small fleets (the scan) and operator's (the
// walk), fewer spots than taxis, calls that go back to an older fleet, ties everywhere.
TEST(CoverAssignment, RepairedAnswersAgreeWithThePlainScan) {
  const StreetGraph g = testing::grid_graph(20, 20);
  Rng rng(11);
  int repaired_calls = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const int fleet = trial % 2 ? 30 + rng.below(40) : 220 + rng.below(170);
    std::vector<int32_t> spots;
    const int k = trial % 4 == 1 ? 8 : std::min(g.num_nodes(), trial % 3 == 0 ? fleet + 10 : fleet - 5);
    while (static_cast<int>(spots.size()) < k) {
      const int32_t v = rng.below(g.num_nodes());
      if (std::find(spots.begin(), spots.end(), v) == spots.end()) spots.push_back(v);
    }
    CoverAssignment cover(g, spots);
    std::vector<int32_t> node_of(fleet), start;  // every taxi's node; idle: below
    std::vector<uint8_t> idle(fleet);
    for (int l = 0; l < fleet; ++l) {
      node_of[l] = rng.below(4) == 0 ? spots[rng.below(k)] : rng.below(g.num_nodes());
      idle[l] = rng.below(10) != 0;
    }
    const std::vector<int32_t> first_nodes = node_of;
    const std::vector<uint8_t> first_idle = idle;
    for (int call = 0; call < 60; ++call) {
      if (call == 40) node_of = first_nodes, idle = first_idle;  // back to the first fleet
      const int changes = rng.below(4) == 0 ? rng.below(fleet) : rng.below(4);
      for (int j = 0; j < changes; ++j) {
        const int l = rng.below(fleet);
        if (rng.below(3) == 0) idle[l] = !idle[l];
        else node_of[l] = rng.below(2) ? spots[rng.below(k)] : rng.below(g.num_nodes());
      }
      std::vector<int32_t> ids, nodes, taken;
      for (int l = 0; l < fleet; ++l)
        if (idle[l]) ids.push_back(l), nodes.push_back(node_of[l]);
      if (nodes.empty()) continue;
      cover.assign(ids.data(), nodes.data(), static_cast<int>(nodes.size()), taken);
      ASSERT_EQ(taken, plain_scan(g, spots, nodes)) << "trial " << trial << " call " << call;
      repaired_calls += nodes.size() >= 16 && changes < 4;
    }
  }
  EXPECT_GT(repaired_calls, 500);
}

// New edge times renew the distances to the spots, and the remembered answers with them
// (16 taxis: enough to be remembered).
TEST(CoverAssignment, FollowsNewEdgeTimes) {
  StreetGraph g = testing::grid_graph(1, 3);  // 0 - 1 - 2, two-way
  CoverAssignment cover(g, {1});
  std::vector<int32_t> nodes(16, 2);
  for (int i = 0; i < 8; ++i) nodes[i] = 0;  // eight taxis at 0, eight at 2, all one from the spot
  std::vector<int32_t> taken;
  cover.assign(nodes.data(), 16, taken);
  EXPECT_EQ(taken, (std::vector<int32_t>{0}));  // a tie: the lowest index
  std::vector<int32_t> epochs(g.num_edges(), 1);
  epochs[g.edge_between(0, 1)] = 5;  // a jam from 0 to 1
  ASSERT_TRUE(g.set_edge_epochs(epochs));
  cover.assign(nodes.data(), 16, taken);
  EXPECT_EQ(taken, (std::vector<int32_t>{8}));  // the first taxi at 2
  cover.assign(nodes.data(), 3, taken);  // without the memo too
  EXPECT_EQ(taken, (std::vector<int32_t>{0}));  // all three at 0: the lowest index
}

}  // namespace
}  // namespace fleetplay
