// The GNN policy approximation and online play (issue 10): features, the graph convolution,
// model files, the libtorch/Eigen agreement, training, training-data files, and online
// play's decision as an exact one-agent-at-a-time argmin over the GNN base policy.
#include <gtest/gtest.h>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "learn/gnn_features.h"
#include "learn/gnn_model.h"
#include "learn/gnn_network.h"
#include "learn/nonzero_inputs.h"
#include "learn/gnn_policy.h"
#include "learn/gnn_samples.h"
#include "learn/gnn_training.h"
#include "learn/model_library.h"
#include "learn/switching_policy.h"
#include "learn/training_data.h"
#include "config/scenario_config.h"
#include "policy/core_policies.h"
#include "policy/greedy.h"
#include "run/demand_schedule.h"
#include "run/model_world.h"
#include "run/run_episode.h"
#include "run/visited_state.h"
#include "policy/rollout.h"
#include "test_support.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

// 3x3 grid, node r*3+c:
//   6 7 8
//   3 4 5
//   0 1 2
struct Grid {
  StreetGraph g = testing::grid_graph(3, 3);
  PlanningModel model{g};
  PolicyEnv env(const DemandModel& d, int horizon) const {
    PolicyEnv e;
    e.model = &model;
    e.demand = &d;
    e.horizon = horizon;
    return e;
  }
};

TEST(GnnFeatures, EveryChannelOnAHandMadeState) {
  const Grid grid;
  GnnFeatures f(grid.g, 3);
  ASSERT_EQ(f.shape().node_channels(), 5);
  State x = initial_state({4, 4, 8});
  x.agents[1].tau = 2, x.agents[1].dropoff = 0;  // busy, 2 epochs from its dropoff
  for (int p : {2, 2, 6}) {
    Request r;
    r.id = x.next_request_id++;
    r.pickup = p, r.dropoff = 0;
    x.outstanding.push_back(r);
  }
  const Controls context = {Control::move(1), Control::move(3), Control::move(5)};
  std::vector<float> node(f.shape().node_values(), -1.0f), global(3, -1.0f);
  auto at = [&](int n, int c) { return node[n * 5 + c]; };

  // Agent 0 decided: its presence is channel 0, agents 1 and 2 follow.
  f.compute(x, 0, context.data(), node.data(), global.data());
  for (int n = 0; n < 9; ++n) {
    EXPECT_EQ(at(n, 0), n == 4 ? 1.0f : 0.0f) << n;
    EXPECT_EQ(at(n, 1), n == 4 ? 1.0f : 0.0f) << n;
    EXPECT_EQ(at(n, 2), n == 8 ? 1.0f : 0.0f) << n;
    // Other agents' next moves: agent 2's move to 5; busy agent 1's control is ignored and
    // agent 0's own is not a feature of itself.
    EXPECT_EQ(at(n, 3), n == 5 ? 1.0f : 0.0f) << n;
    EXPECT_EQ(at(n, 4), n == 2 ? 2.0f : n == 6 ? 1.0f : 0.0f) << n;
  }
  // tau over the longest travel time of the grid (4 epochs, corner to corner).
  EXPECT_EQ(global, (std::vector<float>{0.0f, 0.5f, 0.0f}));

  // Agent 2 decided: channel 0 is agent 2, then agents 0 and 1.
  f.compute(x, 2, context.data(), node.data(), global.data());
  for (int n = 0; n < 9; ++n) {
    EXPECT_EQ(at(n, 0), n == 8 ? 1.0f : 0.0f) << n;
    EXPECT_EQ(at(n, 1), n == 4 ? 1.0f : 0.0f) << n;
    EXPECT_EQ(at(n, 2), n == 4 ? 1.0f : 0.0f) << n;
    EXPECT_EQ(at(n, 3), n == 1 ? 1.0f : 0.0f) << n;  // agent 0's move to 1
  }
  EXPECT_EQ(global, (std::vector<float>{0.0f, 0.0f, 0.5f}));

  // A boarding counts at the boarding agent's node.
  State y = initial_state({2, 0, 0});
  y.outstanding = x.outstanding;
  const Controls boarding = {Control::stay(), Control::stay(), Control::pickup()};
  f.compute(y, 0, boarding.data(), node.data(), global.data());
  EXPECT_EQ(at(0, 3), 1.0f);  // agent 2 boards at node 0
  const Controls boarding_at_2 = {Control::pickup(), Control::stay(), Control::stay()};
  f.compute(y, 1, boarding_at_2.data(), node.data(), global.data());
  EXPECT_EQ(at(2, 3), 1.0f);
}

// 0 <-> 1 <-> 2
StreetGraph path3() {
  std::vector<GraphNode> nodes = {{"a", 0, 0}, {"b", 100, 0}, {"c", 200, 0}};
  std::vector<GraphEdge> edges = {{"ab", 0, 1, 100, 10, 1}, {"ba", 1, 0, 100, 10, 1},
                                  {"bc", 1, 2, 100, 10, 1}, {"cb", 2, 1, 100, 10, 1}};
  return StreetGraph(nodes, edges, {}, "path3");
}

