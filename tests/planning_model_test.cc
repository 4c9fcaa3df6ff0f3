#include <gtest/gtest.h>

#include "model/planning_model.h"
#include "test_support.h"

namespace fleetplay {
namespace {

// 3x3 grid, node r*3+c, one epoch per edge:
//   6 7 8
//   3 4 5
//   0 1 2
class ModelTest : public ::testing::Test {
 protected:
  StreetGraph g = testing::grid_graph(3, 3);
  PlanningModel model{g};
  static Request req(int pickup, int dropoff) {
    Request r;
    r.pickup = pickup;
    r.dropoff = dropoff;
    return r;
  }
};

TEST_F(ModelTest, IllegalControlsAreCountedAsStepWouldDropThem) {
  State x = initial_state({0, 0, 4});
  Request r;
  r.id = x.next_request_id++;
  r.pickup = 0, r.dropoff = 8;
  x.outstanding.push_back(r);
  // Legal: taxi 0 boards the only request, taxi 2 moves to a neighbour.
  EXPECT_EQ(model.illegal_controls(x, {Control::pickup(), Control::stay(), Control::move(5)}), 0);
  // Taxi 1 boards the same request after taxi 0: nothing left. Taxi 2 moves to a non-neighbour.
  EXPECT_EQ(model.illegal_controls(x, {Control::pickup(), Control::pickup(), Control::move(0)}), 2);
  // A busy taxi's control is ignored, not illegal.
  x.agents[2].tau = 3;
  x.agents[2].dropoff = 8;
  EXPECT_EQ(model.illegal_controls(x, {Control::stay(), Control::stay(), Control::move(0)}), 0);
}

TEST_F(ModelTest, ArrivalCountsInTheStepItArrives) {
  State s = initial_state({0});
  EXPECT_EQ(model.step(s, {Control::stay()}, {req(8, 0)}), 1);
  ASSERT_EQ(s.outstanding.size(), 1u);
  EXPECT_EQ(s.outstanding[0].arrival, 0);
  EXPECT_EQ(s.outstanding[0].id, 0);
  EXPECT_EQ(s.time, 1);
  EXPECT_EQ(model.step(s, {Control::stay()}, {}), 1);
  EXPECT_EQ(model.step(s, {Control::stay()}, {req(1, 2), req(3, 4)}), 3);
  EXPECT_EQ(s.outstanding[2].id, 2);
  EXPECT_EQ(s.outstanding[2].arrival, 2);
}

TEST_F(ModelTest, PickupThenTauCountsDownToTheDropoff) {
  State s = initial_state({4});
  model.step(s, {Control::stay()}, {req(4, 8)});  // request appears at the taxi's node
  std::vector<PickupEvent> events;
  // Boarding takes this epoch; afterwards tau = d(4, 8) = 2.
  EXPECT_EQ(model.step(s, {Control::pickup()}, {}, &events), 0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].request.pickup, 4);
  EXPECT_EQ(s.agents[0].node, 4);
  EXPECT_EQ(s.agents[0].tau, 2);
  EXPECT_FALSE(s.agents[0].available());
  // A busy taxi ignores its control and follows the shortest path.
  model.step(s, {Control::move(3)}, {});
  EXPECT_EQ(s.agents[0].tau, 1);
  EXPECT_EQ(s.agents[0].node, g.next_hop(4, 8));
  model.step(s, {Control::stay()}, {});
  EXPECT_EQ(s.agents[0].tau, 0);
  EXPECT_EQ(s.agents[0].node, 8);
  EXPECT_TRUE(s.agents[0].available());
  EXPECT_EQ(s.agents[0].dropoff, -1);
}

// A dispatch is the drive and the boarding at once: the request's wait over the drive is
// charged in the step it is sent, the taxi is busy until its dropoff, and both end as they
// would had the taxi moved there junction by junction and boarded.
TEST_F(ModelTest, ADispatchCostsWhatDrivingThereAndBoardingCosts) {
  State sent = initial_state({0});
  model.step(sent, {Control::stay()}, {req(8, 2)});  // d(0, 8) = 4, d(8, 2) = 2
  State moved = sent;
  const int32_t id = sent.outstanding[0].id;
  EXPECT_EQ(model.illegal_controls(sent, {Control::dispatch(id)}), 0);
  EXPECT_EQ(model.illegal_controls(sent, {Control::dispatch(id + 1)}), 1);  // no such request waits
  std::vector<PickupEvent> events;
  int sent_cost = model.step(sent, {Control::dispatch(id)}, {}, &events);
  EXPECT_EQ(sent_cost, 4);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].delay, 4);
  EXPECT_TRUE(sent.outstanding.empty());
  EXPECT_EQ(sent.agents[0].tau, 6);
  EXPECT_EQ(sent.agents[0].dropoff, 2);
  int moved_cost = 0;
  for (int32_t next : {1, 2, 5, 8}) moved_cost += model.step(moved, {Control::move(next)}, {});
  moved_cost += model.step(moved, {Control::pickup()}, {});
  for (int k = 0; k < 4; ++k) sent_cost += model.step(sent, {Control::stay()}, {});
  EXPECT_EQ(sent_cost, moved_cost);
  for (int k = 0; k < 2; ++k) {
    EXPECT_FALSE(sent.agents[0].available());
    model.step(sent, {Control::stay()}, {});
    model.step(moved, {Control::stay()}, {});
  }
  EXPECT_TRUE(sent.agents[0].available());
  EXPECT_TRUE(moved.agents[0].available());
  EXPECT_EQ(sent.agents[0].node, 2);
  EXPECT_EQ(moved.agents[0].node, 2);
  EXPECT_EQ(sent.time, moved.time);
}

