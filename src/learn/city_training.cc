#include "learn/city_training.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <limits>

#include "learn/torch_runtime.h"
#include "util/rng.h"

namespace fleetplay {
namespace {

// A batch of samples as tensors: their ego networks concatenated.
struct CityBatch {
  torch::Tensor x, src, dst, inv_degree, self_row, candidate_row, candidate_x, illegal, move_label, pickup_label;
};

CityBatch make_batch(const std::vector<CitySample>& samples, const int64_t* index, int64_t count) {
  int64_t rows = 0, edges = 0, width = 1;
  for (int64_t b = 0; b < count; ++b) {
    const CityInput& in = samples[index[b]].input;
    rows += in.nodes;
    edges += static_cast<int64_t>(in.nb.size());
    width = std::max<int64_t>(width, in.candidates());
  }
  std::vector<float> x(static_cast<size_t>(rows) * kCityChannels), inv(rows), cx(static_cast<size_t>(count * width) * kCityCandidateChannels, 0.0f);
  std::vector<int64_t> src(edges), dst(edges), self(count), cand(count * width), move(count), pick(count);
  std::vector<uint8_t> illegal(count * width, 1);
  int64_t row = 0, edge = 0;
  for (int64_t b = 0; b < count; ++b) {
    const CitySample& s = samples[index[b]];
    const CityInput& in = s.input;
    std::copy(in.x.begin(), in.x.end(), x.begin() + row * kCityChannels);
    for (int v = 0; v < in.nodes; ++v) {
      const int deg = in.nb_offset[v + 1] - in.nb_offset[v];
      inv[row + v] = deg > 0 ? 1.0f / static_cast<float>(deg) : 0.0f;
      for (int e = in.nb_offset[v]; e < in.nb_offset[v + 1]; ++e, ++edge) {
        src[edge] = row + in.nb[e];
        dst[edge] = row + v;
      }
    }
    self[b] = row;
    for (int64_t c = 0; c < width; ++c) {
      const bool real = c < in.candidates();
      cand[b * width + c] = row + (real ? in.candidate[c] : 0);
      illegal[b * width + c] = real ? 0 : 1;
      if (real)
        for (int k = 0; k < kCityCandidateChannels; ++k)
          cx[(b * width + c) * kCityCandidateChannels + k] = in.candidate_x[c * kCityCandidateChannels + k];
    }
    move[b] = s.move_label;
    pick[b] = s.pickup_label;
    row += in.nodes;
  }
  auto f = [](std::vector<float>& v, std::vector<int64_t> shape) {
    return torch::from_blob(v.data(), shape, torch::kFloat32).clone();
  };
  auto i = [](std::vector<int64_t>& v, std::vector<int64_t> shape) {
    return torch::from_blob(v.data(), shape, torch::kInt64).clone();
  };
  CityBatch t;
  t.x = f(x, {rows, kCityChannels});
  t.src = i(src, {edges});
  t.dst = i(dst, {edges});
  t.inv_degree = f(inv, {rows, 1});
  t.self_row = i(self, {count});
  t.candidate_row = i(cand, {count, width});
  t.candidate_x = f(cx, {count, width, kCityCandidateChannels});
  t.illegal = torch::from_blob(illegal.data(), {count, width}, torch::kUInt8).clone().to(torch::kBool);
  t.move_label = i(move, {count});
  t.pickup_label = i(pick, {count});
  return t;
}

struct CityNetImpl : torch::nn::Module {
  CityArchitecture arch;
  torch::nn::Linear encoder{nullptr}, move1{nullptr}, move2{nullptr}, pickup1{nullptr}, pickup2{nullptr};
  std::vector<torch::nn::Linear> self, neighbours;

  explicit CityNetImpl(const CityArchitecture& a) : arch(a) {
    encoder = register_module("encoder", torch::nn::Linear(a.channels, a.hidden));
    for (int k = 0; k < a.layers; ++k) {
      self.push_back(register_module("self" + std::to_string(k), torch::nn::Linear(a.hidden, a.hidden)));
      neighbours.push_back(register_module("neighbours" + std::to_string(k),
                                           torch::nn::Linear(torch::nn::LinearOptions(a.hidden, a.hidden).bias(false))));
    }
    move1 = register_module("move1", torch::nn::Linear(a.move_input(), a.head));
    move2 = register_module("move2", torch::nn::Linear(a.head, 1));
    pickup1 = register_module("pickup1", torch::nn::Linear(a.pickup_input(), a.head));
    pickup2 = register_module("pickup2", torch::nn::Linear(a.head, 1));
  }

