#include "learn/gnn_training.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "graph/street_graph.h"
#include "learn/torch_runtime.h"
#include "util/rng.h"

namespace fleetplay {
namespace {

// The street graph's A_hat for libtorch: dense for small maps (one batched matmul), sparse
// COO for large ones (torch::mm over [n, batch * width]).
struct TorchAdjacency {
  torch::Tensor dense, sparse;
  int64_t nodes = 0;
  explicit TorchAdjacency(const GcnAdjacency& a) : nodes(a.nodes) {
    std::vector<int64_t> rows, cols;
    for (int i = 0; i < a.nodes; ++i)
      for (int k = a.offset[i]; k < a.offset[i + 1]; ++k) rows.push_back(i), cols.push_back(a.index[k]);
    const int64_t nnz = static_cast<int64_t>(rows.size());
    torch::Tensor index = torch::stack({torch::tensor(rows, torch::kInt64), torch::tensor(cols, torch::kInt64)});
    torch::Tensor value = torch::from_blob(const_cast<float*>(a.value.data()), {nnz}, torch::kFloat32).clone();
    sparse = torch::sparse_coo_tensor(index, value, {nodes, nodes}).coalesce();
    if (nodes <= 256) dense = sparse.to_dense();
  }
  // t: [B, n, h] -> A_hat applied over the node dimension.
  torch::Tensor aggregate(const torch::Tensor& t) const {
    if (dense.defined()) return torch::matmul(dense, t);
    const int64_t b = t.size(0), h = t.size(2);
    torch::Tensor flat = t.permute({1, 0, 2}).reshape({nodes, b * h});
    return torch::mm(sparse, flat).view({nodes, b, h}).permute({1, 0, 2});
  }
};

struct GcnNetImpl : torch::nn::Module {
  GnnArchitecture arch;
  std::vector<torch::nn::Linear> gcn;
  std::vector<torch::Tensor> gcn_bias;
  std::vector<torch::nn::Linear> mlp;

  explicit GcnNetImpl(const GnnArchitecture& a) : arch(a) {
    int in = a.node_channels;
    for (size_t i = 0; i < a.gcn_widths.size(); ++i) {
      gcn.push_back(register_module("gcn" + std::to_string(i),
                                    torch::nn::Linear(torch::nn::LinearOptions(in, a.gcn_widths[i]).bias(false))));
      gcn_bias.push_back(register_parameter("gcn_bias" + std::to_string(i), torch::zeros({a.gcn_widths[i]})));
      in = a.gcn_widths[i];
    }
    in = a.readout_width();
    std::vector<int> widths = a.mlp_widths;
    widths.push_back(a.outputs);
    for (size_t i = 0; i < widths.size(); ++i) {
      mlp.push_back(register_module("mlp" + std::to_string(i), torch::nn::Linear(in, widths[i])));
      in = widths[i];
    }
  }

  torch::Tensor forward(torch::Tensor x, const torch::Tensor& global, const TorchAdjacency& adj) {
    for (size_t i = 0; i < gcn.size(); ++i) x = torch::relu(adj.aggregate(gcn[i]->forward(x)) + gcn_bias[i]);
    torch::Tensor z = torch::cat({x.reshape({x.size(0), -1}), global}, 1);
    for (size_t i = 0; i < mlp.size(); ++i) {
      z = mlp[i]->forward(z);
      if (i + 1 < mlp.size()) z = torch::relu(z);
    }
    return z;
  }

  GnnNetwork export_weights() const {
    GnnNetwork net(arch);
    auto copy = [](const torch::Tensor& t, std::vector<float>& out) {
      const torch::Tensor c = t.detach().contiguous();
      out.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    };
    for (size_t i = 0; i < gcn.size(); ++i) {
      copy(gcn[i]->weight, net.gcn_layers()[i].weight);
      copy(gcn_bias[i], net.gcn_layers()[i].bias);
    }
    for (size_t i = 0; i < mlp.size(); ++i) {
      copy(mlp[i]->weight, net.mlp_layers()[i].weight);
      copy(mlp[i]->bias, net.mlp_layers()[i].bias);
    }
    return net;
  }