TEST(GnnNetwork, GraphConvolutionEqualsAHandComputation) {
  const StreetGraph g = path3();
  const GcnAdjacency a = gcn_adjacency(g);
  // A + I has degrees 2, 3, 2: A_hat = D^-1/2 (A + I) D^-1/2.
  ASSERT_EQ(a.offset, (std::vector<int32_t>{0, 2, 5, 7}));
  EXPECT_FLOAT_EQ(a.value[0], 0.5f);
  EXPECT_FLOAT_EQ(a.value[1], 1.0f / std::sqrt(6.0f));
  EXPECT_FLOAT_EQ(a.value[3], 1.0f / 3.0f);

  GnnArchitecture arch;
  arch.nodes = 3, arch.node_channels = 1, arch.global = 1, arch.outputs = 1;
  arch.gcn_widths = {1};
  GnnNetwork net(arch);
  net.gcn_layers()[0].weight = {2.0f};
  net.gcn_layers()[0].bias = {-1.0f};
  net.mlp_layers()[0].weight = {1.0f, 1.0f, 1.0f, 0.5f};
  const float node[3] = {1.0f, 0.0f, 2.0f}, global[1] = {2.0f};
  // t = 2x = (2, 0, 4); A_hat t = (1, 6/sqrt(6), 2); minus 1, relu: (0, sqrt(6) - 1, 1);
  // readout 0 + sqrt(6) - 1 + 1 + 0.5 * 2 = sqrt(6) + 1.
  float out = 0;
  GnnNetwork::Workspace ws;
  net.forward(a, node, global, 1, &out, ws);
  EXPECT_NEAR(out, std::sqrt(6.0f) + 1.0f, 1e-6);
  EXPECT_NEAR(torch_forward(net, a, node, global, 1)[0], std::sqrt(6.0f) + 1.0f, 1e-6);
}

// The forward takes subnormal values as zero (for speed on Intel cores) and gives the caller
// its floating-point mode back: SUMO and the planning model run in the same thread.
TEST(GnnNetwork, SubnormalWeightsCountAsZeroAndTheCallersFloatModeIsKept) {
  const StreetGraph g = path3();
  const GcnAdjacency a = gcn_adjacency(g);
  GnnArchitecture arch;
  arch.nodes = 3, arch.node_channels = 1, arch.global = 1, arch.outputs = 1;
  arch.gcn_widths = {1};
  GnnNetwork net(arch), zeroed(arch);
  for (GnnNetwork* n : {&net, &zeroed}) {
    n->gcn_layers()[0].weight = {2.0f};
    n->gcn_layers()[0].bias = {-1.0f};
  }
  net.mlp_layers()[0].weight = {1.0f, 1e-40f, 1.0f, 0.5f};  // node 1's weight subnormal
  zeroed.mlp_layers()[0].weight = {1.0f, 0.0f, 1.0f, 0.5f};
  ASSERT_EQ(std::fpclassify(net.mlp_layers()[0].weight[1]), FP_SUBNORMAL);
  net.prepare();
  zeroed.prepare();
  const float node[3] = {1.0f, 0.0f, 2.0f}, global[1] = {2.0f};
  float out = 0, out_zeroed = 0;
  GnnNetwork::Workspace ws;
#if defined(__SSE__)
  const unsigned mode = _mm_getcsr();
#endif
  net.forward(a, node, global, 1, &out, ws);
  zeroed.forward(a, node, global, 1, &out_zeroed, ws);
#if defined(__SSE__)
  EXPECT_EQ(_mm_getcsr(), mode);
#endif
  EXPECT_EQ(out, out_zeroed);
  EXPECT_NEAR(out, 2.0f, 1e-6);  // relu: (0, sqrt(6) - 1, 1); readout 0 + 0 + 1 + 0.5 * 2
  volatile float tiny = 1e-39f;  // subnormal arithmetic outside the forward still works
  EXPECT_GT(tiny * 2.0f, 0.0f);
}

// A model of untrained (libtorch-initialised) networks for `graph` and `agents`, the pickup
// network given random weights too (its empty-data default is a constant).
GnnModel untrained_model(const StreetGraph& graph, int agents) {
  GnnModel m = untrained_gnn_model(graph, agents);
  m.info.demand_name = "test";
  Rng rng(5);
  for (auto* layers : {&m.pickup.gcn_layers(), &m.pickup.mlp_layers()})
    for (DenseLayer& l : *layers)
      for (float& w : l.weight) w = static_cast<float>(rng.uniform() - 0.5);
  m.pickup.prepare();  // final weights, as a model read from its files
  return m;
}

std::vector<float> random_inputs(size_t count, uint64_t seed) {
  Rng rng(seed);
  std::vector<float> v(count);
  for (float& x : v) x = rng.uniform() < 0.2 ? static_cast<float>(rng.below(3)) : 0.0f;
  return v;
}