  // Move scores [B, K] (illegal ones -1e9) and pickup logits [B].
  std::pair<torch::Tensor, torch::Tensor> forward(const CityBatch& b) {
    torch::Tensor h = torch::relu(encoder->forward(b.x));
    for (int k = 0; k < arch.layers; ++k) {
      const torch::Tensor agg = torch::zeros_like(h).index_add(0, b.dst, h.index_select(0, b.src)) * b.inv_degree;
      h = h + torch::relu(self[k]->forward(h) + neighbours[k]->forward(agg));
    }
    const int64_t B = b.self_row.size(0), K = b.candidate_row.size(1), H = arch.hidden, C = arch.channels;
    const torch::Tensor hs = h.index_select(0, b.self_row), xs = b.x.index_select(0, b.self_row);
    const torch::Tensor flat = b.candidate_row.reshape({-1});
    const torch::Tensor hc = h.index_select(0, flat).view({B, K, H}), xc = b.x.index_select(0, flat).view({B, K, C});
    const torch::Tensor z = torch::cat({hc, hs.unsqueeze(1).expand({B, K, H}), xc - xs.unsqueeze(1), b.candidate_x}, 2);
    torch::Tensor scores = move2->forward(torch::relu(move1->forward(z))).squeeze(2).masked_fill(b.illegal, -1e9);
    torch::Tensor pickup = pickup2->forward(torch::relu(pickup1->forward(torch::cat({hs, xs}, 1)))).squeeze(1);
    return {scores, pickup};
  }

  std::vector<torch::nn::Linear> in_order() const {
    std::vector<torch::nn::Linear> l{encoder};
    for (int k = 0; k < arch.layers; ++k) l.push_back(self[k]), l.push_back(neighbours[k]);
    for (const auto& x : {move1, move2, pickup1, pickup2}) l.push_back(x);
    return l;
  }

  CityNetwork export_weights() const {
    CityNetwork net(arch);
    const auto layers = in_order();
    for (size_t i = 0; i < layers.size(); ++i) {
      const torch::Tensor w = layers[i]->weight.detach().contiguous();
      net.layers()[i].weight.assign(w.data_ptr<float>(), w.data_ptr<float>() + w.numel());
      if (layers[i]->options.bias()) {
        const torch::Tensor bias = layers[i]->bias.detach().contiguous();
        net.layers()[i].bias.assign(bias.data_ptr<float>(), bias.data_ptr<float>() + bias.numel());
      }
    }
    return net;
  }

  void import_weights(const CityNetwork& net) {
    torch::NoGradGuard no_grad;
    const auto layers = in_order();
    for (size_t i = 0; i < layers.size(); ++i) {
      const DenseLayer& d = net.layers()[i];
      layers[i]->weight.copy_(torch::from_blob(const_cast<float*>(d.weight.data()), layers[i]->weight.sizes(), torch::kFloat32));
      if (layers[i]->options.bias())
        layers[i]->bias.copy_(torch::from_blob(const_cast<float*>(d.bias.data()), layers[i]->bias.sizes(), torch::kFloat32));
    }
  }
};
TORCH_MODULE(CityNet);

struct Losses {
  torch::Tensor loss;  // sum over the batch's labels
  int64_t move_labels = 0, move_correct = 0, pickup_labels = 0, pickup_correct = 0;
};

Losses losses(CityNet& model, const CityBatch& b) {
  auto [scores, pickup] = model->forward(b);
  Losses l;
  const torch::Tensor has_move = b.move_label.ge(0), has_pickup = b.pickup_label.ge(0);
  l.loss = torch::zeros({});
  l.move_labels = has_move.sum().item<int64_t>();
  l.pickup_labels = has_pickup.sum().item<int64_t>();
  if (l.move_labels > 0) {
    const torch::Tensor rows = has_move.nonzero().squeeze(1);
    const torch::Tensor s = scores.index_select(0, rows), y = b.move_label.index_select(0, rows);
    l.loss = l.loss + torch::nn::functional::cross_entropy(s, y, torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kSum));
    l.move_correct = s.argmax(1).eq(y).sum().item<int64_t>();
  }
  if (l.pickup_labels > 0) {
    const torch::Tensor rows = has_pickup.nonzero().squeeze(1);
    const torch::Tensor p = pickup.index_select(0, rows), y = b.pickup_label.index_select(0, rows);
    l.loss = l.loss + torch::nn::functional::binary_cross_entropy_with_logits(
                          p, y.to(torch::kFloat32),
                          torch::nn::functional::BinaryCrossEntropyWithLogitsFuncOptions().reduction(torch::kSum));
    l.pickup_correct = p.gt(0).to(torch::kInt64).eq(y).sum().item<int64_t>();
  }
  return l;
}

}  // namespace