TEST_F(ModelTest, PickupOnlyWhereTheRequestWaits) {
  State s = initial_state({0});
  model.step(s, {Control::stay()}, {req(4, 8)});
  EXPECT_FALSE(model.is_legal(s, 0, Control::pickup()));
  EXPECT_EQ(model.step(s, {Control::pickup()}, {}), 1);  // nothing to board: stays
  EXPECT_EQ(s.agents[0].node, 0);
  EXPECT_TRUE(model.is_legal(s, 0, Control::move(1)));
  EXPECT_FALSE(model.is_legal(s, 0, Control::move(4)));  // not a neighbour
  model.step(s, {Control::move(4)}, {});
  EXPECT_EQ(s.agents[0].node, 0);
  model.step(s, {Control::move(1)}, {});
  EXPECT_EQ(s.agents[0].node, 1);
}

TEST_F(ModelTest, TwoTaxisBoardTwoRequestsOldestFirst) {
  State s = initial_state({4, 4});
  model.step(s, {Control::stay(), Control::stay()}, {req(4, 0), req(4, 8), req(4, 2)});
  std::vector<PickupEvent> events;
  EXPECT_EQ(model.step(s, {Control::pickup(), Control::pickup()}, {}, &events), 1);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].request.dropoff, 0);
  EXPECT_EQ(events[1].request.dropoff, 8);
  EXPECT_EQ(s.outstanding[0].dropoff, 2);
  // A named request is boarded even when it is not the oldest.
  State t = initial_state({4});
  model.step(t, {Control::stay()}, {req(4, 0), req(4, 8)});
  model.step(t, {Control::pickup(1)}, {}, &events);
  EXPECT_EQ(t.outstanding[0].id, 0);
  EXPECT_EQ(t.agents[0].tau, 2);
}

TEST_F(ModelTest, TripToTheSameNodeEndsAtOnce) {
  State s = initial_state({4});
  model.step(s, {Control::stay()}, {req(4, 4)});
  model.step(s, {Control::pickup()}, {});
  EXPECT_TRUE(s.agents[0].available());
}