TEST(GnnNetwork, LibtorchAndEigenForwardsAgree) {
  const StreetGraph g = load_street_graph(testing::source_dir() + "/nets/downtown.net.xml");
  const GnnModel m = untrained_model(g, 3);
  const GcnAdjacency a = gcn_adjacency(g);
  const int batch = 7;
  const FeatureShape s{g.num_nodes(), 3};
  std::vector<float> node = random_inputs(batch * s.node_values(), 1);
  const std::vector<float> global = random_inputs(batch * 3, 2);
  std::fill(node.begin() + s.node_values(), node.begin() + 2 * s.node_values(), 0.0f);  // a sample of empty nodes
  // A sample with one taxi alone: most junctions are then out of the convolutions' reach.
  std::fill(node.begin() + 2 * s.node_values(), node.begin() + 3 * s.node_values(), 0.0f);
  node[2 * s.node_values() + 17 * s.node_channels()] = 1.0f;
  // Widths the inference has no unrolled loop for, next to the default architecture's.
  GnnArchitecture odd;
  odd.nodes = g.num_nodes(), odd.node_channels = s.node_channels(), odd.global = 3, odd.outputs = 2;
  odd.gcn_widths = {5, 3}, odd.mlp_widths = {7};
  GnnNetwork odd_net(odd);
  Rng rng(9);
  for (auto* layers : {&odd_net.gcn_layers(), &odd_net.mlp_layers()})
    for (DenseLayer& l : *layers) {
      for (float& w : l.weight) w = static_cast<float>(rng.uniform() - 0.5);
      for (float& b : l.bias) b = static_cast<float>(rng.uniform() - 0.5);
    }
  for (const GnnNetwork* net : {&m.pickup, &m.move, static_cast<const GnnNetwork*>(&odd_net)}) {
    const std::vector<float> torch = torch_forward(*net, a, node.data(), global.data(), batch);
    // The dense readout and the one over nonzero inputs (prepare()), both against libtorch.
    GnnNetwork dense = *net, sparse = *net;
    dense.mlp_layers();  // taking the layers drops the prepared readout
    sparse.prepare();
    ASSERT_FALSE(dense.prepared());
    // And the sparse one leaving out the junctions no feature reaches (their share precomputed).
    const GcnSharedRows shared = sparse.shared_rows(a);
    EXPECT_EQ(shared.nodes, g.num_nodes());
    for (const GcnSharedRows* rows : {static_cast<const GcnSharedRows*>(nullptr), &shared})
      for (const GnnNetwork* variant : {&dense, &sparse}) {
        if (rows && variant == &dense) continue;
        std::vector<float> eigen(batch * net->architecture().outputs);
        GnnNetwork::Workspace ws;
        variant->forward(a, node.data(), global.data(), batch, eigen.data(), ws, rows);
        ASSERT_EQ(torch.size(), eigen.size());
        for (size_t i = 0; i < eigen.size(); ++i)
          EXPECT_NEAR(eigen[i], torch[i], 1e-5)
              << i << (rows ? " (shared rows)" : variant == &sparse ? " (sparse readout)" : " (dense)");
      }
  }
}

TEST(GnnNetwork, SharedRowsOfAnotherOrChangedNetworkAreIgnored) {
  const StreetGraph g = load_street_graph(testing::source_dir() + "/nets/downtown.net.xml");
  GnnModel m = untrained_model(g, 3);
  const GcnAdjacency a = gcn_adjacency(g);
  const FeatureShape s{g.num_nodes(), 3};
  std::vector<float> node(s.node_values(), 0.0f), global(3, 0.0f);
  node[5 * s.node_channels()] = 1.0f;
  std::vector<float> plain(m.move.architecture().outputs), with(plain.size());
  GnnNetwork::Workspace ws;
  // The pickup network's rows given to the move network: not used, the output is the plain one.
  const GcnSharedRows foreign = m.pickup.shared_rows(a);
  ASSERT_GT(foreign.nodes, 0);
  m.move.forward(a, node.data(), global.data(), 1, plain.data(), ws);
  m.move.forward(a, node.data(), global.data(), 1, with.data(), ws, &foreign);
  EXPECT_EQ(plain, with);
  // Rows computed before the weights changed (and were prepared again) are stale.
  const GcnSharedRows before = m.move.shared_rows(a);
  ASSERT_GT(before.nodes, 0);
  for (float& b : m.move.gcn_layers()[0].bias) b += 1.0f;
  m.move.prepare();
  m.move.forward(a, node.data(), global.data(), 1, plain.data(), ws);
  m.move.forward(a, node.data(), global.data(), 1, with.data(), ws, &before);
  EXPECT_EQ(plain, with);
  // A network of one graph convolution has no shared rows.
  GnnArchitecture one;
  one.nodes = g.num_nodes(), one.node_channels = s.node_channels(), one.global = 3, one.outputs = 1;
  one.gcn_widths = {4}, one.mlp_widths = {8};
  GnnNetwork single(one);
  single.prepare();
  EXPECT_EQ(single.shared_rows(a).nodes, 0);
}

TEST(NonzeroInputs, TheVectorAndScalarListsAgree) {
  Rng rng(3);
  for (int n : {0, 1, 15, 16, 17, 32, 1347}) {
    std::vector<float> z(n);
    for (float& x : z) {
      const double u = rng.uniform();
      x = u < 0.6 ? 0.0f : u < 0.65 ? -0.0f : u < 0.7 ? std::nanf("") : static_cast<float>(u - 0.8);
    }
    std::vector<int32_t> fast(n + kNonzeroSlack), scalar(n + kNonzeroSlack);
    const int found = nonzero_indices(z.data(), n, fast.data());
    ASSERT_EQ(found, nonzero_indices_scalar(z.data(), n, scalar.data())) << n;
    fast.resize(found), scalar.resize(found);
    EXPECT_EQ(fast, scalar) << n;
    for (int k : fast) EXPECT_TRUE(z[k] != 0.0f) << k;  // NaN is kept, -0 is not
    EXPECT_EQ(found, std::count_if(z.begin(), z.end(), [](float x) { return x != 0.0f; })) << n;
  }
}

