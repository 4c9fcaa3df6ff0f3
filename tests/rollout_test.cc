#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "config/scenario_config.h"
#include "policy/core_policies.h"
#include "policy/greedy.h"
#include "policy/registry.h"
#include "policy/rollout.h"
#include "run/evaluation.h"
#include "run/model_world.h"
#include "run/world_registry.h"
#include "test_support.h"

namespace fleetplay {
namespace {

// 3x3 grid, node r*3+c:
//   6 7 8
//   3 4 5
//   0 1 2
struct Tiny {
  StreetGraph g = testing::grid_graph(3, 3);
  PlanningModel model{g};
  DemandModel demand;
  Tiny(double p_one_request) {
    demand.name = "tiny";
    demand.epoch_s = 60;
    demand.eta = Categorical({1 - p_one_request, p_one_request});
    std::vector<double> pickup(9, 0.0), dropoff(9, 0.0);
    pickup[8] = 0.7, pickup[6] = 0.3;  // requests appear in the top corners
    dropoff[0] = 1.0;
    demand.pickup = Categorical(pickup);
    demand.dropoff = Categorical(dropoff);
  }
  BasePolicy greedy() const { return BasePolicy(std::make_unique<GreedyPolicy>(model), "greedy"); }
  // env() with rollout's lookahead parameters set as rollout_options reads them.
  PolicyEnv rollout_env() const {
    PolicyEnv e = env();
    e.params.set("rollout.samples", 10);
    e.params.set("rollout.lookahead", 10);
    e.params.set("rollout.threads", 1);
    return e;
  }
  PolicyEnv env(int horizon = 60) const {
    PolicyEnv e;
    e.model = &model;
    e.demand = &demand;
    e.horizon = horizon;
    return e;
  }
  State state(std::vector<int32_t> taxis, std::vector<std::pair<int, int>> requests) const {
    State s = initial_state(taxis);
    std::vector<Request> arrivals;
    for (auto [p, d] : requests) {
      Request r;
      r.pickup = p, r.dropoff = d;
      arrivals.push_back(r);
    }
    model.step(s, Controls(taxis.size()), arrivals);
    return s;
  }
};

// Exact Q-factor of first controls `u` and `t` greedy steps after, every arrival outcome of
// every step enumerated (B = 1), plus the terminal |r| when `truncated`.
double exact_q_steps(const Tiny& tiny, const State& x, const Controls& u, int t, bool truncated) {
  std::vector<std::pair<double, std::vector<Request>>> outcomes = {{tiny.demand.eta.probability(0), {}}};
  for (int p = 0; p < 9; ++p)
    for (int d = 0; d < 9; ++d) {
      const double pr = tiny.demand.eta.probability(1) * tiny.demand.pickup.probability(p) * tiny.demand.dropoff.probability(d);
      if (pr == 0) continue;
      Request r;
      r.pickup = p, r.dropoff = d;
      outcomes.push_back({pr, {r}});
    }
  std::function<double(const State&, const Controls&, int)> q = [&](const State& s0, const Controls& c, int left) {
    double sum = 0;
    for (const auto& [p, w] : outcomes) {
      State s = s0;
      double cost = tiny.model.step(s, c, w);
      if (left > 0) {
        Controls g(s.agents.size());
        GreedyPolicy::decide_all(tiny.g, s, g.data());
        cost += q(s, g, left - 1);
      } else if (truncated) {
        cost += static_cast<double>(s.outstanding.size());
      }
      sum += p * cost;
    }
    return sum;
  };
  return q(x, u, t);
}

// Exact Q-factor of first controls `u` with lookahead t = 1: stage cost of u plus one greedy
// step plus terminal |r|.
double exact_q(const Tiny& tiny, const State& x, const Controls& u) { return exact_q_steps(tiny, x, u, 1, true); }

TEST(Rollout, QFactorsEqualBruteForceEnumeration) {
  const Tiny tiny(0.4);
  // One taxi at the centre, one request waiting at 2.
  const State x = tiny.state({4}, {{2, 0}});
  RolloutOptions o;
  o.lookahead_s = 0;  // t steps, whatever the epoch
  o.samples = 200000;
  o.lookahead = 1;
  RolloutPolicy rollout(tiny.env(), o, tiny.greedy());
  Rng rng(3);
  Controls decided;
  rollout.decide(x, rng, decided);
  const Controls& candidates = rollout.last_candidates();
  ASSERT_EQ(candidates.size(), 5u);  // stay and four moves
  double best = 1e300;
  Control best_u;
  for (size_t c = 0; c < candidates.size(); ++c) {
    const double exact = exact_q(tiny, x, {candidates[c]});
    EXPECT_NEAR(double(rollout.last_q()[c]) / o.samples, exact, 0.02) << "candidate " << c;
    if (exact < best - 1e-9) best = exact, best_u = candidates[c];
  }
  EXPECT_EQ(decided[0], best_u);
  // Towards the waiting request (1 and 5 tie with a one-step lookahead).
  EXPECT_TRUE(best_u == Control::move(1) || best_u == Control::move(5));
}

TEST(Rollout, DecisionEqualsBruteForceOneStepLookahead) {
  const Tiny tiny(0.4);
  // Taxi 0 at the centre, taxi 1 at the bottom left; one request waits at 2.
  const State x = tiny.state({4, 0}, {{2, 0}});
  RolloutOptions o;
  o.lookahead_s = 0;  // t steps, whatever the epoch
  o.samples = 200000;
  o.lookahead = 1;
  RolloutPolicy rollout(tiny.env(), o, tiny.greedy());
  Rng rng(3);
  Controls decided;
  rollout.decide(x, rng, decided);

  // Brute force, one agent at a time, exact expectations: agents before l fixed to their
  // decided controls, agents after l on greedy. Each decided control must be an exact argmin
  // (up to Monte-Carlo noise where two controls tie exactly).
  Controls chosen(2);
  GreedyPolicy::decide_all(tiny.g, x, chosen.data());
  for (int l = 0; l < 2; ++l) {
    Controls candidates;
    tiny.model.legal_controls(x, l, true, candidates);
    double best = 1e300;
    for (const Control& c : candidates) {
      Controls u = chosen;
      u[l] = c;
      best = std::min(best, exact_q(tiny, x, u));
    }
    Controls u = chosen;
    u[l] = decided[l];
    EXPECT_NEAR(exact_q(tiny, x, u), best, 1e-9) << "agent " << l;
    chosen[l] = decided[l];
  }
}

// Greedy as a base policy that asks for batches: the lookahead then runs over its futures tree.
class BatchedGreedy : public GreedyPolicy {
 public:
  using GreedyPolicy::GreedyPolicy;
  int preferred_batch() const override { return 7; }
  std::unique_ptr<Policy> clone() const override { return std::make_unique<BatchedGreedy>(*this); }
};

TEST(Rollout, TrajectoriesThatFinishEarlyKeepTheirExactQFactors) {
  // Rare requests: most trajectories board the waiting one and then have nothing left to
  // wait for, and stop being simulated. Their Q-factors must stay exact, in both the
  // one-after-another lookahead and the one over the tree of shared futures (a base policy
  // that asks for batches), and equal between them.
  const Tiny tiny(0.1);
  const State x = tiny.state({1, 6}, {{2, 0}});
  RolloutOptions o;
  o.lookahead_s = 0;  // t steps, whatever the epoch
  o.samples = 200000;
  o.lookahead = 3;
  std::vector<int64_t> q_of[2];
  for (int batched = 0; batched < 2; ++batched) {
    BasePolicy base = batched ? BasePolicy(std::make_unique<BatchedGreedy>(tiny.model), "greedy")
                              : tiny.greedy();
    RolloutPolicy rollout(tiny.env(), o, base);
    Rng rng(5);
    Controls decided;
    rollout.decide(x, rng, decided);
    q_of[batched] = rollout.last_q();
    // The last agent decided is taxi 1, taxi 0 on its decided control.
    const Controls& candidates = rollout.last_candidates();
    for (size_t c = 0; c < candidates.size(); ++c) {
      const Controls u = {decided[0], candidates[c]};
      EXPECT_NEAR(double(rollout.last_q()[c]) / o.samples, exact_q_steps(tiny, x, u, o.lookahead, true), 0.02)
          << "candidate " << c << (batched ? " (tree)" : "");
    }
    // Every sample run in full on the same futures (drawn first from the same seed) gives the
    // very same totals.
    Rng same(5);
    LookaheadScenarios futures;
    futures.sample_stochastic(tiny.demand, same, o.samples, o.lookahead + 1);
    for (size_t c = 0; c < candidates.size(); ++c) {
      int64_t total = 0;
      for (int k = 0; k < o.samples; ++k) {
        State st = x;
        Controls u = {decided[0], candidates[c]};
        for (int i = 0; i <= o.lookahead; ++i) {
          if (i > 0) GreedyPolicy::decide_all(tiny.g, st, u.data());
          total += tiny.model.step(st, u.data(), futures.arrivals(k, i), futures.count(k, i));
        }
        total += static_cast<int64_t>(st.outstanding.size());
      }
      EXPECT_EQ(rollout.last_q()[c], total) << "candidate " << c << (batched ? " (tree)" : "");
    }
    // Fewer steps than every trajectory's full length were simulated (3.13 of 4 on average).
    EXPECT_LT(rollout.stats().steps, rollout.stats().trajectories * (o.lookahead + 1) * 9 / 10);
  }
  EXPECT_EQ(q_of[0], q_of[1]);
}

TEST(Rollout, SameDecisionForAnyThreadCount) {
  const Scenario s = build_scenario(testing::load_config(testing::source_dir() + "/configs/default.toml"));
  Tiny tiny(0.3);
  const State x = tiny.state({4, 0, 8}, {{2, 0}, {6, 8}});
  Controls one, two;
  for (int threads : {1, 2, 3}) {
    RolloutOptions o;
    o.lookahead_s = 0;  // t steps, whatever the epoch
    o.samples = 3001;
    o.threads = threads;
    RolloutPolicy rollout(tiny.env(), o, tiny.greedy());
    Rng rng(11);
    Controls u;
    rollout.decide(x, rng, u);
    if (threads == 1) one = u, two = u;
    EXPECT_EQ(u, one) << threads << " threads";
  }
}

TEST(Rollout, KnowsTheHorizon) {
  // One epoch before the horizon nothing can change the cost: the base control is kept.
  const Tiny tiny(0.4);
  const State x = tiny.state({4}, {{2, 0}});
  RolloutOptions o;
  o.lookahead_s = 0;  // t steps, whatever the epoch
  o.samples = 100;
  RolloutPolicy rollout(tiny.env(2), o, tiny.greedy());
  Rng rng(1);
  Controls u;
  rollout.decide(x, rng, u);
  EXPECT_EQ(u[0], Control::move(tiny.g.next_hop(4, 2)));
}

TEST(Rollout, ImprovesOnGreedyOverTwentyEpisodes) {
  const Scenario s = build_scenario(testing::load_config(testing::source_dir() + "/configs/default.toml"));
  Scenario fast = s;
  fast.params.set("rollout.samples", 500);
  EvalSpec spec;
  spec.policies = {"greedy", "rollout"};
  spec.demands = {"high"};
  spec.episodes = 20;
  spec.jobs = 2;
  spec.seed = 2024;
  const auto rows = run_model_evaluation(fast, spec);
  double greedy = 0, rollout = 0;
  for (const auto& r : rows) (r.policy == "greedy" ? greedy : rollout) += r.total_wait_min / 20;
  EXPECT_LT(rollout, greedy * 0.95) << "rollout " << rollout << " greedy " << greedy;
}

// A line 0 - 1 - ... - 9 (one epoch a street) where no more requests arrive, for
// hand-computed truncation costs.
struct LineWithoutArrivals {
  StreetGraph line = testing::grid_graph(1, 10);
  PlanningModel model;
  DemandModel demand;
  PolicyEnv env;
  LineWithoutArrivals(const LineWithoutArrivals&) = delete;  // model points at line
  explicit LineWithoutArrivals(int dropoff_epochs, Abandonment abandonment = {})
      : model(line, dropoff_epochs, abandonment) {
    demand.name = "none";
    demand.epoch_s = 60;
    demand.eta = Categorical({1.0, 0.0});
    demand.pickup = Categorical(std::vector<double>(10, 0.1));
    demand.dropoff = Categorical(std::vector<double>(10, 0.1));
    env.model = &model;
    env.demand = &demand;
    env.horizon = 60;
  }
};

// A request no taxi can reach within the lookahead: the paper's |r| at truncation charges
// every first control alike (its Q-factors tie, so nothing draws a taxi toward it), the
// queue cost charges the way still to go and prefers heading there.
TEST(Rollout, TheQueueTruncationCostSeesRequestsBeyondTheLookahead) {
  const LineWithoutArrivals fixture(0);
  const PlanningModel& model = fixture.model;
  const PolicyEnv& env = fixture.env;
  State x = initial_state({0});
  model.step(x, Controls(1), {Request{-1, 9, 5, 0}});
  for (TerminalCost terminal : {TerminalCost::kCount, TerminalCost::kQueue}) {
    RolloutOptions o;
    o.lookahead_s = 0;  // t steps, whatever the epoch
    o.samples = 4, o.lookahead = 1, o.terminal = terminal;
    RolloutPolicy rollout(env, o, BasePolicy(std::make_unique<GreedyPolicy>(model), "greedy"));
    Rng rng(1);
    Controls out;
    rollout.decide(x, rng, out);
    const Controls& c = rollout.last_candidates();
    const std::vector<int64_t>& q = rollout.last_q();
    ASSERT_EQ(c.size(), q.size());
    ASSERT_EQ(c[0], Control::move(1));  // the base control first
    const int stay = static_cast<int>(std::find(c.begin(), c.end(), Control::stay()) - c.begin());
    ASSERT_LT(stay, static_cast<int>(c.size()));
    if (terminal == TerminalCost::kCount) {
      // Two steps of 1 and |r| = 1 at the end, whatever the first control.
      EXPECT_EQ(q[0], 4 * 3);
      EXPECT_EQ(q[stay], 4 * 3);
    } else {
      // Moving first: at node 2 after greedy's step, 1 + 7 epochs still to wait; staying: 1 + 8.
      EXPECT_EQ(q[0], 4 * (2 + 1 + 7));
      EXPECT_EQ(q[stay], 4 * (2 + 1 + 8));
    }
    EXPECT_EQ(out[0], Control::move(1));
  }
}

using QPair = std::pair<int64_t, int64_t>;

// Q-factors (over 4 samples) of moving to node 1 and of staying, for a taxi at node 0 of the
// line with `requests` waiting, truncated after the first step.
QPair move_and_stay_q(const LineWithoutArrivals& fixture, const std::vector<Request>& requests,
                       TerminalCost terminal) {
  State x = initial_state({0});
  fixture.model.step(x, Controls(1), requests);
  RolloutOptions o;
  o.lookahead_s = 0;  // t steps, whatever the epoch
  o.samples = 4, o.lookahead = 0, o.terminal = terminal;
  RolloutPolicy rollout(fixture.env, o, BasePolicy(std::make_unique<GreedyPolicy>(fixture.model), "greedy"));
  Rng rng(1);
  Controls out;
  rollout.decide(x, rng, out);
  EXPECT_EQ(out[0], Control::move(1));
  const Controls& c = rollout.last_candidates();
  const size_t move = std::find(c.begin(), c.end(), Control::move(1)) - c.begin();
  const size_t stay = std::find(c.begin(), c.end(), Control::stay()) - c.begin();
  if (move >= c.size() || stay >= c.size()) {
    ADD_FAILURE() << "move to 1 and stay are not both candidates";
    return {-1, -1};
  }
  return {rollout.last_q()[move], rollout.last_q()[stay]};
}

// Two requests far along a line and one taxi: the queue cost has the second wait for the
// first one's trip instead of counting on the taxi for both at once.
TEST(Rollout, TheQueueTruncationCostMakesLaterRequestsWaitForABusyTaxi) {
  const LineWithoutArrivals fixture(/*dropoff_epochs=*/2);
  const std::vector<Request> far{Request{-1, 9, 5, 0}, Request{-1, 8, 9, 0}};
  // One step (both wait: 2), then 2 more at truncation plus the way to each request. From
  // node 1: the first at 8, boarded in 1, 4 to its dropoff 5 and 2 there: free at 15, then
  // 3 to 8.
  EXPECT_EQ(move_and_stay_q(fixture, far, TerminalCost::kQueue),
            QPair(4 * (2 + 2 + 8 + 18), 4 * (2 + 2 + 9 + 19)));
}

// The same two requests charged as a nearest-request dispatcher serves them: from node 1 the
// one at 8 first (7 away, boarded in 1, 1 to its dropoff 9 and 2 there: free at 11), then the
// one at 9 where it stands; staying at 0, 8 then 12.
TEST(Rollout, TheNearestTruncationCostServesTheQueueNearestFirst) {
  const LineWithoutArrivals fixture(/*dropoff_epochs=*/2);
  const std::vector<Request> far{Request{-1, 9, 5, 0}, Request{-1, 8, 9, 0}};
  EXPECT_EQ(move_and_stay_q(fixture, far, TerminalCost::kNearest),
            QPair(4 * (2 + 2 + 7 + 11), 4 * (2 + 2 + 8 + 12)));
}

// One taxi at node 4 of the line, two requests: a fresh one at 6 (nearest, a short trip to 5)
// and an old one at 1 (a long trip to 9) that leaves unless boarded within the next 4 steps,
// just time enough to reach it. Greedy heads for the nearest; rollout that knows the maximum
// wait serves the one about to leave first, and without it would not.
Control rollout_first_move(const LineWithoutArrivals& fixture) {
  State x = initial_state({4});
  x.time = 20;
  x.outstanding = {Request{0, 1, 9, 7}, Request{1, 6, 5, 19}};
  x.next_request_id = 2;
  RolloutOptions o;
  o.lookahead_s = 0;
  o.samples = 2, o.lookahead = 20;  // every trajectory runs until both are served or gone
  RolloutPolicy rollout(fixture.env, o, BasePolicy(std::make_unique<GreedyPolicy>(fixture.model), "greedy"));
  Rng rng(1);
  Controls out;
  rollout.decide(x, rng, out);
  EXPECT_EQ(rollout.last_candidates()[0], Control::move(5));  // the base: the nearest request
  return out[0];
}

TEST(Rollout, ServesTheRequestAboutToLeaveFirstWhenItKnowsTheMaximumWait) {
  // Waits 16 epochs at most (the old one is gone unless boarded by time 24), leaving costs 30:
  // 2 + 2 + 1 + 30 going to 6 first against 3 + 15 going to 1 first.
  const LineWithoutArrivals knows(0, Abandonment{16, 30});
  EXPECT_EQ(rollout_first_move(knows), Control::move(3));
  // Unaware: 2 + 8 going to 6 first against 3 + 15 going to 1 first.
  const LineWithoutArrivals unaware(0);
  EXPECT_EQ(rollout_first_move(unaware), Control::move(5));
}

// The SUMO worlds give rollout's options the short-epoch regime's defaults; what a scenario
// file or --param sets stays; rollout-ce keeps certainty equivalence where the paper used it.
TEST(Rollout, AWorldsDefaultsGiveTheLookaheadItsRegime) {
  ScenarioConfig config = testing::load_config(testing::source_dir() + "/configs/default.toml");
  WorldInfo short_epochs;
  short_epochs.policy_defaults = short_epoch_lookahead_defaults();
  const ScenarioConfig sumo = for_world(config, short_epochs, core_policies());
  for (const char* name : {"rollout", "rollout-ce"}) {
    const OptionTable<RolloutOptions>& table = std::string(name) == "rollout" ? rollout_table() : rollout_ce_table();
    const RolloutOptions paper = table.read(for_world(config, model_world_info(), core_policies()).params, name);
    EXPECT_EQ(paper.terminal, TerminalCost::kCount) << name;
    EXPECT_EQ(paper.deviate_z, 0) << name;
    EXPECT_EQ(paper.stops, Stops::kAny) << name;
    const RolloutOptions o = table.read(sumo.params, name);
    EXPECT_EQ(o.terminal, TerminalCost::kQueue) << name;
    EXPECT_EQ(o.deviate_z, 2) << name;
    EXPECT_EQ(o.stops, Stops::kBase) << name;
    EXPECT_EQ(o.boardings, Boardings::kAny) << name;
    EXPECT_EQ(o.futures, Futures::kStochastic) << name;
  }
  // A SUMO user's own scenario: the same, but its queue charged nearest first.
  WorldInfo user_scenario;
  user_scenario.policy_defaults = user_scenario_lookahead_defaults();
  const RolloutOptions user = rollout_table().read(for_world(config, user_scenario, core_policies()).params, "rollout");
  EXPECT_EQ(user.terminal, TerminalCost::kNearest);
  EXPECT_EQ(user.deviate_z, 2);
  EXPECT_EQ(user.stops, Stops::kBase);
  EXPECT_EQ(user.boardings, Boardings::kBase);
  EXPECT_EQ(rollout_ce_table().read(config.params, "rollout-ce").futures, Futures::kCertaintyEquivalent);
  apply_param_override(config, "rollout.deviate_z=0", core_policies());
  EXPECT_EQ(rollout_table().read(for_world(config, short_epochs, core_policies()).params, "rollout").deviate_z, 0);
}

// A taxi greedy sends towards a request may be sent elsewhere, not stopped; a taxi greedy
// leaves standing keeps "stay" (its base control) among its candidates.
TEST(Rollout, StopsAtTheBaseOnlyKeepsStayOutOfAMovingTaxisCandidates) {
  const LineWithoutArrivals fixture(0);
  const PlanningModel& model = fixture.model;
  State x = initial_state({0, 4});
  model.step(x, Controls(2), {Request{-1, 9, 5, 0}});
  for (Stops stops : {Stops::kAny, Stops::kBase}) {
    RolloutOptions o;
    o.lookahead_s = 0;  // t steps, whatever the epoch
    o.samples = 4, o.lookahead = 1, o.stops = stops;
    RolloutPolicy rollout(fixture.env, o, BasePolicy(std::make_unique<GreedyPolicy>(model), "greedy"));
    Rng rng(1);
    Controls out;
    rollout.decide(x, rng, out);
    // The last agent decided is taxi 1 at node 4, sent on by greedy (taxi 0 is farther).
    const Controls& c = rollout.last_candidates();
    ASSERT_EQ(c[0], Control::move(5));
    EXPECT_EQ(std::count(c.begin(), c.end(), Control::stay()), stops == Stops::kAny ? 1 : 0);
    EXPECT_GE(c.size(), 2u);  // the other move is still a candidate
  }
}

// A taxi its base boards at its junction may be sent on instead (boardings = any): on a line,
// the person at node 4 rides four streets away from the three at node 5, each riding one
// street; rollout leaves the one at 4 for later and heads for the three. With boardings =
// base the taxi boards as greedy does, and rollout does not score it.
TEST(Rollout, BoardingsAtTheBaseKeepTheBaseBoarding) {
  const LineWithoutArrivals fixture(0);
  const PlanningModel& model = fixture.model;
  State x = initial_state({4});
  model.step(x, Controls(1),
             {Request{-1, 4, 0, 0}, Request{-1, 5, 6, 0}, Request{-1, 5, 6, 0}, Request{-1, 5, 6, 0}});
  for (Boardings boardings : {Boardings::kAny, Boardings::kBase}) {
    RolloutOptions o;
    o.lookahead_s = 0;
    o.samples = 4, o.lookahead = 6, o.boardings = boardings;
    RolloutPolicy rollout(fixture.env, o, BasePolicy(std::make_unique<GreedyPolicy>(model), "greedy"));
    Rng rng(1);
    Controls out;
    rollout.decide(x, rng, out);
    if (boardings == Boardings::kAny) {
      EXPECT_EQ(out[0], Control::move(5));
      EXPECT_EQ(rollout.stats().deviations, 1);
    } else {
      EXPECT_EQ(out[0].type, ControlType::kPickup);
      EXPECT_EQ(rollout.stats().decided, 0);
    }
  }
}

// rollout.agents = K re-decides only the K free taxis nearest a waiting request; the others
// keep the base policy's control. Taxis at 5, 6 and 0 of the 3x3 grid, one request at 8:
// 1, 2 and 4 streets away.
TEST(Rollout, DecidesOnlyTheTaxisNearestAWaitingRequestWhenAsked) {
  const Tiny tiny(0.5);
  const State x = tiny.state({5, 6, 0}, {{8, 0}});
  for (int agents : {0, 1, 2}) {
    RolloutOptions o;
    o.lookahead_s = 0;
    o.samples = 8, o.lookahead = 4, o.agents = agents;
    RolloutPolicy rollout(tiny.env(), o, tiny.greedy());
    Rng rng(3);
    Controls out;
    rollout.decide(x, rng, out);
    const Controls& base = rollout.last_base();
    EXPECT_EQ(rollout.stats().decided, agents == 0 ? 3 : agents) << agents;
    // The last taxi decided: taxi 0 (node 5, whose moves are to 2, 4 and 8) when only one
    // is, taxi 1 (node 6) when two are, taxi 2 (node 0) when all are.
    const Controls& c = rollout.last_candidates();
    const int last = agents == 0 ? 2 : agents - 1;
    EXPECT_EQ(c[0], base[last]) << agents;
    if (agents == 1) {
      EXPECT_NE(std::find(c.begin(), c.end(), Control::move(2)), c.end());
      EXPECT_NE(std::find(c.begin(), c.end(), Control::move(4)), c.end());
    }
    for (int l = agents == 0 ? 3 : agents; l < 3; ++l) EXPECT_EQ(out[l], base[l]) << agents << " taxi " << l;
  }
}

// A base policy that never moves a taxi.
class StayPolicy : public Policy {
 public:
  void decide(const State& state, Rng&, Controls& out) override { out.assign(state.agents.size(), Control::stay()); }
  std::unique_ptr<Policy> clone() const override { return std::make_unique<StayPolicy>(); }
};

TEST(Rollout, TheLookaheadKeepsItsReachInTimeWithShortEpochs) {
  RolloutOptions o;
  o.lookahead = 10;
  EXPECT_EQ(o.steps_for(60), 10);  // the paper's t: 240 s are 4 steps
  EXPECT_EQ(o.steps_for(8), 30);   // SUMO's epochs: 240 s ahead
  o.lookahead_s = 0;
  EXPECT_EQ(o.steps_for(8), 10);
  // Through the registry the default applies (world sumo gets 30 steps unless asked otherwise).
  const PolicyParams filled = core_policies().with_defaults("rollout", PolicyParams());
  EXPECT_DOUBLE_EQ(filled.number("rollout.lookahead_s"), 240);
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// The gate's paired squares: per candidate, the sum over samples of (its trajectory's cost -
// the base control's on the same future)^2, checked against every sample run in full, in the
// one-after-another lookahead and over the tree of shared futures (where trajectories that
// finish early take their ancestors' costs).
TEST(RolloutGate, SquaredPairedDifferencesAreExactInBothLookaheads) {
  const Tiny tiny(0.3);
  const State x = tiny.state({1, 6}, {{2, 0}});
  RolloutOptions o;
  o.lookahead_s = 0;  // t steps, whatever the epoch
  o.samples = 3000, o.lookahead = 3, o.deviate_z = 1, o.terminal = TerminalCost::kCount;
  std::vector<int64_t> sq_of[2];
  for (int batched = 0; batched < 2; ++batched) {
    BasePolicy base = batched ? BasePolicy(std::make_unique<BatchedGreedy>(tiny.model), "greedy") : tiny.greedy();
    RolloutPolicy rollout(tiny.env(), o, base);
    Rng rng(5);
    Controls decided;
    rollout.decide(x, rng, decided);
    Rng same(5);
    LookaheadScenarios futures;
    futures.sample_stochastic(tiny.demand, same, o.samples, o.lookahead + 1);
    const Controls& candidates = rollout.last_candidates();
    std::vector<int64_t> cost(o.samples), base_cost(o.samples);
    for (size_t c = 0; c < candidates.size(); ++c) {
      int64_t squares = 0, q = 0;
      for (int k = 0; k < o.samples; ++k) {
        State st = x;
        Controls u = {decided[0], candidates[c]};
        int64_t total = 0;
        for (int i = 0; i <= o.lookahead; ++i) {
          if (i > 0) GreedyPolicy::decide_all(tiny.g, st, u.data());
          total += tiny.model.step(st, u.data(), futures.arrivals(k, i), futures.count(k, i));
        }
        total += static_cast<int64_t>(st.outstanding.size());
        if (c == 0) base_cost[k] = total;
        squares += (total - base_cost[k]) * (total - base_cost[k]);
        q += total;
      }
      EXPECT_EQ(rollout.last_sq()[c], squares) << "candidate " << c << (batched ? " (tree)" : "");
      // Candidate 0's costs are carried from agent 0's chosen candidate, not simulated again.
      EXPECT_EQ(rollout.last_q()[c], q) << "candidate " << c << (batched ? " (tree)" : "");
    }
    EXPECT_EQ(rollout.last_sq()[0], 0);
    EXPECT_GT(*std::max_element(rollout.last_sq().begin(), rollout.last_sq().end()), 0);  // the candidates differ
    sq_of[batched] = rollout.last_sq();
  }
  EXPECT_EQ(sq_of[0], sq_of[1]);
}

// Without noise (no arrivals: every sample the same) the gate is the plain argmin whatever
// z: a stay-put base with a request at the taxi's own node is left for the pickup.
TEST(RolloutGate, ExactQFactorsAlwaysPassTheGate) {
  const LineWithoutArrivals fixture(0);
  State x = initial_state({3});
  fixture.model.step(x, Controls(1), {Request{-1, 3, 5, 0}});
  RolloutOptions o;
  o.lookahead_s = 0;  // t steps, whatever the epoch
  o.samples = 8, o.lookahead = 4, o.deviate_z = 100, o.terminal = TerminalCost::kCount;
  RolloutPolicy rollout(fixture.env, o, BasePolicy(std::make_unique<StayPolicy>(), "stay"));
  Rng rng(1);
  Controls out;
  rollout.decide(x, rng, out);
  const Controls& c = rollout.last_candidates();
  ASSERT_EQ(c[0], Control::stay());
  for (size_t k = 0; k < c.size(); ++k) {  // each sample differs by the same amount
    const int64_t d = (rollout.last_q()[k] - rollout.last_q()[0]) / o.samples;
    EXPECT_EQ(rollout.last_sq()[k], o.samples * d * d) << k;
  }
  EXPECT_EQ(out[0], Control::pickup());
  EXPECT_EQ(rollout.stats().deviations, 1);
  EXPECT_EQ(rollout.stats().held, 0);
}

// With noise the gate passes a candidate exactly when its mean gain over the base control
// exceeds z standard errors of the paired difference: below the best candidate's z-score it
// deviates as the plain argmin does, above every candidate's it keeps the base control.
TEST(RolloutGate, DeviatesOnlyBeyondZStandardErrors) {
  const Tiny tiny(0.4);
  const State x = tiny.state({4}, {});  // one idle taxi; requests may appear at 6 or 8, greedy stays till then
  RolloutOptions o;
  o.lookahead_s = 0;  // t steps, whatever the epoch
  o.samples = 400, o.lookahead = 3, o.terminal = TerminalCost::kCount;
  auto run = [&](double z, Controls& out) {
    o.deviate_z = z;
    auto r = std::make_unique<RolloutPolicy>(tiny.env(), o, tiny.greedy());
    Rng rng(3);
    r->decide(x, rng, out);
    return r;
  };
  Controls plain, loose, strict;
  run(0, plain);
  ASSERT_NE(plain[0], Control::stay()) << "a move toward the likely pickups should beat staying";
  // z-scores of every candidate against staying, from the exposed sums.
  const auto b = run(1e-6, loose);
  const std::vector<int64_t>& q = b->last_q();
  const std::vector<int64_t>& sq = b->last_sq();
  const double n = o.samples;
  double best_z = 0;
  for (size_t c = 1; c < q.size(); ++c) {
    const double mean = double(q[c] - q[0]) / n;
    const double var = (double(sq[c]) / n - mean * mean) * n / (n - 1);
    if (mean < 0) best_z = std::max(best_z, -mean / std::sqrt(var / n));
  }
  ASSERT_GT(best_z, 0.5);
  ASSERT_LT(best_z, 50);  // noisy: a gate of 50 standard errors would hold it
  EXPECT_EQ(loose, plain);
  EXPECT_EQ(b->stats().deviations, 1);
  const auto s = run(best_z * 1.01, strict);
  EXPECT_EQ(strict[0], Control::stay());
  EXPECT_EQ(s->stats().deviations, 0);
  EXPECT_EQ(s->stats().held, 1);
}

}  // namespace
}  // namespace fleetplay