// SUMO's taxis stop at each dropoff (device.taxi.dropOffDuration): a model with a dwell of
// 3 epochs drives the 2 epochs to node 8, then stands there 3 more before it is free.
TEST_F(ModelTest, ADropoffDwellKeepsTheTaxiAtItsDropoffBeforeItIsFree) {
  const PlanningModel dwelling(g, 3);
  State s = initial_state({4});
  dwelling.step(s, {Control::stay()}, {req(4, 8)});
  dwelling.step(s, {Control::pickup()}, {});
  EXPECT_EQ(s.agents[0].tau, 2 + 3);
  dwelling.step(s, {Control::stay()}, {});
  EXPECT_EQ(s.agents[0].node, g.next_hop(4, 8));
  dwelling.step(s, {Control::stay()}, {});
  EXPECT_EQ(s.agents[0].node, 8);
  for (int k = 0; k < 2; ++k) {
    dwelling.step(s, {Control::move(7)}, {});  // ignored: still dropping off
    EXPECT_EQ(s.agents[0].node, 8);
    EXPECT_FALSE(s.agents[0].available());
  }
  dwelling.step(s, {Control::stay()}, {});
  EXPECT_TRUE(s.agents[0].available());
  EXPECT_EQ(s.agents[0].node, 8);
  EXPECT_EQ(s.agents[0].dropoff, -1);
  // A trip to the node it boards at is the dwell alone.
  State t = initial_state({4});
  dwelling.step(t, {Control::stay()}, {req(4, 4)});
  dwelling.step(t, {Control::pickup()}, {});
  EXPECT_EQ(t.agents[0].tau, 3);
  for (int k = 0; k < 3; ++k) dwelling.step(t, {Control::stay()}, {});
  EXPECT_TRUE(t.agents[0].available());
  EXPECT_EQ(t.agents[0].node, 4);
}

// A SUMO person's own street may lead away from its destination (PlanningModel::ride_delta):
// the taxi is busy for the shortest path and that much more, and free at the dropoff after it.
TEST_F(ModelTest, ARideLongerThanTheShortestPathKeepsTheTaxiBusyForIt) {
  PlanningModel rides(g);
  rides.set_ride_delta(0, 3);  // the first request
  rides.set_ride_delta(2, -1);
  EXPECT_EQ(rides.ride_delta(1), 0);
  EXPECT_EQ(rides.ride_delta(7), 0);
  State s = initial_state({4});
  rides.step(s, {Control::stay()}, {req(4, 8)});
  rides.step(s, {Control::pickup()}, {});
  EXPECT_EQ(s.agents[0].tau, 2 + 3);
  for (int k = 0; k < 4; ++k) {
    rides.step(s, {Control::stay()}, {});
    EXPECT_FALSE(s.agents[0].available()) << k;
  }
  rides.step(s, {Control::stay()}, {});
  EXPECT_TRUE(s.agents[0].available());
  EXPECT_EQ(s.agents[0].node, 8);
  // Request 2, from 4 to 2: a street shorter than the junctions' path (which may begin with a
  // u-turn the person's street does not need).
  State t = initial_state({4});
  t.next_request_id = 2;
  rides.step(t, {Control::stay()}, {req(4, 2)});
  rides.step(t, {Control::pickup()}, {});
  EXPECT_EQ(t.agents[0].tau, 2 - 1);
}

TEST_F(ModelTest, LegalControls) {
  State s = initial_state({4});
  Controls u;
  model.legal_controls(s, 0, true, u);
  EXPECT_EQ(u.size(), 5u);  // stay + 4 neighbours
  model.step(s, {Control::stay()}, {req(4, 8)});
  model.legal_controls(s, 0, true, u);
  EXPECT_EQ(u.size(), 6u);
  EXPECT_EQ(u[0], Control::pickup());
  model.legal_controls(s, 0, false, u);
  EXPECT_EQ(u.size(), 5u);
}