TEST(GnnModel, SaveLoadRoundTripGivesBitIdenticalOutputs) {
  const Grid grid;
  GnnModel m = untrained_model(grid.g, 2);
  m.info.eta = {0.5, 0.25, 0.25};
  m.info.training = "epochs=0 'quoted' \"both\"";
  const std::string dir = testing::temp_dir("gnn_model_roundtrip");
  save_gnn_model(dir, m);
  const GnnModel back = load_gnn_model(dir);
  EXPECT_EQ(back.info.map_hash, m.info.map_hash);
  EXPECT_EQ(back.info.eta, m.info.eta);
  EXPECT_EQ(back.info.training, m.info.training);
  const GcnAdjacency a = gcn_adjacency(grid.g);
  const FeatureShape s{9, 2};
  const std::vector<float> node = random_inputs(3 * s.node_values(), 3), global = random_inputs(6, 4);
  for (auto [before, after] : {std::pair{&m.pickup, &back.pickup}, std::pair{&m.move, &back.move}}) {
    std::vector<float> x(3 * before->architecture().outputs), y(x.size());
    GnnNetwork::Workspace ws;
    before->forward(a, node.data(), global.data(), 3, x.data(), ws);
    after->forward(a, node.data(), global.data(), 3, y.data(), ws);
    EXPECT_EQ(std::memcmp(x.data(), y.data(), sizeof(float) * x.size()), 0);
  }
}

TEST(GnnModel, AModelOfAnotherMapOrFleetIsRefused) {
  const Grid grid;
  const StreetGraph other = testing::grid_graph(3, 4);
  const GnnModel m = untrained_model(grid.g, 2);
  try {
    check_model_fits(m, other, 2, "DIR");
    FAIL() << "a model of another map was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("9 junctions"), std::string::npos) << msg;
    EXPECT_NE(msg.find("12 junctions"), std::string::npos) << msg;
  }
  EXPECT_THROW(check_model_fits(m, grid.g, 3, "DIR"), InputError);
  EXPECT_THROW(GnnPolicy(grid.model, std::make_shared<const GnnModel>(m), 3), InputError);
  // A damaged file and a model of another feature layout are refused with the file named.
  const std::string dir = testing::temp_dir("gnn_model_refused");
  save_gnn_model(dir, m);
  std::string meta = testing::read_file(dir + "/model.toml");
  meta.replace(meta.find("feature_layout = 1"), 18, "feature_layout = 9");
  testing::write_file(dir + "/model.toml", meta);
  EXPECT_THROW(load_gnn_model(dir), InputError);
  save_gnn_model(dir, m);
  std::filesystem::resize_file(dir + "/move.net", 200);
  try {
    load_gnn_model(dir);
    FAIL() << "a truncated network file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("move.net"), std::string::npos) << e.what();
  }
}

TEST(GnnTraining, LearnsATriviallyLearnableRuleAndLowersTheValidationLoss) {
  const Grid grid;
  // Pickup label: board exactly when the deciding agent stands in the left column (0, 3, 6).
  GnnSamples s;
  s.pickup.shape = s.move.shape = FeatureShape{9, 2};
  GnnFeatures f(grid.g, 2);
  Rng rng(11);
  const Controls context(2);
  std::vector<float> node(f.shape().node_values()), global(2);
  for (int i = 0; i < 600; ++i) {
    State x = initial_state({static_cast<int32_t>(rng.below(9)), static_cast<int32_t>(rng.below(9))});
    Request r;
    r.pickup = x.agents[0].node, r.dropoff = 8;
    x.outstanding.push_back(r);
    f.compute(x, 0, context.data(), node.data(), global.data());
    s.pickup.node.insert(s.pickup.node.end(), node.begin(), node.end());
    s.pickup.global.insert(s.pickup.global.end(), global.begin(), global.end());
    s.pickup.label.push_back(x.agents[0].node % 3 == 0);
    s.pickup.state.push_back(i);
  }
  GnnTrainOptions o;
  o.epochs = 30;
  o.batch = 32;
  const GnnTrainResult r = train_gnn(s, gcn_adjacency(grid.g), o);
  ASSERT_EQ(r.curve.size(), 30u);
  EXPECT_GE(r.pickup.accuracy, 0.9);
  EXPECT_LT(r.curve.back().validation_loss, r.curve.front().validation_loss);
}

