#include <gtest/gtest.h>

#include <random>

#include "policy/greedy.h"
#include "policy/greedy_step.h"
#include "test_support.h"

namespace fleetplay {
namespace {

void expect_same(const State& a, const State& b) {
  ASSERT_EQ(a.time, b.time);
  ASSERT_EQ(a.next_request_id, b.next_request_id);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (size_t l = 0; l < a.agents.size(); ++l) {
    const Agent &x = a.agents[l], &y = b.agents[l];
    ASSERT_EQ(x.node, y.node) << "agent " << l;
    ASSERT_EQ(x.transit, y.transit) << "agent " << l;
    ASSERT_EQ(x.tau, y.tau) << "agent " << l;
    ASSERT_EQ(x.dropoff, y.dropoff) << "agent " << l;
    ASSERT_EQ(x.street, y.street) << "agent " << l;
  }
  ASSERT_EQ(a.outstanding.size(), b.outstanding.size());
  for (size_t i = 0; i < a.outstanding.size(); ++i) {
    const Request &x = a.outstanding[i], &y = b.outstanding[i];
    ASSERT_TRUE(x.id == y.id && x.pickup == y.pickup && x.dropoff == y.dropoff && x.arrival == y.arrival)
        << "request " << i;
  }
}

// The lookahead's fused step against what it stands for, greedy's controls carried out by the
// model's step: the same states and stage costs, step after step, on random episodes of a 4x4
// grid with edges of one epoch and of three, with and without a dropoff dwell, with rides
// longer than their shortest path; taxis start bunched and requests arrive where taxis stand,
// so several taxis board at one junction in one step.
TEST(GreedyStep, IsGreedysControlsCarriedOutByTheModelsStep) {
  int shared_boardings = 0;  // steps where two taxis boarded at the same junction
  for (int variant = 0; variant < 4; ++variant) {
    GraphOptions o;
    if (variant & 1) {
      o.edge_time = EdgeTime::kFreeFlow;
      o.epoch_s = 4;  // 100 m at 10 m/s: 3 epochs a street
    }
    const StreetGraph g = testing::grid_graph(4, 4, o);
    ASSERT_EQ(g.distance(0, 1), (variant & 1) ? 3 : 1);
    PlanningModel model(g, (variant & 2) ? 2 : 0);
    for (int id = 0; id < 400; id += 7) model.set_ride_delta(id, id % 3);
    ASSERT_TRUE(greedy_step_covers(model));
    std::mt19937 rng(variant);
    auto uniform = [&rng](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
    std::vector<int32_t> scratch;
    for (int episode = 0; episode < 150; ++episode) {
      std::vector<int32_t> nodes(1 + uniform(6));
      for (int32_t& v : nodes) v = uniform(3);
      State fused = initial_state(nodes), plain = fused;
      for (int k = 0; k < 40; ++k) {
        std::vector<Request> arrivals(uniform(4));
        for (Request& r : arrivals) {
          r.pickup = uniform(2) ? plain.agents[uniform(static_cast<int>(nodes.size()))].node : uniform(16);
          r.dropoff = uniform(16);
        }
        Controls u(nodes.size());
        GreedyPolicy::decide_all(g, plain, u.data());
        for (size_t a = 0; a < u.size(); ++a)
          for (size_t b = 0; b < a; ++b)
            shared_boardings += u[a].type == ControlType::kPickup && u[b].type == ControlType::kPickup &&
                                plain.agents[a].node == plain.agents[b].node;
        const int expected = model.step(plain, u, arrivals);
        const int cost = greedy_step(model, fused, arrivals.data(), static_cast<int>(arrivals.size()), scratch);
        ASSERT_EQ(cost, expected) << "variant " << variant << " episode " << episode << " step " << k;
        expect_same(fused, plain);
        if (::testing::Test::HasFatalFailure()) FAIL() << "variant " << variant << " episode " << episode << " step " << k;
      }
    }
  }
  EXPECT_GT(shared_boardings, 20);
}

}  // namespace
}  // namespace fleetplay
