#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "config/scenario_config.h"
#include "policy/auction.h"
#include "policy/cover_targets.h"
#include "demand/categorical.h"
#include "policy/oracle.h"
#include "policy/greedy.h"
#include "policy/tss.h"
#include "run/episode.h"
#include "run/evaluation.h"
#include "test_support.h"

namespace fleetplay {
namespace {

// Best total benefit over all assignments of persons to distinct objects.
int64_t brute_force(int persons, int objects, const std::vector<int64_t>& b) {
  std::vector<int> perm(objects);
  std::iota(perm.begin(), perm.end(), 0);
  int64_t best = INT64_MIN;
  do {
    int64_t total = 0;
    for (int i = 0; i < persons; ++i) total += b[i * objects + perm[i]];
    best = std::max(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

// The same over subsets of objects (persons in order, each taking one unused object): up
// to 16 objects.
int64_t subset_optimum(int persons, int objects, const std::vector<int64_t>& b) {
  std::vector<int64_t> best(size_t{1} << objects, INT64_MIN);
  best[0] = 0;
  int64_t answer = INT64_MIN;
  for (uint32_t mask = 0; mask < best.size(); ++mask) {
    if (best[mask] == INT64_MIN) continue;
    const int i = __builtin_popcount(mask);
    if (i == persons) {
      answer = std::max(answer, best[mask]);
      continue;
    }
    for (int j = 0; j < objects; ++j)
      if (!(mask >> j & 1)) best[mask | 1u << j] = std::max(best[mask | 1u << j], best[mask] + b[i * objects + j]);
  }
  return answer;
}

TEST(AssignmentSolver, EqualsBruteForceOptimalMatching) {
  Rng rng(17);
  AssignmentSolver solver;
  for (int trial = 0; trial < 600; ++trial) {
    const int persons = 1 + rng.below(trial < 300 ? 5 : 7);
    const int objects = persons + rng.below(trial < 300 ? 3 : 8 - persons + 1);
    std::vector<int64_t> b(persons * objects);
    for (auto& x : b) x = -static_cast<int64_t>(rng.below(trial % 2 ? 4 : 40));  // many ties half the time
    std::vector<int32_t> a(persons);
    const int64_t total = solver.solve(persons, objects, b.data(), a.data());
    EXPECT_EQ(total, brute_force(persons, objects, b)) << "trial " << trial;
    std::vector<int32_t> sorted(a);
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "object used twice";
    EXPECT_GE(sorted.front(), 0);
    EXPECT_LT(sorted.back(), objects);
  }
}

// Among equal assignments earlier persons keep their choices: each takes its best object,
// ties to the lower index, and a later person takes an equally good free object rather than
// displace an earlier one.
TEST(AssignmentSolver, TiesKeepEarlierPersonsChoices) {
  AssignmentSolver solver;
  std::vector<int32_t> a(2);
  // Both persons value objects 0 and 1 alike: person 0 gets 0, person 1 the other.
  const std::vector<int64_t> alike = {-2, -2, -5, -2, -2, -5};
  EXPECT_EQ(solver.solve(2, 3, alike.data(), a.data()), -4);
  EXPECT_EQ(a, (std::vector<int32_t>{0, 1}));
  // Person 1 is better off with object 0 by 1, person 0 indifferent between 0 and 2: the
  // optimum moves person 0 (one total, -3, reached only that way).
  const std::vector<int64_t> displace = {-1, -9, -1, -1, -3, -9};
  EXPECT_EQ(solver.solve(2, 3, displace.data(), a.data()), -2);
  EXPECT_EQ(a, (std::vector<int32_t>{2, 0}));
}

// Against the optimum over subsets: the auction's price wars (near-square problems whose
// persons value objects alike: the lookahead's dozen taxis and dozen requests), and many more
// objects than persons (up to 16).
TEST(AssignmentSolver, NearSquareAndWideProblemsAreOptimal) {
  Rng rng(29);
  AssignmentSolver solver;
  auto check = [&](int persons, int objects, uint32_t range, int trial) {
    std::vector<int64_t> b(static_cast<size_t>(persons) * objects);
    for (auto& x : b) x = -static_cast<int64_t>(rng.below(range));
    std::vector<int32_t> a(persons);
    EXPECT_EQ(solver.solve(persons, objects, b.data(), a.data()), subset_optimum(persons, objects, b))
        << "trial " << trial << ", " << persons << " x " << objects;
  };
  for (int trial = 0; trial < 60; ++trial) {
    const int persons = 8 + rng.below(7);
    check(persons, persons + rng.below(3), trial % 2 ? 5 : 25, trial);
  }
  for (int trial = 0; trial < 100; ++trial) {
    const int persons = 1 + rng.below(5);
    check(persons, 2 * persons + 1 + rng.below(16 - 2 * persons), trial % 2 ? 4 : 40, trial);
  }
}

// Travel times minimised give the assignment of their negatives maximised.
TEST(AssignmentSolver, CostsGiveTheAssignmentOfTheirNegativeBenefits) {
  Rng rng(37);
  AssignmentSolver by_cost, by_benefit;
  for (int trial = 0; trial < 200; ++trial) {
    const int persons = 1 + rng.below(15);
    const int objects = persons + rng.below(trial % 2 ? 3 : 40);
    std::vector<int32_t> cost(static_cast<size_t>(persons) * objects);
    std::vector<int64_t> benefit(cost.size());
    for (size_t k = 0; k < cost.size(); ++k) benefit[k] = -(cost[k] = static_cast<int32_t>(rng.below(trial % 3 ? 6 : 60)));
    std::vector<int32_t> a(persons), b(persons);
    EXPECT_EQ(by_cost.solve_costs(persons, objects, cost.data(), a.data()),
              -by_benefit.solve(persons, objects, benefit.data(), b.data()));
    EXPECT_EQ(a, b) << "trial " << trial;
  }
}

// Wide problems (100 taxis, a dozen requests): the same optimal total with the objects in
// reverse order (another search).
TEST(AssignmentSolver, WideProblemsReachTheSameOptimumInAnyObjectOrder) {
  Rng rng(23);
  AssignmentSolver solver;
  for (int trial = 0; trial < 200; ++trial) {
    const int persons = 1 + rng.below(20);
    const int objects = persons + rng.below(100);
    const uint32_t range = trial % 3 == 0 ? 3 : trial % 3 == 1 ? 30 : 3000;
    std::vector<int64_t> b(static_cast<size_t>(persons) * objects), reversed(b.size());
    for (auto& x : b) x = -static_cast<int64_t>(rng.below(range));
    for (int i = 0; i < persons; ++i)
      for (int j = 0; j < objects; ++j) reversed[i * objects + j] = b[i * objects + objects - 1 - j];
    std::vector<int32_t> a(persons), r(persons);
    EXPECT_EQ(solver.solve(persons, objects, b.data(), a.data()), solver.solve(persons, objects, reversed.data(), r.data()))
        << "trial " << trial;
  }
}

// Taxis at `taxis`, then one epoch in which the requests (pickup, dropoff) arrive.
State with_requests(const PlanningModel& model, const std::vector<int32_t>& taxis,
                    const std::vector<std::pair<int32_t, int32_t>>& requests) {
  State s = initial_state(taxis);
  std::vector<Request> arrivals(requests.size());
  for (size_t i = 0; i < requests.size(); ++i) arrivals[i].pickup = requests[i].first, arrivals[i].dropoff = requests[i].second;
  model.step(s, Controls(taxis.size()), arrivals);
  return s;
}

TEST(Auction, MatchesTaxisToRequestsAndBoards) {
  const StreetGraph g = testing::grid_graph(3, 3);
  const PlanningModel model(g);
  const State s = with_requests(model, {0, 8, 4}, {{6, 0}, {4, 0}});
  AuctionPolicy assign(g);
  Controls u(3);
  assign.controls(s, u.data());
  // Taxi 2 stands on request 1 and boards it; taxi 0 (2 away) beats taxi 8 (2 away) by order.
  EXPECT_EQ(u[2], Control::pickup(1));
  EXPECT_EQ(u[0].type, ControlType::kMove);
  EXPECT_EQ(u[1], Control::stay());
}

// Committed, the same match sends taxi 0 to request 0 at once; the boarding at the taxi's
// own junction stays a boarding. Through the registry: `auction.dispatch = committed`.
TEST(Auction, CommittedSendsMatchedTaxisToTheirRequests) {
  const StreetGraph g = testing::grid_graph(3, 3);
  const PlanningModel model(g);
  const State s = with_requests(model, {0, 8, 4}, {{6, 0}, {4, 0}});
  AuctionPolicy assign(g);
  assign.commit_matches(true);
  Controls u(3);
  assign.controls(s, u.data());
  EXPECT_EQ(u[0], Control::dispatch(0));
  EXPECT_EQ(u[1], Control::stay());
  EXPECT_EQ(u[2], Control::pickup(1));
  EXPECT_EQ(model.illegal_controls(s, u), 0);
}

// Committed within one epoch (`auction.commit_within_s` = one epoch): taxi 0, one street from request
// 0 at junction 3, is sent; taxi 8, two streets from request 1 at 6, moves toward it and may
// be matched anew at the next decision.
TEST(Auction, CommittedWithinSendsOnlyTheNearMatches) {
  const StreetGraph g = testing::grid_graph(3, 3);
  const PlanningModel model(g);
  const State s = with_requests(model, {0, 8}, {{3, 0}, {6, 0}});
  AuctionPolicy assign(g);
  assign.commit_matches(true, 1);
  Controls u(2);
  assign.controls(s, u.data());
  EXPECT_EQ(u[0], Control::dispatch(0));
  EXPECT_EQ(u[1], Control::move(7));
  assign.commit_matches(true, 2);
  assign.controls(s, u.data());
  EXPECT_EQ(u[1], Control::dispatch(1));
}

// 3x3 grid (node r*3+c, 0 bottom left): pickups at 8 (0.7) and 6 (0.3). From 8 the expected
// way to the next pickup is 0.3 * 2 = 0.6, from 7 1.0, from 6 1.4: 8 first, then 6, which
// leaves nothing to gain. A uniform distribution's first spot is the centre.
TEST(CoverTargets, AreTheNestedGreedyKMedianOfThePickups) {
  const StreetGraph g = testing::grid_graph(3, 3);
  std::vector<double> corners(9, 0.0);
  corners[8] = 0.7, corners[6] = 0.3;
  EXPECT_EQ(cover_targets(g, Categorical(corners), 2), (std::vector<int32_t>{8, 6}));
  const std::vector<int32_t> three = cover_targets(g, Categorical(corners), 3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_NE(three[2], 8);
  EXPECT_NE(three[2], 6);
  EXPECT_EQ(cover_targets(g, Categorical(std::vector<double>(9, 1.0 / 9)), 1), (std::vector<int32_t>{4}));
}

// A taxi the auction leaves without a request heads for a cover spot instead of staying;
// with f such taxis the first f spots, each in turn taking the nearest of them.
TEST(Auction, WithCoverTargetsUnmatchedTaxisHeadForTheSpots) {
  const StreetGraph g = testing::grid_graph(3, 3);
  const PlanningModel model(g);
  const State s = with_requests(model, {0, 2, 7}, {{6, 0}});
  AuctionPolicy plain(g), cover(g, {8, 1, 4});
  Controls u(3);
  plain.controls(s, u.data());
  EXPECT_EQ(u[2], Control::move(6));  // taxi at 7 is nearest to the request at 6
  EXPECT_EQ(u[0], Control::stay());
  EXPECT_EQ(u[1], Control::stay());
  cover.controls(s, u.data());
  EXPECT_EQ(u[2], Control::move(6));
  // Two idle taxis, the first two spots 8 and 1: spot 8 takes the taxi at 2 (2 away; the one
  // at 0 is 4), spot 1 the taxi at 0.
  EXPECT_EQ(u[0], Control::move(1));
  EXPECT_EQ(u[1], Control::move(5));
  // Nothing waiting: all three idle, spots 8, 1, 4; the two on a spot keep it, the third
  // goes to 4.
  State empty = initial_state({1, 8, 5});
  cover.controls(empty, u.data());
  EXPECT_EQ(u[0], Control::stay());  // already on spot 1
  EXPECT_EQ(u[1], Control::stay());  // on spot 8
  EXPECT_EQ(u[2], Control::move(4));
}

Scenario default_scenario() {
  return build_scenario(testing::load_config(testing::source_dir() + "/configs/default.toml"));
}

TEST(Tss, WithoutSamplesIsTheInstantaneousAssignment) {
  const Scenario sc = default_scenario();
  PolicyEnv env;
  env.model = sc.model.get();
  env.demand = &sc.demand("high");
  TssPolicy tss(env, 0);
  AuctionPolicy assign(*sc.graph);
  Rng rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<int32_t> taxis;
    for (int l = 0; l < 3; ++l) taxis.push_back(rng.below(42));
    State s = initial_state(taxis);
    std::vector<Request> arrivals(1 + rng.below(5));
    for (auto& r : arrivals) r.pickup = rng.below(42), r.dropoff = rng.below(42);
    sc.model->step(s, Controls(3), arrivals);
    Controls u_tss, u_auction(3);
    tss.decide(s, rng, u_tss);
    assign.controls(s, u_auction.data());
    int64_t auction_cost = 0;
    int auction_matched = 0;
    for (int l = 0; l < 3; ++l)
      if (assign.matched()[l] >= 0) {
        ++auction_matched;
        auction_cost += sc.graph->distance(s.agents[l].node, s.outstanding[assign.matched()[l]].pickup);
      }
    EXPECT_EQ(tss.last_matched(), auction_matched) << trial;
    EXPECT_EQ(tss.last_first_stage_cost(), auction_cost) << trial;
  }
}

TEST(Tss, WithoutASolutionInItsTimeLimitGreedyDecidesAndItIsCounted) {
  const Scenario sc = default_scenario();
  PolicyEnv env;
  env.model = sc.model.get();
  env.demand = &sc.demand("high");
  TssPolicy tss(env, 3000, 1e-4);  // no solver finds a 3000-sample program in 0.1 ms
  GreedyPolicy greedy(*sc.model);
  State s = initial_state({0, 10, 20});
  sc.model->step(s, Controls(3), {Request{-1, 5, 30, 0}, Request{-1, 41, 2, 0}});
  Rng rng(1);
  Controls u, g;
  tss.begin_episode(s);
  tss.decide(s, rng, u);
  greedy.decide(s, rng, g);
  EXPECT_EQ(tss.fallbacks(), 1);
  EXPECT_EQ(u, g);
  tss.begin_episode(s);
  EXPECT_EQ(tss.fallbacks(), 0);  // per episode
}

TEST(Tss, KeepsTheTaxiNearLikelyDemandFree) {
  // 3x3 grid: a request at the centre 4, taxis at 3 and 5 (both one edge away). All future
  // pickups appear at 0, next to the taxi at 3. The auction breaks the tie by order and
  // sends the taxi at 3; TSS sends the taxi at 5 and keeps the one at 3 for what comes.
  const StreetGraph g = testing::grid_graph(3, 3);
  const PlanningModel model(g);
  DemandModel d;
  d.epoch_s = 60;
  d.eta = Categorical({0.2, 0.8});
  std::vector<double> at0(9, 0.0), anywhere(9, 1.0);
  at0[0] = 1;
  d.pickup = Categorical(at0);
  d.dropoff = Categorical(anywhere);
  PolicyEnv env;
  env.model = &model;
  env.demand = &d;
  State s = initial_state({3, 5});
  std::vector<Request> arrivals(1);
  arrivals[0].pickup = 4, arrivals[0].dropoff = 8;
  model.step(s, Controls(2), arrivals);
  Rng rng(3);
  Controls tss_u, auction_u(2);
  TssPolicy(env, 200).decide(s, rng, tss_u);
  AuctionPolicy(g).controls(s, auction_u.data());
  EXPECT_EQ(auction_u[0], Control::move(4));
  EXPECT_EQ(auction_u[1], Control::stay());
  EXPECT_EQ(tss_u[0], Control::stay());
  EXPECT_EQ(tss_u[1], Control::move(4));
}

TEST(Oracle, IsALowerBoundAndItsPlanIsExecutedExactly) {
  Scenario sc = default_scenario();
  sc.params.set("rollout.samples", 300);
  sc.params.set("tss.samples", 50);
  for (int episode = 0; episode < 2; ++episode) {
    const uint64_t seed = 1000 + episode;
    const DemandModel& d = sc.demand(episode == 0 ? "medium" : "high");
    int64_t oracle_epochs = 0;
    const EpisodeResult oracle = testing::model_episode(sc, d, "oracle", seed, &oracle_epochs);
    // The executed plan costs what the MILP says.
    const EpisodeDraw draw = draw_episode(sc, d, seed);
    const OraclePlan plan = plan_oracle(*sc.graph, draw.taxi_nodes, draw.arrivals, sc.horizon, 60);
    ASSERT_TRUE(plan.optimal);
    EXPECT_EQ(oracle_epochs, std::lround(plan.objective));
    for (const std::string policy : {"greedy", "auction", "rollout", "tss"}) {
      int64_t epochs = 0;
      const EpisodeResult r = testing::model_episode(sc, d, policy, seed, &epochs);
      EXPECT_EQ(r.requests, oracle.requests);
      EXPECT_LE(oracle_epochs, epochs) << policy << " episode " << episode;
    }
  }
}

TEST(Oracle, HandChecked) {
  // One taxi at 0 on the 3x3 grid; a request at 2 arrives in epoch 3. The oracle drives there
  // ahead of time and boards in epoch 4: wait 1.
  const StreetGraph g = testing::grid_graph(3, 3);
  std::vector<std::vector<Request>> arrivals(10);
  Request r;
  r.id = 0, r.pickup = 2, r.dropoff = 8, r.arrival = 3;
  arrivals[3].push_back(r);
  const OraclePlan plan = plan_oracle(g, {0}, arrivals, 10, 10);
  EXPECT_TRUE(plan.optimal);
  EXPECT_DOUBLE_EQ(plan.objective, 1);
  ASSERT_EQ(plan.services[0].size(), 1u);
  EXPECT_EQ(plan.services[0][0].request_id, 0);
  EXPECT_EQ(plan.services[0][0].epoch, 4);
}

// Two taxis start at a pickup: one boards now, the other serves a later request there.
// Each taxi's plan holds only its own boardings.
TEST(Oracle, TaxisMeetingAtAPickupKeepTheirOwnBoardings) {
  const StreetGraph g = testing::grid_graph(3, 3);
  std::vector<std::vector<Request>> arrivals(10);
  Request a, b;
  a.id = 0, a.pickup = 4, a.dropoff = 0, a.arrival = 0;
  b.id = 1, b.pickup = 4, b.dropoff = 8, b.arrival = 2;
  arrivals[0].push_back(a);
  arrivals[2].push_back(b);
  const OraclePlan plan = plan_oracle(g, {4, 4}, arrivals, 10, 10);
  EXPECT_TRUE(plan.optimal);
  EXPECT_DOUBLE_EQ(plan.objective, 2);  // each boarded one epoch after it arrives
  int services = 0;
  double cost = 0;
  for (const auto& taxi : plan.services)
    for (const OracleService& s : taxi) {
      ++services;
      cost += s.epoch - (s.request_id == 0 ? 0 : 2);
    }
  EXPECT_EQ(services, 2);
  EXPECT_DOUBLE_EQ(cost, plan.objective);
}

// On the default map the executed plan of every episode costs what the program says. A
// regression: two taxis' flows can meet at a pickup node (one waits on, one serves); both
// once followed the first arc out of it, a boarding was lost, and the executed "oracle"
// served fewer requests than its objective said (episode 0 here: 62 min instead of 4).
TEST(Oracle, PlansOfManyEpisodesCostTheirObjective) {
  const Scenario sc = default_scenario();
  for (int episode = 0; episode < 30; ++episode) {
    const uint64_t seed = episode_seed(1, episode);
    int64_t epochs = 0;
    testing::model_episode(sc, sc.demand("low"), "oracle", seed, &epochs);
    const EpisodeDraw draw = draw_episode(sc, sc.demand("low"), seed);
    const OraclePlan plan = plan_oracle(*sc.graph, draw.taxi_nodes, draw.arrivals, sc.horizon, 60);
    ASSERT_TRUE(plan.optimal);
    EXPECT_EQ(epochs, std::lround(plan.objective)) << "episode " << episode;
  }
}

}  // namespace
}  // namespace fleetplay