TEST(GnnTraining, RolloutLabelsOfASmallGeneratedSetLowerTheValidationLoss) {
  const Grid grid;
  DemandModel d;
  d.name = "tiny";
  d.eta = Categorical({0.5, 0.5});
  std::vector<double> p(9, 1.0 / 9);
  d.pickup = Categorical(p);
  d.dropoff = Categorical(p);
  const PolicyEnv env = grid.env(d, 20);
  RolloutOptions ro;
  ro.lookahead_s = 0;  // t steps, whatever the epoch
  ro.samples = 64;
  ro.lookahead = 4;
  RolloutPolicy rollout(env, ro, BasePolicy(std::make_unique<GreedyPolicy>(grid.model), "greedy"));
  std::vector<LabelledState> states;
  for (int i = 0; i < 400; ++i) {
    Rng rng(mix_seed(3, i));
    LabelledState s;
    s.index = i;
    s.state = random_training_state(grid.g, d, 2, 20, rng);
    rollout.decide(s.state, rng, s.chosen);
    s.base = rollout.last_base();
    states.push_back(s);
  }
  const GnnSamples samples = gnn_samples(grid.g, states, 2);
  ASSERT_GT(samples.move.count(), 300);
  GnnTrainOptions o;
  o.epochs = 15;
  o.batch = 32;
  o.validation = 0.25;
  const GnnTrainResult r = train_gnn(samples, gcn_adjacency(grid.g), o);
  double first = -1, best = 1e30;
  for (const EpochStats& e : r.curve)
    if (e.network == "move") {
      if (first < 0) first = e.validation_loss;
      best = std::min(best, e.validation_loss);
    }
  EXPECT_LT(best, first);
  EXPECT_GT(r.move.accuracy, 0.3);  // better than choosing among ~4 legal controls at random
}

TEST(TrainingData, RecordsRoundTripAndForeignFilesAreRefused) {
  const Grid grid;
  DemandModel d;
  d.name = "tiny";
  d.eta = Categorical({0.2, 0.4, 0.4});
  d.pickup = Categorical(std::vector<double>(9, 1.0));
  d.dropoff = Categorical(std::vector<double>(9, 1.0));
  const TrainingDataHeader h = training_data_header(grid.g, 2, d, 30, "rollout samples=1", 7);
  const std::string dir = testing::temp_dir("training_data");
  const std::string path = dir + "/data.txt";
  std::string text = format_header(h);
  std::vector<LabelledState> written;
  for (int i = 0; i < 20; ++i) {
    Rng rng(i);
    LabelledState s;
    s.index = i;
    s.state = random_training_state(grid.g, d, 2, 30, rng);
    s.base = {Control::move(1), Control::stay()};
    s.chosen = {Control::pickup(), Control::move(5)};
    written.push_back(s);
    text += format_record(s);
  }
  testing::write_file(path, text + "20 3 | 1:0:0:-1");  // an interrupted last write
  const TrainingData back = read_training_data(path);
  ASSERT_EQ(back.states.size(), 20u);
  EXPECT_EQ(back.valid_bytes, static_cast<int64_t>(text.size()));
  for (size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(format_record(back.states[i]), format_record(written[i]));
    EXPECT_EQ(back.states[i].state.outstanding.size(), written[i].state.outstanding.size());
  }
  EXPECT_NO_THROW(check_training_header(back.header, h, path, true));
  const StreetGraph other = testing::grid_graph(3, 4);
  EXPECT_THROW(check_training_header(back.header, training_data_header(other, 2, d, 30, "rollout samples=1", 7), path, false),
               InputError);
  EXPECT_THROW(check_training_header(back.header, training_data_header(grid.g, 3, d, 30, "rollout samples=1", 7), path, false),
               InputError);
  EXPECT_THROW(check_training_header(back.header, training_data_header(grid.g, 2, d, 30, "rollout samples=2", 7), path, true),
               InputError);
  // A damaged record names the file and line.
  testing::write_file(path, format_header(h) + "0 3 | 1:0:0:-1 99:0:0:-1 | | s s | s s\n");
  try {
    read_training_data(path);
    FAIL() << "a node outside the map was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("data.txt:7"), std::string::npos) << e.what();
  }
}

// Exact Q-factor with lookahead t = 1 and base policy `base` in the second step (B = 1).
double exact_q(const PlanningModel& model, const DemandModel& d, Policy& base, const State& x, const Controls& u) {
  const int n = model.graph().num_nodes();
  std::vector<std::pair<double, std::vector<Request>>> outcomes = {{d.eta.probability(0), {}}};
  for (int p = 0; p < n; ++p)
    for (int q = 0; q < n; ++q) {
      const double pr = d.eta.probability(1) * d.pickup.probability(p) * d.dropoff.probability(q);
      if (pr == 0) continue;
      Request r;
      r.pickup = p, r.dropoff = q;
      outcomes.push_back({pr, {r}});
    }
  double total = 0;
  Rng unused(0);
  for (const auto& [p0, w0] : outcomes)
    for (const auto& [p1, w1] : outcomes) {
      State s = x;
      double cost = model.step(s, u, w0);
      Controls g;
      base.decide(s, unused, g);
      cost += model.step(s, g, w1);
      cost += s.outstanding.size();
      total += p0 * p1 * cost;
    }
  return total;
}

// At most one request a minute (with probability p_one), from the far corners (node 8, or 6)
// of the 3x3 grid to node 0.
DemandModel corner_demand(double p_one) {
  DemandModel d;
  d.name = "tiny";
  d.eta = Categorical({1 - p_one, p_one});
  std::vector<double> pickup(9, 0.0), dropoff(9, 0.0);
  pickup[8] = 0.7, pickup[6] = 0.3;
  dropoff[0] = 1.0;
  d.pickup = Categorical(pickup);
  d.dropoff = Categorical(dropoff);
  return d;
}

