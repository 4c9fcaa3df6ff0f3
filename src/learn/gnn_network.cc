#include "learn/gnn_network.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <Eigen/Core>

#include "graph/street_graph.h"
#include "util/input_error.h"

namespace fleetplay {

GcnAdjacency gcn_adjacency(const StreetGraph& g) {
  const int n = g.num_nodes();
  std::vector<std::vector<int32_t>> links(n);
  for (int i = 0; i < n; ++i) {
    links[i].push_back(i);  // self loop
    for (const int32_t* j = g.neighbours_begin(i); j != g.neighbours_end(i); ++j) {
      links[i].push_back(*j);
      links[*j].push_back(i);
    }
  }
  GcnAdjacency a;
  a.nodes = n;
  a.offset.assign(1, 0);
  std::vector<float> degree(n);
  for (int i = 0; i < n; ++i) {
    std::sort(links[i].begin(), links[i].end());
    links[i].erase(std::unique(links[i].begin(), links[i].end()), links[i].end());
    degree[i] = static_cast<float>(links[i].size());
  }
  for (int i = 0; i < n; ++i) {
    for (int32_t j : links[i]) {
      a.index.push_back(j);
      a.value.push_back(1.0f / std::sqrt(degree[i] * degree[j]));
    }
    a.offset.push_back(static_cast<int32_t>(a.index.size()));
  }
  return a;
}

std::string GnnArchitecture::describe() const {
  std::ostringstream s;
  s << gcn_widths.size() << " GCN (";
  for (size_t i = 0; i < gcn_widths.size(); ++i) s << (i ? "," : "") << gcn_widths[i];
  s << ") + " << mlp_widths.size() + 1 << " linear (";
  for (size_t i = 0; i < mlp_widths.size(); ++i) s << (i ? "," : "") << mlp_widths[i];
  s << " -> " << outputs << ")";
  return s.str();
}

namespace {

DenseLayer zero_layer(int in, int out) {
  DenseLayer l;
  l.in = in;
  l.out = out;
  l.weight.assign(static_cast<size_t>(in) * out, 0.0f);
  l.bias.assign(out, 0.0f);
  return l;
}

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstMap = Eigen::Map<const Matrix>;
using RowVec = Eigen::Matrix<float, 1, Eigen::Dynamic>;

}  // namespace

GnnNetwork::GnnNetwork(const GnnArchitecture& arch) : arch_(arch) {
  if (arch.nodes <= 0 || arch.node_channels <= 0 || arch.outputs <= 0 || arch.global < 0 || arch.gcn_widths.empty())
    throw std::invalid_argument("GNN architecture without nodes, channels, outputs or graph convolutions");
  // The sizes in 64 bits before anything is allocated: a damaged file's header must not ask
  // for gigabytes, nor overflow the readout's int width (found by fuzz_gnn_network).
  constexpr int64_t kMaxWeights = int64_t{1} << 27;  // 512 MiB of float32; the paper's networks are ~1e6
  int64_t weights = 0;
  auto count_layer = [&](int64_t in, int64_t out) {
    out = std::max<int64_t>(out, 0);  // a width <= 0 is refused below, by name
    if (in > kMaxWeights || out > kMaxWeights || in * out + out > kMaxWeights - weights)
      throw std::invalid_argument("GNN architecture of more weights than this program makes (" + std::to_string(kMaxWeights) +
                                  "): " + arch.describe());
    weights += in * out + out;
    return out;
  };
  int64_t width = arch.node_channels;
  for (int w : arch.gcn_widths) width = count_layer(width, w);
  width = static_cast<int64_t>(arch.nodes) * std::max(arch.gcn_widths.back(), 0) + arch.global;
  for (int w : arch.mlp_widths) width = count_layer(width, w);
  count_layer(width, arch.outputs);
  int in = arch.node_channels;
  for (int w : arch.gcn_widths) {
    if (w <= 0) throw std::invalid_argument("GNN layer of width " + std::to_string(w));
    gcn_.push_back(zero_layer(in, w));
    in = w;
  }
  in = arch.readout_width();
  for (int w : arch.mlp_widths) {
    if (w <= 0) throw std::invalid_argument("GNN layer of width " + std::to_string(w));
    mlp_.push_back(zero_layer(in, w));
    in = w;
  }
  mlp_.push_back(zero_layer(in, arch.outputs));
}

void GnnNetwork::prepare() {
  const DenseLayer& l = mlp_.front();
  readout_by_input_.resize(static_cast<size_t>(l.in) * l.out);
  for (int o = 0; o < l.out; ++o)
    for (int k = 0; k < l.in; ++k)
      readout_by_input_[static_cast<size_t>(k) * l.out + o] = l.weight[static_cast<size_t>(o) * l.in + k];
}

int64_t GnnNetwork::parameter_count() const {
  int64_t k = 0;
  for (const auto* layers : {&gcn_, &mlp_})
    for (const DenseLayer& l : *layers) k += static_cast<int64_t>(l.weight.size() + l.bias.size());
  return k;
}

namespace {

// dst = relu(bias + sum_k a_ik t_k) for every node i of one sample: the sparse aggregation
// of a graph convolution, over rows of `width` floats. `nonzero` (or null) marks the rows of
// t that are not zero (layer 0, whose input is mostly empty nodes); the others are not read.
// kWidth > 0 fixes the width at compile time (the common widths): Eigen keeps the row in
// vector registers (GCC left the plain loop scalar).
template <int kWidth>
void aggregate_rows(const GcnAdjacency& a, const float* t, const uint8_t* nonzero, const float* bias, int runtime_width,
                    float* dst) {
  using Row = Eigen::Array<float, 1, (kWidth > 0 ? kWidth : Eigen::Dynamic)>;
  const int width = kWidth > 0 ? kWidth : runtime_width;
  const int32_t* offset = a.offset.data();
  const int32_t* index = a.index.data();
  const float* value = a.value.data();
  const Eigen::Map<const Row> b(bias, width);
  Row sum(width);  // a local (registers for a fixed width), stored once per node
  for (int i = 0; i < a.nodes; ++i, dst += width) {
    sum = b;
    for (int k = offset[i]; k < offset[i + 1]; ++k) {
      const int j = index[k];
      if (nonzero && !nonzero[j]) continue;
      sum += value[k] * Eigen::Map<const Row>(t + static_cast<size_t>(j) * width, width);
    }
    Eigen::Map<Row>(dst, width) = sum.max(0.0f);
  }
}

void aggregate(const GcnAdjacency& a, const float* t, const uint8_t* nonzero, const float* bias, int width, float* dst) {
  switch (width) {
    case 4: return aggregate_rows<4>(a, t, nonzero, bias, width, dst);
    case 8: return aggregate_rows<8>(a, t, nonzero, bias, width, dst);
    case 16: return aggregate_rows<16>(a, t, nonzero, bias, width, dst);
    case 32: return aggregate_rows<32>(a, t, nonzero, bias, width, dst);
    case 64: return aggregate_rows<64>(a, t, nonzero, bias, width, dst);
    default: return aggregate_rows<0>(a, t, nonzero, bias, width, dst);
  }
}

// y = relu?(z V^T + bias) for the readout layer, V kept by input (`by_input`, in x out): each
// row of z adds only its nonzero inputs' rows of weights. kOut > 0 fixes the output width
// at compile time (the accumulator stays in vector registers).
template <int kOut>
void sparse_readout_rows(const float* z, int batch, int in, int runtime_out, const float* by_input, const float* bias,
                         bool relu, float* y, int32_t* nonzero) {
  using Row = Eigen::Array<float, 1, (kOut > 0 ? kOut : Eigen::Dynamic)>;
  const int out = kOut > 0 ? kOut : runtime_out;
  const Eigen::Map<const Row> b(bias, out);
  Row sum(out);
  for (int r = 0; r < batch; ++r) {
    const float* zr = z + static_cast<size_t>(r) * in;
    // The nonzero inputs first, without a branch (which ones are zero is unpredictable:
    // a branch per input mispredicted often enough to cost as much as the sums).
    int count = 0;
    for (int k = 0; k < in; ++k) {
      nonzero[count] = k;
      count += zr[k] != 0.0f;
    }
    sum = b;
    for (int i = 0; i < count; ++i) {
      const int k = nonzero[i];
      sum += zr[k] * Eigen::Map<const Row>(by_input + static_cast<size_t>(k) * out, out);
    }
    Eigen::Map<Row> dst(y + static_cast<size_t>(r) * out, out);
    if (relu)
      dst = sum.max(0.0f);
    else
      dst = sum;
  }
}

// `nonzero`: room for l.in indices.
void sparse_readout(const float* z, int batch, const DenseLayer& l, const float* by_input, bool relu, float* y,
                    int32_t* nonzero) {
  switch (l.out) {
    case 32: return sparse_readout_rows<32>(z, batch, l.in, l.out, by_input, l.bias.data(), relu, y, nonzero);
    case 64: return sparse_readout_rows<64>(z, batch, l.in, l.out, by_input, l.bias.data(), relu, y, nonzero);
    case 128: return sparse_readout_rows<128>(z, batch, l.in, l.out, by_input, l.bias.data(), relu, y, nonzero);
    default: return sparse_readout_rows<0>(z, batch, l.in, l.out, by_input, l.bias.data(), relu, y, nonzero);
  }
}

}  // namespace

void GnnNetwork::forward(const GcnAdjacency& a, const float* node, const float* global, int batch, float* out,
                         Workspace& ws) const {
  const int n = arch_.nodes, c = arch_.node_channels, last = arch_.gcn_widths.back();
  const int readout = arch_.readout_width();
  int widest = c;
  for (int w : arch_.gcn_widths) widest = std::max(widest, w);
  int widest_mlp = arch_.outputs;
  for (int w : arch_.mlp_widths) widest_mlp = std::max(widest_mlp, w);
  // Sizes only grow: no allocation once warm.
  auto reserve = [](std::vector<float>& v, size_t size) {
    if (v.size() < size) v.resize(size);
  };
  const size_t rows = static_cast<size_t>(batch) * n;  // every sample's nodes, stacked
  reserve(ws.h, rows * widest);
  reserve(ws.t, std::max(rows * widest, static_cast<size_t>(batch) * widest_mlp));
  reserve(ws.z, static_cast<size_t>(batch) * readout);
  reserve(ws.y, std::max(static_cast<size_t>(batch) * widest_mlp, static_cast<size_t>(c) * gcn_.front().out));
  if (ws.nonzero.size() < static_cast<size_t>(n)) ws.nonzero.resize(n);
  Eigen::Map<Matrix> z(ws.z.data(), batch, readout);
  for (size_t li = 0; li < gcn_.size(); ++li) {
    const DenseLayer& l = gcn_[li];
    const bool into_readout = li + 1 == gcn_.size();
    // t = H W^T. Layer 0 reads the features, a few nonzero entries per sample (agents,
    // requests): only those are multiplied (W^T's rows gathered once per call), and only
    // the nonzero rows of t are aggregated. Later layers: one product for all samples.
    if (li == 0) {
      float* wt = ws.y.data();  // c x out
      for (int k = 0; k < c; ++k)
        for (int o = 0; o < l.out; ++o) wt[k * l.out + o] = l.weight[static_cast<size_t>(o) * c + k];
      for (int b = 0; b < batch; ++b) {
        const float* x = node + static_cast<size_t>(b) * n * c;
        float* t = ws.t.data() + static_cast<size_t>(b) * n * l.out;
        for (int i = 0; i < n; ++i) {
          float* __restrict ti = t + static_cast<size_t>(i) * l.out;
          ws.nonzero[i] = 0;
          for (int k = 0; k < c; ++k) {
            const float v = x[static_cast<size_t>(i) * c + k];
            if (v == 0.0f) continue;
            const float* __restrict wk = wt + static_cast<size_t>(k) * l.out;
            if (!ws.nonzero[i]) {
              for (int o = 0; o < l.out; ++o) ti[o] = v * wk[o];
              ws.nonzero[i] = 1;
            } else {
              for (int o = 0; o < l.out; ++o) ti[o] += v * wk[o];
            }
          }
        }
        float* dst = into_readout ? ws.z.data() + static_cast<size_t>(b) * readout : ws.h.data() + static_cast<size_t>(b) * n * l.out;
        aggregate(a, t, ws.nonzero.data(), l.bias.data(), l.out, dst);
      }
    } else {
      ConstMap w(l.weight.data(), l.out, l.in);
      Eigen::Map<Matrix>(ws.t.data(), static_cast<Eigen::Index>(rows), l.out).noalias() =
          ConstMap(ws.h.data(), static_cast<Eigen::Index>(rows), l.in) * w.transpose();
      for (int b = 0; b < batch; ++b) {
        const float* t = ws.t.data() + static_cast<size_t>(b) * n * l.out;
        float* dst = into_readout ? ws.z.data() + static_cast<size_t>(b) * readout : ws.h.data() + static_cast<size_t>(b) * n * l.out;
        aggregate(a, t, nullptr, l.bias.data(), l.out, dst);
      }
    }
  }
  for (int b = 0; b < batch; ++b)
    for (int k = 0; k < arch_.global; ++k)
      z(b, static_cast<Eigen::Index>(n) * last + k) = global[static_cast<size_t>(b) * arch_.global + k];
  const float* in = ws.z.data();
  for (size_t li = 0; li < mlp_.size(); ++li) {
    const DenseLayer& l = mlp_[li];
    if (li == 0 && prepared()) {
      if (ws.nonzero_inputs.size() < static_cast<size_t>(l.in)) ws.nonzero_inputs.resize(l.in);
      sparse_readout(in, batch, l, readout_by_input_.data(), mlp_.size() > 1, ws.y.data(), ws.nonzero_inputs.data());
      in = ws.y.data();
      continue;
    }
    ConstMap w(l.weight.data(), l.out, l.in);
    Eigen::Map<const RowVec> bias(l.bias.data(), l.out);
    float* target = (li % 2 == 0) ? ws.y.data() : ws.t.data();
    Eigen::Map<Matrix> y(target, batch, l.out);
    y.noalias() = ConstMap(in, batch, l.in) * w.transpose();
    y.rowwise() += bias;
    if (li + 1 < mlp_.size()) y = y.cwiseMax(0.0f);
    in = target;
  }
  std::memcpy(out, in, sizeof(float) * static_cast<size_t>(batch) * arch_.outputs);
}

void GnnNetwork::write(std::ostream& out) const {
  out << "fleetplay-gnn-network 1\n";
  out << "nodes " << arch_.nodes << " node_channels " << arch_.node_channels << " global " << arch_.global
      << " outputs " << arch_.outputs << "\n";
  out << "gcn";
  for (int w : arch_.gcn_widths) out << " " << w;
  out << "\nmlp";
  for (int w : arch_.mlp_widths) out << " " << w;
  out << "\nfloats " << parameter_count() << "\n";
  for (const auto* layers : {&gcn_, &mlp_})
    for (const DenseLayer& l : *layers) {
      out.write(reinterpret_cast<const char*>(l.weight.data()), static_cast<std::streamsize>(sizeof(float) * l.weight.size()));
      out.write(reinterpret_cast<const char*>(l.bias.data()), static_cast<std::streamsize>(sizeof(float) * l.bias.size()));
    }
}

namespace {
std::vector<int> read_widths(const std::string& line, const std::string& key, const std::string& where) {
  std::istringstream s(line);
  std::string k;
  s >> k;
  if (k != key) throw InputError(where + ": expected a '" + key + "' line, found '" + line + "'");
  std::vector<int> widths;
  int w;
  while (s >> w) widths.push_back(w);
  return widths;
}
}  // namespace

GnnNetwork GnnNetwork::read(std::istream& in, const std::string& where) {
  static_assert(sizeof(float) == 4, "float32 weights");
  std::string line;
  std::getline(in, line);
  if (line != "fleetplay-gnn-network 1")
    throw InputError(where + ": not a fleetplay GNN network file (version 1), first line '" + line + "'");
  GnnArchitecture arch;
  std::getline(in, line);
  {
    std::istringstream s(line);
    std::string k1, k2, k3, k4;
    if (!(s >> k1 >> arch.nodes >> k2 >> arch.node_channels >> k3 >> arch.global >> k4 >> arch.outputs) ||
        k1 != "nodes" || k2 != "node_channels" || k3 != "global" || k4 != "outputs")
      throw InputError(where + ": line 2: expected 'nodes N node_channels C global G outputs O', found '" + line + "'");
  }
  std::getline(in, line);
  arch.gcn_widths = read_widths(line, "gcn", where + ": line 3");
  std::getline(in, line);
  arch.mlp_widths = read_widths(line, "mlp", where + ": line 4");
  // A file that cannot hold the weights its header asks for is refused before they are
  // allocated (the header could ask for hundreds of MB).
  const std::streampos here = in.tellg();
  if (here >= 0 && in.seekg(0, std::ios::end)) {
    const std::streamoff left = in.tellg() - here;
    in.seekg(here);
    int64_t widths = 0;
    for (int w : arch.gcn_widths) widths += std::max(w, 0);
    for (int w : arch.mlp_widths) widths += std::max(w, 0);
    // Each layer has at least width weights and width biases: a lower bound, in 64 bits.
    if (left < static_cast<std::streamoff>(8 * widths)) throw InputError(where + ": the file is too short for its architecture");
  }
  in.clear();
  GnnNetwork net;
  try {
    net = GnnNetwork(arch);
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ": " + e.what());
  }
  std::getline(in, line);
  if (line != "floats " + std::to_string(net.parameter_count()))
    throw InputError(where + ": line 5: expected 'floats " + std::to_string(net.parameter_count()) +
                     "' for this architecture, found '" + line + "'");
  for (auto* layers : {&net.gcn_, &net.mlp_})
    for (DenseLayer& l : *layers) {
      in.read(reinterpret_cast<char*>(l.weight.data()), static_cast<std::streamsize>(sizeof(float) * l.weight.size()));
      in.read(reinterpret_cast<char*>(l.bias.data()), static_cast<std::streamsize>(sizeof(float) * l.bias.size()));
    }
  if (!in) throw InputError(where + ": the file ends before its " + std::to_string(net.parameter_count()) + " weights");
  for (const auto* layers : {&net.gcn_, &net.mlp_})
    for (const DenseLayer& l : *layers)
      for (const auto* v : {&l.weight, &l.bias})
        for (float f : *v)
          if (!std::isfinite(f)) throw InputError(where + ": a weight is not a finite number");
  net.prepare();
  return net;
}

}  // namespace fleetplay
