// The size-independent GNN family (issue 35): its ego-network features on a hand-made state,
// what they are invariant to, the local forward against whole-graph message passing, the
// libtorch/plain agreement on graphs of two sizes in one batch, model files that do not grow
// with the map, legal controls only, and training that learns rollout's labels.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numeric>

#include "learn/city_features.h"
#include "learn/city_network.h"
#include "learn/city_samples.h"
#include "learn/city_training.h"
#include "learn/gnn_model.h"
#include "learn/gnn_policy.h"
#include "learn/training_data.h"
#include "policy/greedy.h"
#include "policy/rollout.h"
#include "test_support.h"

namespace fleetplay {
namespace {

DemandModel uniform_demand(int nodes) {
  DemandModel d;
  d.name = "uniform";
  d.eta = Categorical({0.5, 0.5});  // 30 requests an hour
  std::vector<double> p(nodes, 1.0 / nodes);
  d.pickup = Categorical(p);
  d.dropoff = Categorical(p);
  return d;
}

// Random weights of a fixed seed (libtorch's initial ones are another test's business).
CityNetwork random_network(const CityArchitecture& a, uint64_t seed) {
  CityNetwork net(a);
  Rng rng(seed);
  for (DenseLayer& l : net.layers())
    for (std::vector<float>* v : {&l.weight, &l.bias})
      for (float& w : *v) w = static_cast<float>((rng.uniform() - 0.5) * 0.6);
  return net;
}

std::vector<LabelledState> random_states(const StreetGraph& g, const DemandModel& d, int agents, int count, uint64_t seed) {
  std::vector<LabelledState> states;
  for (int i = 0; i < count; ++i) {
    Rng rng(mix_seed(seed, i));
    LabelledState s;
    s.index = i;
    s.state = random_training_state(g, d, agents, 20, rng);
    s.base.resize(agents);
    GreedyPolicy::decide_all(g, s.state, s.base.data());
    s.chosen = s.base;
    states.push_back(s);
  }
  return states;
}

const float* row(const CityInput& in, int local) { return in.x.data() + static_cast<size_t>(local) * kCityChannels; }
int local_of(const CityInput& in, int junction) {
  return static_cast<int>(std::find(in.junction.begin(), in.junction.end(), junction) - in.junction.begin());
}

// 3x3 grid, node r*3+c, one-epoch streets of a minute:
//   6 7 8
//   3 4 5
//   0 1 2
TEST(CityFeatures, EveryKindOfFeatureOnAHandMadeState) {
  const StreetGraph g = testing::grid_graph(3, 3);
  const DemandModel d = uniform_demand(9);
  CityFeatures f(g, d, 60, 1);
  State x = initial_state({0, 2, 4});
  x.time = 5;
  x.agents[2].tau = 3;  // busy, free at its dropoff 8 in 3 minutes
  x.agents[2].dropoff = 8;
  x.outstanding = {{0, 1, 0, 1}, {1, 5, 0, 3}};  // waiting at 1 (4 min), at 5 (2 min)
  x.next_request_id = 2;
  const Controls context = {Control::stay(), Control::move(5), Control::stay()};
  CityInput in;
  f.compute(x, 0, context.data(), in);
  // One hop both ways around 0: itself, 1 and 3; candidates stay, 1, 3.
  ASSERT_EQ(in.nodes, 3);
  EXPECT_EQ(in.junction[0], 0);
  EXPECT_EQ(in.level_end, (std::vector<int32_t>{1, 3}));
  ASSERT_EQ(in.candidates(), 3);
  EXPECT_EQ(in.candidate_x, (std::vector<float>{1, 0, 0, 0.1f, 0, 0.1f}));
  EXPECT_FALSE(in.can_board);
  const float* s = row(in, 0);
  const float* one = row(in, local_of(in, 1));
  EXPECT_EQ(s[0], 1.0f);
  EXPECT_EQ(one[0], 0.0f);
  EXPECT_FLOAT_EQ(one[1], 0.1f);  // a minute away, /10
  EXPECT_FLOAT_EQ(one[3], std::log1p(1.0f));
  EXPECT_FLOAT_EQ(one[4], 0.4f);  // waited 4 minutes
  EXPECT_FLOAT_EQ(s[3], 0.0f);
  EXPECT_FLOAT_EQ(s[5], 0.0f);    // the other free agent stands at 2
  EXPECT_FLOAT_EQ(s[6], 0.0f);    // ... and moves to 5
  EXPECT_FLOAT_EQ(s[7], 0.0f);
  EXPECT_FLOAT_EQ(s[8], std::log1p(30.0f / 9));
  // Requests near 0: at 1 (1 min) and 5 (3 min).
  EXPECT_NEAR(s[10], std::exp(-1.0 / 3) + std::exp(-3.0 / 3), 1e-6);
  EXPECT_NEAR(s[11], std::exp(-0.1) + std::exp(-0.3), 1e-6);
  // The other free agent goes to 5: 3 minutes from 0.
  EXPECT_NEAR(s[12], std::exp(-1.0), 1e-6);
  EXPECT_FLOAT_EQ(s[16], 0.1f);  // nearest request: 1 minute
  // Agent 0 reaches the request at 1 first (1 min against 1 min from 2: ties count as its);
  // the one at 5 is nearer agent 1 (1 min against 3).
  EXPECT_FLOAT_EQ(s[17], 0.1f);
  EXPECT_FLOAT_EQ(one[17], 0.0f);
  EXPECT_FLOAT_EQ(s[22], std::log1p(1.0f));
  // Busy agent 2 is free at 8 in 3 min, 4 min from 0.
  EXPECT_NEAR(s[18], std::exp(-0.7), 1e-6);
  EXPECT_NEAR(s[19], 0.4 * std::exp(-0.1) + 0.2 * std::exp(-0.3), 1e-6);
  EXPECT_FLOAT_EQ(s[20], std::log1p(2.0f));
  EXPECT_FLOAT_EQ(s[21], std::log1p(2.0f));  // itself and agent 1
  // Agent 1 at 2 boards nothing; with a request at 2 and its pickup, that request is not waiting.
  x.outstanding.push_back({2, 2, 0, 4});
  const Controls boards = {Control::stay(), Control::pickup(), Control::stay()};
  f.compute(x, 0, boards.data(), in);
  EXPECT_FLOAT_EQ(row(in, 0)[20], std::log1p(2.0f));
}

TEST(CityFeatures, TheOtherAgentsOrderAndTheJunctionIdsDoNotMatter) {
  // Invariant: the input of agent l depends on the set of (other agent, its context control)
  // pairs, not on their order; and on travel times and counts, not on junction ids. (Which
  // agents decide first under one-agent-at-a-time is the order itself, and ties between
  // equal scores go to the lower candidate: those are not invariant.)
  const StreetGraph g = testing::grid_graph(4, 5);
  const DemandModel d = uniform_demand(20);
  CityFeatures f(g, d, 60, 3);
  for (const LabelledState& s : random_states(g, d, 6, 30, 7)) {
    const State& x = s.state;
    if (!x.agents[0].available()) continue;
    State y = x;
    Controls cy = s.base;
    std::reverse(y.agents.begin() + 1, y.agents.end());
    std::reverse(cy.begin() + 1, cy.end());
    CityInput a, b;
    f.compute(x, 0, s.base.data(), a);
    f.compute(y, 0, cy.data(), b);
    ASSERT_EQ(a.x.size(), b.x.size());
    for (size_t k = 0; k < a.x.size(); ++k) EXPECT_NEAR(a.x[k], b.x[k], 1e-5);  // sums in another order
  }
  // The same grid with its junctions numbered backwards.
  std::vector<GraphNode> nodes;
  std::vector<GraphEdge> edges;
  for (int v = g.num_nodes() - 1; v >= 0; --v) nodes.push_back(g.node(v));
  const int n = g.num_nodes();
  for (const GraphEdge& e : g.edges()) edges.push_back({e.id, n - 1 - e.from, n - 1 - e.to, e.length_m, e.speed_ms, e.epochs});
  const StreetGraph h(nodes, edges, g.options(), "grid");
  std::vector<double> p(n);
  for (int v = 0; v < n; ++v) p[v] = 1.0 + v;  // a demand that is not uniform
  DemandModel dg = d, dh = d;
  dg.pickup = Categorical(p);
  std::reverse(p.begin(), p.end());
  dh.pickup = Categorical(p);
  CityFeatures fg(g, dg, 60, 3), fh(h, dh, 60, 3);
  for (const LabelledState& s : random_states(g, d, 6, 30, 8)) {
    State y = s.state;
    for (Agent& a : y.agents) {
      a.node = n - 1 - a.node;
      if (a.dropoff >= 0) a.dropoff = n - 1 - a.dropoff;
    }
    for (Request& r : y.outstanding) r.pickup = n - 1 - r.pickup, r.dropoff = n - 1 - r.dropoff;
    Controls cy = s.base;
    for (Control& c : cy)
      if (c.type == ControlType::kMove) c.target = n - 1 - c.target;
    for (int l = 0; l < 6; ++l) {
      if (!s.state.agents[l].available()) continue;
      CityInput a, b;
      fg.compute(s.state, l, s.base.data(), a);
      fh.compute(y, l, cy.data(), b);
      ASSERT_EQ(a.nodes, b.nodes);
      for (int v = 0; v < a.nodes; ++v) {
        const int w = local_of(b, n - 1 - a.junction[v]);
        ASSERT_LT(w, b.nodes);
        for (int k = 0; k < kCityChannels; ++k) EXPECT_NEAR(row(a, v)[k], row(b, w)[k], 1e-5) << "feature " << k;
      }
    }
  }
}

TEST(CityNetwork, TheEgoNetworkGivesWhatMessagePassingOverTheWholeGraphGives) {
  const StreetGraph g = testing::grid_graph(6, 7);
  const DemandModel d = uniform_demand(42);
  CityArchitecture a;
  a.hidden = 8;
  a.layers = 2;
  a.head = 8;
  const CityNetwork net = random_network(a, 3);
  CityFeatures exact(g, d, 60, a.hops()), whole(g, d, 60, 20);  // 20 hops cover the map
  CityNetwork::Workspace ws;
  int compared = 0;
  for (const LabelledState& s : random_states(g, d, 5, 20, 9))
    for (int l = 0; l < 5; ++l) {
      if (!s.state.agents[l].available()) continue;
      CityInput small, all;
      exact.compute(s.state, l, s.base.data(), small);
      whole.compute(s.state, l, s.base.data(), all);
      ASSERT_EQ(all.nodes, 42);
      std::vector<float> p, q;
      const float lp = net.forward(small, true, p, ws), lq = net.forward(all, true, q, ws);
      ASSERT_EQ(p.size(), q.size());
      for (size_t c = 0; c < p.size(); ++c) EXPECT_NEAR(p[c], q[c], 1e-5);
      EXPECT_NEAR(lp, lq, 1e-5);
      ++compared;
    }
  EXPECT_GT(compared, 20);
}

TEST(CityNetwork, LibtorchAndPlainForwardsAgreeOnTwoMapsAndFleetsInOneBatch) {
  const StreetGraph small = testing::grid_graph(3, 3), large = testing::grid_graph(5, 8);
  const DemandModel ds = uniform_demand(9), dl = uniform_demand(40);
  std::vector<CitySample> samples;
  CityArchitecture a;
  a.hidden = 16;
  a.head = 16;
  append_city_samples(small, ds, 60, a.hops(), random_states(small, ds, 3, 10, 1), 0, samples);
  const size_t of_small = samples.size();
  append_city_samples(large, dl, 60, a.hops(), random_states(large, dl, 15, 10, 2), 10, samples);
  ASSERT_GT(of_small, 5u);
  ASSERT_GT(samples.size(), of_small + 20);
  const CityNetwork net = random_network(a, 5);
  const std::vector<std::vector<float>> torch = torch_city_forward(net, samples);
  CityNetwork::Workspace ws;
  for (size_t i = 0; i < samples.size(); ++i) {
    std::vector<float> scores;
    const float logit = net.forward(samples[i].input, true, scores, ws);
    ASSERT_EQ(torch[i].size(), scores.size() + 1);
    for (size_t c = 0; c < scores.size(); ++c) EXPECT_NEAR(scores[c], torch[i][c], 1e-5);
    EXPECT_NEAR(logit, torch[i].back(), 1e-5);
  }
}

GnnModel city_model(const CityNetwork& net, const StreetGraph& g) {
  GnnModel m;
  m.info.family = "city";
  m.info.map_name = map_name(g);
  m.info.map_hash = map_hash(g);
  m.info.trained_on = map_name(g) + ":" + map_hash(g);
  m.info.nodes = g.num_nodes();
  m.info.agents = 3;
  m.info.feature_layout = kCityFeatureLayoutVersion;
  m.info.demand_name = "uniform";
  m.info.eta = {0.5, 0.5};
  m.city = net;
  return m;
}

TEST(CityModel, OneNetworkDecidesLegallyOnTwoMapsAndFleetsAndItsFileDoesNotGrowWithTheMap) {
  CityArchitecture a;
  const CityNetwork net = random_network(a, 11);
  const std::string dir = testing::temp_dir("city_model");
  const StreetGraph small = testing::grid_graph(3, 3), large = testing::grid_graph(8, 9);
  save_gnn_model(dir + "/small", city_model(net, small));
  save_gnn_model(dir + "/large", city_model(net, large));
  EXPECT_EQ(std::filesystem::file_size(dir + "/small/city.net"), std::filesystem::file_size(dir + "/large/city.net"));
  const auto loaded = std::make_shared<const GnnModel>(load_gnn_model(dir + "/small"));
  ASSERT_TRUE(loaded->is_city());
  EXPECT_EQ(loaded->city.layers()[3].weight, net.layers()[3].weight);
  for (const auto& [g, agents] : {std::pair<const StreetGraph*, int>{&small, 3}, {&large, 15}}) {
    const PlanningModel model(*g);
    const DemandModel d = uniform_demand(g->num_nodes());
    GnnPolicy policy(model, loaded, agents, 32, &d, 60);  // another map and fleet than its own: allowed
    Rng rng(1);
    int decided = 0;
    for (const LabelledState& s : random_states(*g, d, agents, 20, 4)) {
      Controls u;
      policy.decide(s.state, rng, u);
      ASSERT_EQ(u.size(), static_cast<size_t>(agents));
      EXPECT_EQ(model.illegal_controls(s.state, u), 0);
      for (int l = 0; l < agents; ++l) decided += s.state.agents[l].available();
    }
    EXPECT_GT(decided, 20);
  }
}

TEST(CityTraining, LearnsRolloutsLabelsOnASmallGridAndLowersTheValidationLoss) {
  const StreetGraph g = testing::grid_graph(3, 3);
  const PlanningModel model(g);
  const DemandModel d = uniform_demand(9);
  PolicyEnv env;
  env.model = &model;
  env.demand = &d;
  env.horizon = 20;
  RolloutOptions ro;
  ro.lookahead_s = 0;
  ro.samples = 64;
  ro.lookahead = 4;
  RolloutPolicy rollout(env, ro, BasePolicy(std::make_unique<GreedyPolicy>(model), "greedy"));
  std::vector<LabelledState> states;
  for (int i = 0; i < 300; ++i) {
    Rng rng(mix_seed(3, i));
    LabelledState s;
    s.index = i;
    s.state = random_training_state(g, d, 2, 20, rng);
    rollout.decide(s.state, rng, s.chosen);
    s.base = rollout.last_base();
    states.push_back(s);
  }
  CityTrainOptions o;
  o.arch.hidden = 16;
  o.arch.head = 16;
  o.epochs = 12;
  o.batch = 32;
  o.validation = 0.25;
  std::vector<CitySample> samples;
  append_city_samples(g, d, 60, o.arch.hops(), states, 0, samples);
  ASSERT_GT(samples.size(), 300u);
  const CityTrainResult r = train_city(samples, o);
  ASSERT_EQ(r.curve.size(), 12u);
  double best = 1e30;
  for (const EpochStats& e : r.curve) best = std::min(best, e.validation_loss);
  EXPECT_LT(best, r.curve.front().validation_loss);
  EXPECT_GT(r.move_accuracy, 0.5);  // above choosing among ~3 legal controls at random
  // The same seed gives the same weights.
  const CityTrainResult again = train_city(samples, o);
  EXPECT_EQ(again.net.layers()[0].weight, r.net.layers()[0].weight);
}

}  // namespace
}  // namespace fleetplay