TEST(OnlinePlay, DecisionIsTheExactOneAgentAtATimeArgminOverTheGnnBase) {
  const Grid grid;
  const DemandModel d = corner_demand(0.4);
  auto gnn = std::make_shared<const GnnModel>(untrained_model(grid.g, 2));
  GnnPolicy base(grid.model, gnn, 2);
  State x = initial_state({4, 0});
  Request r;
  r.id = x.next_request_id++;
  r.pickup = 2, r.dropoff = 0;
  x.outstanding.push_back(r);
  const PolicyEnv env = grid.env(d, 60);
  RolloutOptions o;
  o.lookahead_s = 0;  // t steps, whatever the epoch
  o.samples = 50000;
  o.lookahead = 1;
  RolloutPolicy online(env, o, BasePolicy(std::make_unique<GnnPolicy>(base), "gnn"));
  Rng rng(3);
  Controls decided;
  online.decide(x, rng, decided);
  // Agents before l fixed to their decided controls, agents after l on the GNN's controls.
  Controls chosen;
  Rng unused(0);
  base.decide(x, unused, chosen);
  EXPECT_EQ(online.last_base(), chosen);
  for (int l = 0; l < 2; ++l) {
    Controls candidates;
    grid.model.legal_controls(x, l, true, candidates);
    double best = 1e300;
    for (const Control& c : candidates) {
      Controls u = chosen;
      u[l] = c;
      best = std::min(best, exact_q(grid.model, d, base, x, u));
    }
    Controls u = chosen;
    u[l] = decided[l];
    EXPECT_NEAR(exact_q(grid.model, d, base, x, u), best, 0.02) << "agent " << l;
    chosen[l] = decided[l];
  }
}

// gnn_steps: the GNN decides the first steps of the lookahead, greedy the rest. For one taxi
// (no later agents) and gnn_steps = 0 online play is rollout over greedy: each control's
// Q-factor over the same futures is the same integer (the GNN only orders the candidates).
TEST(OnlinePlay, GnnStepsHandTheLookaheadToGreedy) {
  const Grid grid;
  const DemandModel d = corner_demand(0.5);
  const PolicyEnv env = grid.env(d, 60);
  const GnnPolicy gnn(grid.model, std::make_shared<const GnnModel>(untrained_model(grid.g, 1)), 1);
  State x = initial_state({4});
  Request r;
  r.id = x.next_request_id++;
  r.pickup = 2, r.dropoff = 0;
  x.outstanding.push_back(r);
  // Each candidate control's Q-factor, by control.
  auto q_of = [&](const BasePolicy& base, int base_steps) {
    RolloutOptions o;
    o.lookahead_s = 0;  // t steps, whatever the epoch
    o.samples = 2000;
    o.lookahead = 3;
    o.gnn_steps = base_steps;
    RolloutPolicy policy(env, o, base);
    Rng rng(3);
    Controls decided;
    policy.decide(x, rng, decided);
    std::map<std::pair<int, int32_t>, int64_t> q;  // (type, target) -> Q
    for (size_t c = 0; c < policy.last_candidates().size(); ++c) {
      const Control& u = policy.last_candidates()[c];
      q[{static_cast<int>(u.type), u.target}] = policy.last_q()[c];
    }
    return q;
  };
  const BasePolicy over_gnn(std::make_unique<GnnPolicy>(gnn), "gnn");
  const auto rollout = q_of(BasePolicy(std::make_unique<GreedyPolicy>(grid.model), "greedy"), -1);
  EXPECT_EQ(q_of(over_gnn, 0), rollout);
  EXPECT_NE(q_of(over_gnn, -1), rollout);           // the GNN's own lookahead costs otherwise
  EXPECT_EQ(q_of(over_gnn, 3), q_of(over_gnn, -1));  // covering the lookahead: the GNN's
}

TEST(GnnPolicy, BatchedDecisionsEqualOneByOne) {
  const StreetGraph g = load_street_graph(testing::source_dir() + "/nets/downtown.net.xml");
  const PlanningModel model(g);
  DemandModel d = synthetic_demand(g, 25, 60, 6, "high");
  auto gnn = std::make_shared<const GnnModel>(untrained_model(g, 3));
  GnnPolicy batched(model, gnn, 3, 8), single(model, gnn, 3, 1);
  std::vector<State> states;
  for (int i = 0; i < 50; ++i) {
    Rng rng(i);
    states.push_back(random_training_state(g, d, 3, 60, rng));
  }
  std::vector<const State*> views;
  for (const State& s : states) views.push_back(&s);
  std::vector<Control> together(50 * 3);
  Rng rng(0);
  batched.decide_batch(views.data(), 50, rng, together.data());
  for (int i = 0; i < 50; ++i) {
    Controls one;
    single.decide(states[i], rng, one);
    for (int l = 0; l < 3; ++l) {
      EXPECT_EQ(one[l], together[i * 3 + l]) << "state " << i << " agent " << l;
      EXPECT_TRUE(model.is_legal(states[i], l, one[l]));
    }
  }
}

// Every decision of the switching policy, beside what the library's plain GNNs decide there.
struct DecisionLog : EpisodeObserver {
  std::vector<State> states;
  std::vector<Controls> controls;
  void on_decision(const State& state, const Controls& c, double) override {
    states.push_back(state);
    controls.push_back(c);
  }
};