  void import_weights(const GnnNetwork& net) {
    torch::NoGradGuard no_grad;
    auto set = [](torch::Tensor& t, const std::vector<float>& v) {
      t.copy_(torch::from_blob(const_cast<float*>(v.data()), t.sizes(), torch::kFloat32));
    };
    for (size_t i = 0; i < gcn.size(); ++i) {
      set(gcn[i]->weight, net.gcn_layers()[i].weight);
      set(gcn_bias[i], net.gcn_layers()[i].bias);
    }
    for (size_t i = 0; i < mlp.size(); ++i) {
      set(mlp[i]->weight, net.mlp_layers()[i].weight);
      set(mlp[i]->bias, net.mlp_layers()[i].bias);
    }
  }
};
TORCH_MODULE(GcnNet);

struct Split {
  torch::Tensor train, validation;  // sample indices
};

// By labelled state, so the agents of one state never sit on both sides.
Split split_by_state(const SampleSet& set, double share, uint64_t seed) {
  std::vector<int64_t> train, validation;
  for (int64_t i = 0; i < set.count(); ++i) {
    (held_out_for_validation(seed, set.state[i], share) ? validation : train).push_back(i);
  }
  if (validation.empty()) validation = train;  // tiny sets: measure on what was seen
  return {torch::tensor(train, torch::kInt64), torch::tensor(validation, torch::kInt64)};
}

TrainedNetwork train_network(const std::string& name, const SampleSet& set, const GnnArchitecture& arch, double lr,
                            const GnnTrainOptions& o, const TorchAdjacency& adj, std::vector<EpochStats>& curve,
                            const std::function<void(const EpochStats&)>& progress) {
  using Clock = std::chrono::steady_clock;
  const bool is_move = name == "move";
  torch::manual_seed(o.seed + (is_move ? 1 : 0));
  GcnNet model(arch);
  TrainedNetwork result;
  if (set.count() == 0) {  // nothing to learn from (no state where a board was possible): always board
    result.net = model->export_weights();
    std::fill(result.net.mlp_layers().back().bias.begin(), result.net.mlp_layers().back().bias.end(), 1.0f);
    return result;
  }
  const int64_t n = set.count(), nodes = set.shape.nodes, c = set.shape.node_channels(), g = set.shape.global();
  const torch::Tensor x = torch::from_blob(const_cast<float*>(set.node.data()), {n, nodes, c}, torch::kFloat32);
  const torch::Tensor gl = torch::from_blob(const_cast<float*>(set.global.data()), {n, g}, torch::kFloat32);
  const torch::Tensor y = torch::from_blob(const_cast<int32_t*>(set.label.data()), {n}, torch::kInt32).to(torch::kInt64);
  torch::Tensor illegal;
  if (is_move)
    illegal = torch::from_blob(const_cast<uint8_t*>(set.legal.data()), {n, nodes}, torch::kUInt8).eq(0);
  const Split split = split_by_state(set, o.validation, o.seed);
  result.train = split.train.size(0);
  result.validation = split.validation.size(0);

  torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(lr).weight_decay(o.weight_decay));
  // Loss (sum) and correct predictions of a batch.
  auto evaluate = [&](const torch::Tensor& idx, torch::Tensor* loss_out) {
    torch::Tensor logits = model->forward(x.index_select(0, idx), gl.index_select(0, idx), adj);
    const torch::Tensor target = y.index_select(0, idx);
    torch::Tensor loss, correct;
    if (is_move) {
      logits = logits.masked_fill(illegal.index_select(0, idx), -1e9);
      loss = torch::nn::functional::cross_entropy(logits, target,
                                                  torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kSum));
      correct = logits.argmax(1).eq(target).sum();
    } else {
      logits = logits.squeeze(1);
      loss = torch::nn::functional::binary_cross_entropy_with_logits(
          logits, target.to(torch::kFloat32),
          torch::nn::functional::BinaryCrossEntropyWithLogitsFuncOptions().reduction(torch::kSum));
      correct = logits.gt(0).to(torch::kInt64).eq(target).sum();
    }
    *loss_out = loss;
    return correct.item<int64_t>();
  };
  const auto start = Clock::now();
  double best_loss = std::numeric_limits<double>::infinity();
  const int64_t ntrain = split.train.size(0), nval = split.validation.size(0);
  for (int epoch = 1; epoch <= o.epochs; ++epoch) {
    model->train();
    const torch::Tensor order = split.train.index_select(0, torch::randperm(ntrain, torch::kInt64));
    double train_loss = 0;
    int64_t train_correct = 0;
    for (int64_t b = 0; b < ntrain; b += o.batch) {
      const torch::Tensor idx = order.slice(0, b, std::min(ntrain, b + o.batch));
      torch::Tensor loss;
      train_correct += evaluate(idx, &loss);
      adam.zero_grad();
      (loss / idx.size(0)).backward();
      adam.step();
      train_loss += loss.item<double>();
    }
    model->eval();
    double val_loss = 0;
    int64_t val_correct = 0;
    {
      torch::NoGradGuard no_grad;
      for (int64_t b = 0; b < nval; b += 1024) {
        torch::Tensor loss;
        val_correct += evaluate(split.validation.slice(0, b, std::min(nval, b + 1024)), &loss);
        val_loss += loss.item<double>();
      }
    }
    EpochStats e;
    e.network = name;
    e.epoch = epoch;
    e.train_loss = train_loss / ntrain;
    e.train_accuracy = static_cast<double>(train_correct) / ntrain;
    e.validation_loss = val_loss / nval;
    e.validation_accuracy = static_cast<double>(val_correct) / nval;
    e.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    curve.push_back(e);
    if (progress) progress(e);
    if (e.validation_loss < best_loss) {
      best_loss = e.validation_loss;
      result.net = model->export_weights();
      result.accuracy = e.validation_accuracy;
    }
  }
  if (o.epochs <= 0) result.net = model->export_weights();
  return result;
}