CityTrainResult train_city(const std::vector<CitySample>& samples, const CityTrainOptions& o,
                           const std::function<void(const EpochStats&)>& progress) {
  using Clock = std::chrono::steady_clock;
  if (o.threads > 0) init_torch_runtime(o.threads);
  torch::manual_seed(o.seed);
  CityNet model(o.arch);
  if (o.start) model->import_weights(*o.start);
  CityTrainResult result;
  result.net = model->export_weights();
  // The split by labelled state, so the agents of one state never sit on both sides.
  std::vector<int64_t> train, validation;
  for (int64_t i = 0; i < static_cast<int64_t>(samples.size()); ++i) {
    (held_out_for_validation(o.seed, samples[i].state, o.validation) ? validation : train).push_back(i);
  }
  if (validation.empty()) validation = train;
  result.train = static_cast<int64_t>(train.size());
  result.validation = static_cast<int64_t>(validation.size());
  if (train.empty()) return result;

  torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(o.lr).weight_decay(o.weight_decay));
  Rng shuffle(mix_seed(o.seed, 0x73687566ull, 0));
  const auto start = Clock::now();
  double best = std::numeric_limits<double>::infinity();
  for (int epoch = 1; epoch <= o.epochs; ++epoch) {
    model->train();
    for (size_t i = train.size(); i > 1; --i) std::swap(train[i - 1], train[shuffle.below(static_cast<uint32_t>(i))]);
    double train_loss = 0;
    int64_t labels = 0, train_moves = 0, train_moves_correct = 0;
    for (size_t b = 0; b < train.size(); b += o.batch) {
      const int64_t count = std::min<int64_t>(o.batch, static_cast<int64_t>(train.size() - b));
      Losses l = losses(model, make_batch(samples, train.data() + b, count));
      const int64_t n = l.move_labels + l.pickup_labels;
      if (n == 0) continue;
      adam.zero_grad();
      (l.loss / static_cast<double>(n)).backward();
      adam.step();
      train_loss += l.loss.item<double>();
      labels += n;
      train_moves += l.move_labels, train_moves_correct += l.move_correct;
    }
    model->eval();
    double val_loss = 0;
    int64_t val_labels = 0, move_labels = 0, move_correct = 0, pickup_labels = 0, pickup_correct = 0;
    {
      torch::NoGradGuard no_grad;
      for (size_t b = 0; b < validation.size(); b += 1024) {
        const int64_t count = std::min<int64_t>(1024, static_cast<int64_t>(validation.size() - b));
        const Losses l = losses(model, make_batch(samples, validation.data() + b, count));
        val_loss += l.loss.item<double>();
        val_labels += l.move_labels + l.pickup_labels;
        move_labels += l.move_labels, move_correct += l.move_correct;
        pickup_labels += l.pickup_labels, pickup_correct += l.pickup_correct;
      }
    }
    EpochStats e;
    e.network = "city";
    e.epoch = epoch;
    e.train_loss = labels ? train_loss / labels : 0;
    e.train_accuracy = train_moves ? static_cast<double>(train_moves_correct) / train_moves : 0;
    e.validation_loss = val_labels ? val_loss / val_labels : 0;
    e.validation_accuracy = move_labels ? static_cast<double>(move_correct) / move_labels : 0;
    e.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    result.curve.push_back(e);
    if (progress) progress(e);
    if (e.validation_loss < best) {
      best = e.validation_loss;
      result.net = model->export_weights();
      result.move_accuracy = e.validation_accuracy;
      result.pickup_accuracy = pickup_labels ? static_cast<double>(pickup_correct) / pickup_labels : 0;
    }
  }
  return result;
}

GnnModel untrained_city_model(const StreetGraph& graph, const CityArchitecture& arch) {
  torch::manual_seed(1);
  GnnModel m;
  m.info.family = "city";
  m.info.map_name = map_name(graph);
  m.info.map_hash = map_hash(graph);
  m.info.trained_on = m.info.map_name + ":" + m.info.map_hash;
  m.info.nodes = graph.num_nodes();
  m.info.agents = 1;
  m.info.feature_layout = kCityFeatureLayoutVersion;
  m.city = CityNet(arch)->export_weights();
  return m;
}

std::vector<std::vector<float>> torch_city_forward(const CityNetwork& net, const std::vector<CitySample>& samples) {
  CityNet model(net.architecture());
  model->import_weights(net);
  torch::NoGradGuard no_grad;
  std::vector<int64_t> all(samples.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int64_t>(i);
  const CityBatch b = make_batch(samples, all.data(), static_cast<int64_t>(all.size()));
  auto [scores, pickup] = model->forward(b);
  std::vector<std::vector<float>> out;
  for (size_t i = 0; i < samples.size(); ++i) {
    std::vector<float> row;
    for (int c = 0; c < samples[i].input.candidates(); ++c) row.push_back(scores[i][c].item<float>());
    row.push_back(pickup[i].item<float>());
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace fleetplay