struct SwitchingRun {
  Scenario scenario = build_scenario(testing::load_config(testing::source_dir() + "/configs/default.toml"));
  PolicyRegistry registry;
  PolicyParams params;
  SwitchingRun() {
    register_core_policies(registry);
    register_learned_policies(registry);
  }
  EpisodeResult run(const std::string& schedule_text, uint64_t seed, DecisionLog* log = nullptr) {
    const DemandSchedule schedule = parse_demand_schedule(schedule_text, scenario);
    ModelWorld world(scenario);
    PolicyEnv env = policy_env(scenario, world, schedule.first(), 1);
    for (const auto& [k, v] : params.values) env.params.set(k, v);
    env.params.set("switching.library", testing::source_dir() + "/models/default");
    const std::unique_ptr<Policy> p = registry.make("gnn", env);
    EXPECT_NE(dynamic_cast<SwitchingPolicy*>(p.get()), nullptr);
    EpisodeOptions o;
    o.seed = seed;
    if (log) o.observers.push_back(log);
    return run_episode(world, *p, draw_episode(scenario, schedule, seed), o);
  }
};

bool same_state(const State& a, const State& b) {
  if (a.time != b.time || a.agents.size() != b.agents.size() || a.outstanding.size() != b.outstanding.size()) return false;
  for (size_t l = 0; l < a.agents.size(); ++l) {
    const Agent &x = a.agents[l], &y = b.agents[l];
    if (x.node != y.node || x.transit != y.transit || x.tau != y.tau || x.dropoff != y.dropoff || x.street != y.street)
      return false;
  }
  for (size_t r = 0; r < a.outstanding.size(); ++r)
    if (a.outstanding[r].id != b.outstanding[r].id || a.outstanding[r].pickup != b.outstanding[r].pickup) return false;
  return true;
}

TEST(VisitedState, IsTheStateTheVisitorsOwnWholeEpisodeReachesAtThatEpoch) {
  // DAgger's states: the one at epoch k of the visitor's episode, as a whole episode under
  // the same seed meets it (ending it at k changes nothing before), the same for the same rng.
  const Scenario scenario = build_scenario(testing::load_config(testing::source_dir() + "/configs/default.toml"));
  const DemandModel& high = scenario.demand("high");
  GreedyPolicy greedy(*scenario.model);
  int piled = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    Rng rng(seed), again(seed), peek(seed);
    const uint64_t episode_seed = peek.next();
    const int epoch = static_cast<int>(peek.below(static_cast<uint32_t>(scenario.horizon)));
    const State visited = visited_state(scenario, high, greedy, rng);
    EXPECT_TRUE(same_state(visited, visited_state(scenario, high, greedy, again))) << seed;
    ASSERT_EQ(visited.time, epoch) << seed;
    ModelWorld world(scenario);
    DecisionLog log;
    EpisodeOptions o;
    o.seed = episode_seed;
    o.observers.push_back(&log);
    run_episode(world, greedy, draw_episode(scenario, high, episode_seed), o);
    ASSERT_EQ(static_cast<int>(log.states.size()), scenario.horizon);
    EXPECT_TRUE(same_state(visited, log.states[epoch])) << "seed " << seed << ", epoch " << epoch;
    piled += visited.outstanding.size() > 2;
  }
  EXPECT_GT(piled, 0) << "high demand under greedy should leave several requests waiting at some epoch";
}

TEST(Switching, ALowToHighScheduleSwitchesOnceToHighAndDecidesAsEachModelsGnn) {
  SwitchingRun r;
  DecisionLog log;
  const EpisodeResult result = r.run("0:low,30:high", 5296962133211991538ull, &log);
  ASSERT_EQ(result.switches.size(), 1u);
  const ModelSwitch& s = result.switches[0];
  EXPECT_EQ(s.from, "low");
  EXPECT_EQ(s.to, "high");
  EXPECT_GT(s.epoch, 30);
  EXPECT_NEAR(s.radius, 0.1113, 1e-4);
  EXPECT_GE(s.distance_from, s.radius);
  const ModelLibrary library = ModelLibrary::load(testing::source_dir() + "/models/default");
  GnnPolicy low(*r.scenario.model, library.models()[library.find("low")].model, 3),
      high(*r.scenario.model, library.models()[library.find("high")].model, 3);
  Rng rng(0);
  for (size_t k = 0; k < log.states.size(); ++k) {
    Controls expected;
    (static_cast<int>(k) < s.epoch ? low : high).decide(log.states[k], rng, expected);
    EXPECT_EQ(log.controls[k], expected) << "epoch " << k;
  }
}

TEST(Switching, StationaryDemandNeverSwitchesWithAnHourLongWindow) {
  // The default window (30 min, 2 min confirmation) trades ~0.4 false switches an hour at
  // high demand for a ~19 min delay (BENCHMARKS.md, "Switching"); an hour-long window with
  // 5 min confirmation makes ~0.03 an hour: none in these episodes.
  SwitchingRun r;
  r.params.set("switching.window_min", "60");
  r.params.set("switching.confirm_min", "5");
  for (const char* level : {"low", "high"})
    for (uint64_t seed = 1; seed <= 4; ++seed)
      for (const ModelSwitch& s : r.run(level, seed).switches)
        ADD_FAILURE() << level << " seed " << seed << ": switch at epoch " << s.epoch << " " << s.from << " -> " << s.to;
}