TEST(ModelTransit, MultiEpochEdgesKeepTheTaxiInTransit) {
  // Two nodes 300 m apart at 10 m/s, epochs of 10 s: the edge takes 3 epochs.
  GraphOptions o;
  o.edge_time = EdgeTime::kFreeFlow;
  o.epoch_s = 10;
  std::vector<GraphNode> nodes = {{"a", 0, 0}, {"b", 300, 0}};
  std::vector<GraphEdge> edges = {{"ab", 0, 1, 300, 10, 1}, {"ba", 1, 0, 300, 10, 1}};
  const StreetGraph g(nodes, edges, o);
  ASSERT_EQ(g.distance(0, 1), 3);
  const PlanningModel model(g);
  State s = initial_state({0});
  model.step(s, {Control::move(1)}, {});
  EXPECT_EQ(s.agents[0].node, 1);
  EXPECT_EQ(s.agents[0].transit, 2);
  EXPECT_FALSE(s.agents[0].available());
  model.step(s, {Control::move(0)}, {});  // ignored while on the edge
  model.step(s, {Control::stay()}, {});
  EXPECT_TRUE(s.agents[0].available());
  // A passenger trip over the edge: tau = 3, the taxi reaches b when tau hits 0.
  Request r;
  r.pickup = 1;
  r.dropoff = 0;
  model.step(s, {Control::stay()}, {r});
  model.step(s, {Control::pickup()}, {});
  EXPECT_EQ(s.agents[0].tau, 3);
  for (int i = 0; i < 2; ++i) model.step(s, {Control::stay()}, {});
  EXPECT_FALSE(s.agents[0].available());
  model.step(s, {Control::stay()}, {});
  EXPECT_TRUE(s.agents[0].available());
  EXPECT_EQ(s.agents[0].node, 0);
}

// A maximum wait of 3 epochs: the request waits (costing 1 a step) through the steps that end
// at times 1..3, and leaves in the step that would make it 4, costing the penalty instead.
TEST_F(ModelTest, ARequestNotBoardedWithinTheMaximumWaitLeavesAndCostsThePenalty) {
  const PlanningModel impatient(g, 0, Abandonment{3, 10});
  State s = initial_state({0});
  std::vector<Request> left;
  EXPECT_EQ(impatient.step(s, {Control::stay()}, {req(8, 0)}, nullptr, &left), 1);  // time 1
  EXPECT_EQ(impatient.step(s, {Control::stay()}, {}, nullptr, &left), 1);           // 2
  EXPECT_EQ(impatient.step(s, {Control::stay()}, {}, nullptr, &left), 1);           // 3
  EXPECT_TRUE(left.empty());
  EXPECT_EQ(impatient.step(s, {Control::stay()}, {}, nullptr, &left), 10);          // 4: gone
  EXPECT_TRUE(s.outstanding.empty());
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].pickup, 8);
  EXPECT_EQ(impatient.step(s, {Control::stay()}, {}, nullptr, &left), 0);
  // Without a maximum wait (the paper's model) it waits on.
  State patient = initial_state({0});
  for (int k = 0; k < 5; ++k) EXPECT_EQ(model.step(patient, {Control::stay()}, k == 0 ? std::vector<Request>{req(8, 0)} : std::vector<Request>{}), 1);
}

// A taxi boarding in the last step of the maximum wait is in time.
TEST_F(ModelTest, ABoardingInTheMaximumWaitsLastStepIsInTime) {
  const PlanningModel impatient(g, 0, Abandonment{2, 10});
  State s = initial_state({0});
  impatient.step(s, {Control::move(1)}, {req(2, 8)});                    // at 1, time 1
  EXPECT_EQ(impatient.step(s, {Control::move(2)}, {}), 1);              // at 2, time 2
  std::vector<Request> left;
  EXPECT_EQ(impatient.step(s, {Control::pickup()}, {}, nullptr, &left), 0);  // boarded at time 3
  EXPECT_TRUE(left.empty());
  EXPECT_FALSE(s.agents[0].available());
}

}  // namespace
}  // namespace fleetplay
