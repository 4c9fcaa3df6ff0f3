#include <gtest/gtest.h>

#include "policy/greedy.h"
#include "policy/core_policies.h"
#include "test_support.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

// 3x3 grid, node r*3+c:
//   6 7 8
//   3 4 5
//   0 1 2
class GreedyTest : public ::testing::Test {
 protected:
  StreetGraph g = testing::grid_graph(3, 3);
  PlanningModel model{g};
  GreedyPolicy greedy{model};
  Rng rng{1};
  State with_requests(std::vector<int32_t> taxis, std::vector<std::pair<int, int>> requests) {
    State s = initial_state(taxis);
    std::vector<Request> arrivals;
    for (auto [p, d] : requests) {
      Request r;
      r.pickup = p;
      r.dropoff = d;
      arrivals.push_back(r);
    }
    model.step(s, Controls(taxis.size()), arrivals);
    return s;
  }
  Controls decide(const State& s) {
    Controls u;
    greedy.decide(s, rng, u);
    return u;
  }
};

TEST_F(GreedyTest, StaysWithoutRequests) {
  EXPECT_EQ(decide(initial_state({4}))[0], Control::stay());
}

TEST_F(GreedyTest, PicksUpWhereItStands) {
  EXPECT_EQ(decide(with_requests({4}, {{4, 0}, {5, 0}}))[0], Control::pickup());
}

TEST_F(GreedyTest, HeadsForTheNearestRequest) {
  // Request at 0 (older, 2 away) and at 5 (1 away): goes to 5.
  EXPECT_EQ(decide(with_requests({4}, {{0, 8}, {5, 8}}))[0], Control::move(5));
  // Tie at distance 1: the older request (at 3) wins.
  EXPECT_EQ(decide(with_requests({4}, {{3, 8}, {5, 8}}))[0], Control::move(3));
}

TEST_F(GreedyTest, NoCoordinationBothChaseTheSameRequest) {
  const Controls u = decide(with_requests({0, 8}, {{2, 4}}));
  EXPECT_EQ(u[0], Control::move(g.next_hop(0, 2)));
  EXPECT_EQ(u[1], Control::move(g.next_hop(8, 2)));
}

TEST_F(GreedyTest, OnlyOneTaxiBoardsASingleRequest) {
  const Controls u = decide(with_requests({4, 4}, {{4, 0}, {8, 0}}));
  EXPECT_EQ(u[0], Control::pickup());
  EXPECT_EQ(u[1], Control::move(g.next_hop(4, 8)));
}

TEST_F(GreedyTest, ServesAFarRequestInTheExpectedEpoch) {
  // Request at 8 arrives in epoch 0; the taxi at 0 learns of it at epoch 1, drives 4 edges
  // (epochs 1-4) and boards in epoch 5: wait 5 epochs = total cost 5.
  State s = initial_state({0});
  Request r;
  r.pickup = 8;
  r.dropoff = 0;
  int total = model.step(s, decide(s), {r});
  std::vector<PickupEvent> events;
  for (int k = 1; k <= 5; ++k) total += model.step(s, decide(s), {}, &events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(s.time - 1, 5);
  EXPECT_EQ(total, 5);
}

TEST(Registry, KnowsGreedyAndRejectsUnknownNames) {
  EXPECT_NE(core_policies().find("greedy"), nullptr);
  try {
    core_policies().check({"greedy", "telepathy"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("telepathy"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("greedy"), std::string::npos);
  }
}

}  // namespace
}  // namespace fleetplay