GnnArchitecture architecture(const FeatureShape& s, const std::vector<int>& gcn, const std::vector<int>& mlp, int outputs) {
  GnnArchitecture a;
  a.nodes = s.nodes;
  a.node_channels = s.node_channels();
  a.global = s.global();
  a.outputs = outputs;
  a.gcn_widths = gcn;
  a.mlp_widths = mlp;
  return a;
}

}  // namespace

bool held_out_for_validation(uint64_t seed, int64_t state, double share) {
  uint64_t x = mix_seed(seed, static_cast<uint64_t>(state), 0x76616cull);
  return splitmix64(x) % 1000000 < static_cast<uint64_t>(share * 1e6);
}

GnnTrainResult train_gnn(const GnnSamples& samples, const GcnAdjacency& adjacency, const GnnTrainOptions& o,
                         const std::function<void(const EpochStats&)>& progress) {
  if (o.threads > 0) init_torch_runtime(o.threads);
  const TorchAdjacency adj(adjacency);
  const FeatureShape& s = samples.move.shape;
  GnnTrainResult r;
  r.pickup = train_network("pickup", samples.pickup, architecture(s, o.pickup_gcn, o.pickup_mlp, 1), o.pickup_lr, o, adj,
                           r.curve, progress);
  r.move = train_network("move", samples.move, architecture(s, o.move_gcn, o.move_mlp, s.nodes), o.move_lr, o, adj, r.curve,
                         progress);
  return r;
}

GnnModel untrained_gnn_model(const StreetGraph& graph, int agents) {
  GnnSamples none;
  none.pickup.shape = none.move.shape = FeatureShape{graph.num_nodes(), agents};
  GnnTrainOptions o;
  o.epochs = 0;
  GnnTrainResult r = train_gnn(none, gcn_adjacency(graph), o);
  GnnModel m;
  m.info.map_name = map_name(graph);
  m.info.map_hash = map_hash(graph);
  m.info.nodes = graph.num_nodes();
  m.info.agents = agents;
  m.info.feature_layout = kFeatureLayoutVersion;
  m.pickup = std::move(r.pickup.net);
  m.move = std::move(r.move.net);
  m.pickup.prepare();
  m.move.prepare();
  return m;
}

std::vector<float> torch_forward(const GnnNetwork& net, const GcnAdjacency& adjacency, const float* node,
                                 const float* global, int batch) {
  const GnnArchitecture& a = net.architecture();
  GcnNet model(a);
  model->import_weights(net);
  torch::NoGradGuard no_grad;
  const TorchAdjacency adj(adjacency);
  const torch::Tensor x = torch::from_blob(const_cast<float*>(node), {batch, a.nodes, a.node_channels}, torch::kFloat32);
  const torch::Tensor g = torch::from_blob(const_cast<float*>(global), {batch, a.global}, torch::kFloat32);
  const torch::Tensor out = model->forward(x, g, adj).contiguous();
  return std::vector<float>(out.data_ptr<float>(), out.data_ptr<float>() + out.numel());
}

}  // namespace fleetplay
