#pragma once
// A graph-convolution network as the policies run it: plain C++ and Eigen, no libtorch, so
// the lookahead can call it millions of times and every file can include it. Training
// (gnn_training.cc, libtorch) builds the same architecture and exports its weights here;
// the two forwards agree to 1e-5 (tested).
//
// Architecture (Sec. III-B, Fig. 3):
//   H_0 = node features (n x c), H_{i+1} = relu(A_hat H_i W_i^T + b_i) for each GCN layer;
//   z_0 = [flatten(H_L) node-major, global features]; z_{j+1} = relu(V_j z_j + c_j) for every
//   linear layer but the last, which gives the outputs (no activation).
// A_hat is gcn_adjacency.h's. Direction is not lost: the flattened readout keeps every
// node's own embedding, and the move network scores the agent's out-neighbours only.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "learn/gcn_adjacency.h"

namespace fleetplay {


struct DenseLayer {
  int in = 0, out = 0;
  std::vector<float> weight;  // out x in, row-major (libtorch's Linear layout)
  std::vector<float> bias;    // out
};

struct GnnArchitecture {
  int nodes = 0, node_channels = 0, global = 0, outputs = 0;
  std::vector<int> gcn_widths;  // output width of each graph-convolution layer
  std::vector<int> mlp_widths;  // hidden widths of the linear layers (the last one, to outputs, is extra)
  int readout_width() const { return nodes * gcn_widths.back() + global; }
  std::string describe() const;  // "3 GCN (16,16,16) + 3 linear (64,32 -> 1)"
};

// What a network computes for the junctions no feature reaches within its graph
// convolutions: the same for every sample on a map, so forward() leaves them out and adds
// their precomputed share of the readout (GnnNetwork::shared_rows; about 40-90% of the
// default map's junctions at high to low demand).
struct GcnSharedRows {
  int nodes = 0;
  uint64_t generation = 0;     // the prepare() of the network it was computed for
  std::vector<float> readout;  // nodes x readout width: each junction's unreached rows times their weights
};

class GnnNetwork {
 public:
  // Scratch space of one caller (thread): forward() allocates nothing once it has grown.
  // Plain vectors: Eigen stays inside gnn_network.cc, which is compiled for the build
  // machine's vector units (Eigen types in a header would differ in layout between files).
  struct Workspace {
    std::vector<float> h, t, z, y;
    std::vector<uint8_t> nonzero;          // per node: layer 0's product row is not zero
    std::vector<uint8_t> reached;          // per sample and node: a feature within one hop
    std::vector<float> packed, packed_t;   // layer 1's reached rows and their product
    std::vector<const float*> row_of;      // per sample and node: its row of that product
    std::vector<uint8_t> reached_last;     // per sample and node: a feature within all the convolutions' hops
    std::vector<uint8_t> hop;              // two rows of nodes, for spreading reached_last
    std::vector<int32_t> nonzero_inputs;   // one state's nonzero features, or readout inputs
  };

  GnnNetwork() = default;
  // Zero weights of the architecture's shapes; throws std::invalid_argument on empty layers.
  explicit GnnNetwork(const GnnArchitecture& arch);

  const GnnArchitecture& architecture() const { return arch_; }
  // Mutable layers: taking them drops what prepare() derived from the weights.
  std::vector<DenseLayer>& gcn_layers() {
    readout_by_input_.clear();
    return gcn_;
  }
  std::vector<DenseLayer>& mlp_layers() {
    readout_by_input_.clear();
    return mlp_;
  }
  const std::vector<DenseLayer>& gcn_layers() const { return gcn_; }
  const std::vector<DenseLayer>& mlp_layers() const { return mlp_; }
  int64_t parameter_count() const;

  // For the final weights (read() and the trained or untrained models call it): keeps the
  // readout layer's weights by input as well, so forward() skips the readout inputs that are
  // zero (76-86% of them, relu'd embeddings of empty junctions) instead of a dense product.
  // Without it forward() is the dense product; both agree to float rounding (tested).
  void prepare();
  bool prepared() const { return !readout_by_input_.empty(); }

  // `batch` samples: node[b * n*c ...], global[b * g ...] -> out[b * outputs ...]. With
  // `shared` (this network's shared_rows for `adjacency`), the junctions no feature reaches
  // are not computed; another network's, or a stale one, is ignored.
  void forward(const GcnAdjacency& adjacency, const float* node, const float* global, int batch, float* out,
               Workspace& ws, const GcnSharedRows* shared = nullptr) const;
  // For a prepared network of two or more graph convolutions; else empty (forward ignores it).
  GcnSharedRows shared_rows(const GcnAdjacency& adjacency) const;

  // A text header (architecture) and the weights as little-endian float32.
  void write(std::ostream& out) const;
  // Throws InputError naming `where` for a damaged or foreign file.
  static GnnNetwork read(std::istream& in, const std::string& where);

 private:
  GnnArchitecture arch_;
  std::vector<DenseLayer> gcn_, mlp_;
  std::vector<float> readout_by_input_;  // mlp_[0].weight transposed (in x out), or empty
  uint64_t generation_ = 0;              // distinct for every prepare() in this process
};

}  // namespace fleetplay