TEST(Switching, OffKeepsTheNetworkBesideTheSwitchingPolicy) {
  SwitchingRun r;
  ModelWorld world(r.scenario);
  PolicyEnv env = policy_env(r.scenario, world, r.scenario.demand("low"), 1);
  env.params.set("switching.library", testing::source_dir() + "/models/default");
  env.params.set("online-play.samples", "10");
  EXPECT_NE(dynamic_cast<SwitchingPolicy*>(r.registry.make("online-play", env).get()), nullptr);
  EXPECT_NE(dynamic_cast<SwitchingPolicy*>(r.registry.make("switching", env).get()), nullptr);
  env.params.set("online-play.switching", "off");
  EXPECT_EQ(dynamic_cast<SwitchingPolicy*>(r.registry.make("online-play", env).get()), nullptr);
  env.params.set("gnn.switching", "off");
  EXPECT_EQ(dynamic_cast<SwitchingPolicy*>(r.registry.make("gnn", env).get()), nullptr);
}

TEST(ModelLibrary, ListsModelsByRateAndRefusesWhatIsNotALibrary) {
  const ModelLibrary library = ModelLibrary::load(testing::source_dir() + "/models/downtown-3taxis");
  ASSERT_EQ(library.models().size(), 3u);
  EXPECT_EQ(library.models()[0].name, "low");
  EXPECT_EQ(library.models()[2].name, "high");
  EXPECT_EQ(library.max_per_epoch(), 6);
  EXPECT_EQ(library.centre_epoch_s(), 60);
  EXPECT_THROW(ModelLibrary::load(testing::source_dir() + "/models/downtown-3taxis/low"), InputError);
  EXPECT_THROW(ModelLibrary::load(testing::source_dir() + "/nets"), InputError);
}

TEST(ModelLibrary, NetworksThatDecideEvery8SecondsAreComparedByTheirPerMinuteDemand) {
  // Trained in world sumo (gen-data --world sumo), a network decides every 8 s but its centre
  // is the demand file's p_eta per minute: the library must bin the estimate per minute.
  const Grid grid;
  GnnModel m = untrained_model(grid.g, 2);
  m.info.eta = {0.5, 0.25, 0.25};
  m.info.epoch_s = 8;
  m.info.eta_epoch_s = 60;
  const std::string lib = testing::temp_dir("library_8s");
  save_gnn_model(lib + "/low", m);
  const GnnModel back = load_gnn_model(lib + "/low");
  EXPECT_EQ(back.info.epoch_s, 8);
  EXPECT_EQ(back.info.eta_epoch_s, 60);
  EXPECT_EQ(ModelLibrary::load(lib).centre_epoch_s(), 60);
  // A file written before eta_epoch_s counted its demand over its decision epoch; beside a
  // per-minute centre that is a library whose demands cannot be compared.
  save_gnn_model(lib + "/old", m);
  std::string meta = testing::read_file(lib + "/old/model.toml");
  const size_t at = meta.find("eta_epoch_s = 60\n");
  ASSERT_NE(at, std::string::npos) << meta;
  meta.erase(at, 17);
  testing::write_file(lib + "/old/model.toml", meta);
  EXPECT_EQ(load_gnn_model(lib + "/old").info.eta_epoch_s, 8);
  EXPECT_THROW(ModelLibrary::load(lib), InputError);
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// Found by fuzzing (fuzz_gnn_network): a header asking for a 404412-wide layer made the
// reader allocate 3 GB before noticing the file has no such weights. Now the architecture is
// sized first, in 64 bits, and refused by name.
TEST(GnnNetwork, AHeaderAskingForGigabytesIsRefusedBeforeAllocating) {
  for (const std::string header : {"nodes 9 node_channels 8 global 2 outputs 9\ngcn 212\nmlp 404412 40000\n",
                                   "nodes 2000000000 node_channels 8 global 2 outputs 9\ngcn 2000000000\nmlp 4\n",
                                   "nodes 9 node_channels 8 global -5 outputs 9\ngcn 4\nmlp 4\n"}) {
    std::istringstream in("fleetplay-gnn-network 1\n" + header + "floats 1\n");
    try {
      GnnNetwork::read(in, "huge.net");
      ADD_FAILURE() << header;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("huge.net"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// Found by fuzzing (fuzz_gnn_model): format = 2e74 (a float where an integer belongs) was
// converted to an integer with undefined behaviour; eta entries that were not numbers became
// 0 silently. Both are refused with the file named.
TEST(GnnModelFile, FloatsWhereIntegersBelongAndNonNumbersInEtaAreRefused) {
  const std::string dir = testing::temp_dir("model_toml_fuzz");
  for (const char* f : {"pickup.net", "move.net"})
    std::filesystem::copy_file(testing::source_dir() + "/tests/fuzz/seeds/fuzz_gnn_network/grid3-" + f, dir + "/" + f,
                               std::filesystem::copy_options::overwrite_existing);
  const std::string good = testing::read_file(testing::source_dir() + "/tests/fuzz/seeds/fuzz_gnn_model/grid3-model.toml");
  testing::write_file(dir + "/model.toml", good);
  EXPECT_NO_THROW(load_gnn_model(dir));
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"format = 1", "format = 2e74"},
                                 {"nodes = 9", "nodes = 9.5"},
                                 {"agents = 2", "agents = -2"},
                                 {"eta = [", "eta = ['x', "}}) {
    std::string bad = good;
    bad.replace(bad.find(from), from.size(), to);
    testing::write_file(dir + "/model.toml", bad);
    try {
      load_gnn_model(dir);
      ADD_FAILURE() << to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("model.toml"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fleetplay
