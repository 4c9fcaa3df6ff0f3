#include "learn/gnn_network.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <Eigen/Core>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "learn/nonzero_inputs.h"

namespace fleetplay {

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
  static std::atomic<uint64_t> generations{0};
  generation_ = ++generations;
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

// Subnormal floats taken and given as zero for the lifetime of this object (the thread's
// MXCSR flush-to-zero and denormals-are-zero bits, restored after). Weight decay leaves
// many subnormal weights (13% of the committed default-map move network's) and relu'd
// activations make more; on Intel cores every multiply-add with a subnormal operand takes
// a microcode assist, and the forward ran 35x slower there (an Intel Xeon VM, 2026-12-17)
// than on the AMD machine it was tuned on. A value under 1.2e-38 changes no output at float
// precision (the libtorch forward agrees to 1e-5, tested).
class SubnormalsAsZero {
 public:
#if defined(__SSE__)
  SubnormalsAsZero() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero); }
  ~SubnormalsAsZero() { _mm_setcsr(saved_); }

 private:
  static constexpr unsigned kFlushToZero = 0x8000, kDenormalsAreZero = 0x0040;
  unsigned saved_;
#endif
};

// Which nodes an aggregation writes: all, or those `mask` marks, either at their own rows
// (the others left as they are) or one after the other.
struct Targets {
  const uint8_t* mask = nullptr;  // null: every node
  bool packed = false;
  static Targets all() { return {}; }
  static Targets packed_rows(const uint8_t* m) { return {m, true}; }
  static Targets own_rows(const uint8_t* m) { return {m, false}; }
};

// dst = relu(bias + sum_k a_ik t_k) for the target nodes i of one sample: the sparse
// aggregation of a graph convolution, over rows of `width` floats. Row j of t is
// rows.row(j), or none when rows.skip(j) (a zero row: layer 0, whose input is mostly empty
// nodes). kWidth > 0 fixes the width at compile time (the common widths): Eigen keeps the
// row in vector registers (GCC left the plain loop scalar).
template <int kWidth, typename Rows>
void aggregate_rows(const GcnAdjacency& a, const Rows& rows, const float* bias, int runtime_width, float* dst,
                    Targets targets) {
  using Row = Eigen::Array<float, 1, (kWidth > 0 ? kWidth : Eigen::Dynamic)>;
  const int width = kWidth > 0 ? kWidth : runtime_width;
  const int32_t* offset = a.offset.data();
  const int32_t* index = a.index.data();
  const float* value = a.value.data();
  const Eigen::Map<const Row> b(bias, width);
  Row sum(width);  // a local (registers for a fixed width), stored once per node
  for (int i = 0; i < a.nodes; ++i) {
    if (targets.mask && !targets.mask[i]) {
      if (!targets.packed) dst += width;
      continue;
    }
    sum = b;
    for (int k = offset[i]; k < offset[i + 1]; ++k) {
      const int j = index[k];
      if (rows.skip(j)) continue;
      sum += value[k] * Eigen::Map<const Row>(rows.row(j), width);
    }
    Eigen::Map<Row>(dst, width) = sum.max(0.0f);
    dst += width;
  }
}

// t's rows, contiguous; `nonzero` (or null) marks those that are not zero.
struct DenseRows {
  const float* t;
  const uint8_t* nonzero;
  int width;
  bool skip(int j) const { return nonzero && !nonzero[j]; }
  const float* row(int j) const { return t + static_cast<size_t>(j) * width; }
};

// t's rows by pointer (rows shared between nodes).
struct RowPointers {
  const float* const* rows;
  static bool skip(int) { return false; }
  const float* row(int j) const { return rows[j]; }
};

template <typename Rows>
void aggregate(const GcnAdjacency& a, const Rows& rows, const float* bias, int width, float* dst,
               Targets targets = Targets::all()) {
  switch (width) {
    case 4: return aggregate_rows<4>(a, rows, bias, width, dst, targets);
    case 8: return aggregate_rows<8>(a, rows, bias, width, dst, targets);
    case 16: return aggregate_rows<16>(a, rows, bias, width, dst, targets);
    case 32: return aggregate_rows<32>(a, rows, bias, width, dst, targets);
    case 64: return aggregate_rows<64>(a, rows, bias, width, dst, targets);
    default: return aggregate_rows<0>(a, rows, bias, width, dst, targets);
  }
}

