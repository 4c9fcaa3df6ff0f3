#pragma once
// Offline training of the pickup and move networks (Sec. IV-D) with libtorch on the CPU.
// The header is torch-free: only gnn_training.cc includes libtorch.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "learn/gnn_model.h"
#include "learn/gnn_samples.h"

namespace fleetplay {

struct GnnTrainOptions {
  // The paper: pickup 3 GCN + 3 linear, move 2 GCN + 4 linear; widths by our search
  // (docs/decisions.md).
  std::vector<int> pickup_gcn{8, 8, 8}, pickup_mlp{32, 16};
  std::vector<int> move_gcn{32, 32}, move_mlp{128, 64, 64};
  int epochs = 40;
  int batch = 128;
  double pickup_lr = 0.005, move_lr = 0.002;  // the paper's Adam settings
  double weight_decay = 1e-5;
  double validation = 0.1;  // share of the labelled states held out
  uint64_t seed = 1;
  int threads = 1;          // libtorch and BLAS threads (0: keep theirs)
};

struct EpochStats {
  std::string network;  // "pickup" or "move"
  int epoch = 0;
  double train_loss = 0, validation_loss = 0, validation_accuracy = 0, train_accuracy = 0;
  double seconds = 0;   // since training of this network began
};

struct TrainedNetwork {
  GnnNetwork net;
  int64_t train = 0, validation = 0;  // samples on each side of the split
  double accuracy = 0;                // validation, at the best epoch
};

struct GnnTrainResult {
  TrainedNetwork pickup, move;
  std::vector<EpochStats> curve;
};

// Whether labelled state `state` is held out for validation: by state, so the agents of one
// state never sit on both sides; the same rule for both families.
bool held_out_for_validation(uint64_t seed, int64_t state, double share);

// Trains both networks; each keeps the weights of its epoch with the lowest validation loss.
// `progress` is called after every epoch.
GnnTrainResult train_gnn(const GnnSamples& samples, const GcnAdjacency& adjacency, const GnnTrainOptions& options,
                         const std::function<void(const EpochStats&)>& progress = {});

// A model of `graph` and `agents` with the default architecture and libtorch's initial
// weights (benchmarks, tests; the pickup network's empty-data default is "always board").
GnnModel untrained_gnn_model(const StreetGraph& graph, int agents);

// The libtorch forward of `net` (for the agreement test with GnnNetwork::forward).
std::vector<float> torch_forward(const GnnNetwork& net, const GcnAdjacency& adjacency, const float* node,
                                 const float* global, int batch);

}  // namespace fleetplay