// to[i] = whether any neighbour of i (itself included) is marked in `from`; returns how many.
int spread_one_hop(const GcnAdjacency& a, const uint8_t* from, uint8_t* to) {
  int count = 0;
  for (int i = 0; i < a.nodes; ++i) {
    uint8_t any = 0;
    for (int k = a.offset[i]; k < a.offset[i + 1]; ++k) any |= from[a.index[k]];
    to[i] = any;
    count += any;
  }
  return count;
}

// What the readout needs to know of the nodes no feature reaches (whose rows of z are not
// written): per sample and node whether it is reached, and the unreached rows' sum.
struct SharedReadout {
  const uint8_t* reached;  // batch x nodes
  const float* readout;    // nodes x out: GcnSharedRows::readout
  int nodes, width;        // width: a node's inputs
};

// y = relu?(z V^T + bias) for the readout layer, V kept by input (`by_input`, in x out): each
// row of z adds only its nonzero inputs' rows of weights, and, with `shared`, each node no
// feature reaches its precomputed sum instead. kOut > 0 fixes the output width at compile
// time (the accumulator stays in vector registers).
template <int kOut>
void sparse_readout_rows(const float* z, int batch, int in, int runtime_out, const float* by_input, const float* bias,
                         bool relu, float* y, int32_t* nonzero, const SharedReadout* shared) {
  using Row = Eigen::Array<float, 1, (kOut > 0 ? kOut : Eigen::Dynamic)>;
  const int out = kOut > 0 ? kOut : runtime_out;
  const Eigen::Map<const Row> b(bias, out);
  Row sum(out);
  for (int r = 0; r < batch; ++r) {
    const float* zr = z + static_cast<size_t>(r) * in;
    sum = b;
    // The nonzero inputs (of the reached nodes only, with `shared`), then their rows.
    int count = 0;
    if (shared) {
      const uint8_t* reached = shared->reached + static_cast<size_t>(r) * shared->nodes;
      const int w = shared->width, node_inputs = shared->nodes * w;
      for (int i = 0; i < shared->nodes; ++i) {
        if (reached[i])
          count += nonzero_indices_fast(zr + i * w, w, nonzero + count, i * w);
        else
          sum += Eigen::Map<const Row>(shared->readout + static_cast<size_t>(i) * out, out);
      }
      count += nonzero_indices_fast(zr + node_inputs, in - node_inputs, nonzero + count, node_inputs);  // global inputs
    } else {
      count = nonzero_indices_fast(zr, in, nonzero);
    }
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

// `nonzero`: room for l.in + kNonzeroSlack indices.
void sparse_readout(const float* z, int batch, const DenseLayer& l, const float* by_input, bool relu, float* y,
                    int32_t* nonzero, const SharedReadout* shared) {
  switch (l.out) {
    case 32: return sparse_readout_rows<32>(z, batch, l.in, l.out, by_input, l.bias.data(), relu, y, nonzero, shared);
    case 64: return sparse_readout_rows<64>(z, batch, l.in, l.out, by_input, l.bias.data(), relu, y, nonzero, shared);
    case 128: return sparse_readout_rows<128>(z, batch, l.in, l.out, by_input, l.bias.data(), relu, y, nonzero, shared);
    default: return sparse_readout_rows<0>(z, batch, l.in, l.out, by_input, l.bias.data(), relu, y, nonzero, shared);
  }
}

}  // namespace

GcnSharedRows GnnNetwork::shared_rows(const GcnAdjacency& a) const {
  GcnSharedRows s;
  if (!prepared() || gcn_.size() < 2 || a.nodes != arch_.nodes) return s;  // forward() then computes every row
  // A sample without features: every node's readout inputs are then those of a node no
  // feature reaches, whatever the sample.
  const int n = arch_.nodes, last = arch_.gcn_widths.back();
  const std::vector<float> node(static_cast<size_t>(n) * arch_.node_channels, 0.0f), global(arch_.global, 0.0f);
  std::vector<float> out(arch_.outputs);
  Workspace ws;
  forward(a, node.data(), global.data(), 1, out.data(), ws);
  const DenseLayer& l = mlp_.front();
  s.readout.assign(static_cast<size_t>(n) * l.out, 0.0f);
  std::vector<int32_t> nonzero(static_cast<size_t>(last) + kNonzeroSlack);
  using Row = Eigen::Array<float, 1, Eigen::Dynamic>;
  for (int i = 0; i < n; ++i) {
    Eigen::Map<Row> sum(s.readout.data() + static_cast<size_t>(i) * l.out, l.out);
    const int count = nonzero_indices_fast(ws.z.data() + static_cast<size_t>(i) * last, last, nonzero.data(), i * last);
    for (int j = 0; j < count; ++j) {
      const int k = nonzero[j];
      sum += ws.z[k] * Eigen::Map<const Row>(readout_by_input_.data() + static_cast<size_t>(k) * l.out, l.out);
    }
  }
  s.nodes = n;
  s.generation = generation_;
  return s;
}

void GnnNetwork::forward(const GcnAdjacency& a, const float* node, const float* global, int batch, float* out,
                         Workspace& ws, const GcnSharedRows* shared_rows) const {
  const SubnormalsAsZero subnormals_as_zero;
  const int n = arch_.nodes, c = arch_.node_channels, last = arch_.gcn_widths.back();
  const int readout = arch_.readout_width();
  const int layers = static_cast<int>(gcn_.size());
  // The nodes no feature reaches within the graph convolutions are left out of the last one
  // and the readout adds their precomputed share (needs the sparse readout).
  const bool share = shared_rows && prepared() && shared_rows->generation == generation_ && shared_rows->nodes == n && layers >= 2;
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
  // Indices of nonzero features (layer 0) and of nonzero readout inputs.
  const size_t listed = static_cast<size_t>(std::max(n * c, readout)) + kNonzeroSlack;
  if (ws.nonzero_inputs.size() < listed) ws.nonzero_inputs.resize(listed);
  if (ws.reached.size() < rows) ws.reached.resize(rows);
  if (ws.reached_last.size() < rows) ws.reached_last.resize(rows);
  if (ws.hop.size() < 2 * static_cast<size_t>(n)) ws.hop.resize(2 * static_cast<size_t>(n));
  if (ws.row_of.size() < rows) ws.row_of.resize(rows);
  reserve(ws.packed, (rows + 1) * widest);
  reserve(ws.packed_t, (rows + 1) * widest);
  Eigen::Map<Matrix> z(ws.z.data(), batch, readout);
  // Where the last convolution writes sample b, and which of its nodes.
  auto last_dst = [&](int b) { return ws.z.data() + static_cast<size_t>(b) * readout; };
  auto last_targets = [&](int b) {
    return share ? Targets::own_rows(ws.reached_last.data() + static_cast<size_t>(b) * n) : Targets::all();
  };
  // Row 0 of the packed rows: relu(layer 0's bias), the output of every node no feature reaches.
  size_t packed_rows = 1;
  for (int o = 0; o < gcn_.front().out; ++o) ws.packed[o] = std::max(gcn_.front().bias[o], 0.0f);
  for (int li = 0; li < layers; ++li) {
    const DenseLayer& l = gcn_[li];
    const bool into_readout = li + 1 == layers;
    // t = H W^T. Layer 0 reads the features, a few nonzero entries per sample (agents,
    // requests): only those are multiplied (W^T's rows gathered once per call), and only
    // the nonzero rows of t are aggregated. Layer 1: one product over the rows of the nodes
    // layer 0 reached. Later layers: one product over all rows.
    if (li == 0) {
      float* wt = ws.y.data();  // c x out
      for (int k = 0; k < c; ++k)
        for (int o = 0; o < l.out; ++o) wt[k * l.out + o] = l.weight[static_cast<size_t>(o) * c + k];
      for (int b = 0; b < batch; ++b) {
        const float* x = node + static_cast<size_t>(b) * n * c;
        float* t = ws.t.data() + static_cast<size_t>(b) * n * l.out;
        // The sample's nonzero features (node-major, so a node's channels come in order).
        std::fill(ws.nonzero.begin(), ws.nonzero.begin() + n, 0);
        const int features = nonzero_indices_fast(x, n * c, ws.nonzero_inputs.data());
        for (int f = 0; f < features; ++f) {
          const int at = ws.nonzero_inputs[f], i = at / c, k = at % c;
          const float v = x[at];
          float* __restrict ti = t + static_cast<size_t>(i) * l.out;
          const float* __restrict wk = wt + static_cast<size_t>(k) * l.out;
          if (!ws.nonzero[i]) {
            for (int o = 0; o < l.out; ++o) ti[o] = v * wk[o];
            ws.nonzero[i] = 1;
          } else {
            for (int o = 0; o < l.out; ++o) ti[o] += v * wk[o];
          }
        }
        if (into_readout) {
          aggregate(a, DenseRows{t, ws.nonzero.data(), l.out}, l.bias.data(), l.out, last_dst(b));
          continue;
        }
        // A node none of whose neighbours (itself included) has a feature leaves this layer
        // as relu(bias) whatever the sample, and so shares its next product row with every
        // such node: only the others are aggregated, packed behind that one row.
        uint8_t* reached = ws.reached.data() + static_cast<size_t>(b) * n;
        const int count = spread_one_hop(a, ws.nonzero.data(), reached);
        aggregate(a, DenseRows{t, ws.nonzero.data(), l.out}, l.bias.data(), l.out,
                  ws.packed.data() + packed_rows * l.out, Targets::packed_rows(reached));
        packed_rows += count;
        if (share) {
          // The nodes reached within all the convolutions (layers - 1 more hops).
          uint8_t* from = ws.hop.data();
          uint8_t* to = ws.hop.data() + n;
          std::copy(reached, reached + n, from);
          for (int h = 1; h < layers; ++h) {
            spread_one_hop(a, from, h + 1 == layers ? ws.reached_last.data() + static_cast<size_t>(b) * n : to);
            std::swap(from, to);
          }
        }
      }
    } else if (li == 1) {
      // Over the packed rows (15-60% of the default map's junctions at the benchmark
      // states, and the shared row).
      const Eigen::Index count = static_cast<Eigen::Index>(packed_rows);
      ConstMap w(l.weight.data(), l.out, l.in);
      Eigen::Map<Matrix>(ws.packed_t.data(), count, l.out).noalias() = ConstMap(ws.packed.data(), count, l.in) * w.transpose();
      const float* shared = ws.packed_t.data();
      const float* next = shared + l.out;
      for (size_t r = 0; r < rows; ++r) {
        ws.row_of[r] = ws.reached[r] ? next : shared;
        if (ws.reached[r]) next += l.out;
      }
      for (int b = 0; b < batch; ++b) {
        const RowPointers t{ws.row_of.data() + static_cast<size_t>(b) * n};
        if (into_readout)
          aggregate(a, t, l.bias.data(), l.out, last_dst(b), last_targets(b));
        else
          aggregate(a, t, l.bias.data(), l.out, ws.h.data() + static_cast<size_t>(b) * n * l.out);
      }
    } else {
      ConstMap w(l.weight.data(), l.out, l.in);
      Eigen::Map<Matrix>(ws.t.data(), static_cast<Eigen::Index>(rows), l.out).noalias() =
          ConstMap(ws.h.data(), static_cast<Eigen::Index>(rows), l.in) * w.transpose();
      for (int b = 0; b < batch; ++b) {
        const DenseRows t{ws.t.data() + static_cast<size_t>(b) * n * l.out, nullptr, l.out};
        if (into_readout)
          aggregate(a, t, l.bias.data(), l.out, last_dst(b), last_targets(b));
        else
          aggregate(a, t, l.bias.data(), l.out, ws.h.data() + static_cast<size_t>(b) * n * l.out);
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
      const SharedReadout sr{ws.reached_last.data(), share ? shared_rows->readout.data() : nullptr, n, last};
      sparse_readout(in, batch, l, readout_by_input_.data(), mlp_.size() > 1, ws.y.data(), ws.nonzero_inputs.data(),
                     share ? &sr : nullptr);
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

}  // namespace fleetplay
