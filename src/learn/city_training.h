#pragma once
// Offline training of the city network (city_network.h) with libtorch on the CPU: one network,
// both heads, one loss (the move head's cross-entropy over the legal candidates plus the
// pickup head's logistic loss where a board was possible). Samples of graphs of different
// sizes share a batch: their ego networks are concatenated. Torch-free header.
#include <cstdint>
#include <functional>
#include <vector>

#include "learn/city_network.h"
#include "learn/city_samples.h"
#include "learn/gnn_model.h"
#include "learn/gnn_training.h"

namespace fleetplay {

struct CityTrainOptions {
  CityArchitecture arch;
  int epochs = 30;
  int batch = 128;
  double lr = 0.002;
  double weight_decay = 1e-5;
  double validation = 0.1;  // share of the labelled states held out
  uint64_t seed = 1;
  int threads = 1;
  // Resume from these weights (same architecture) instead of libtorch's initial ones.
  const CityNetwork* start = nullptr;
};

struct CityTrainResult {
  CityNetwork net;
  int64_t train = 0, validation = 0;
  double pickup_accuracy = 0, move_accuracy = 0;  // validation, at the best epoch
  std::vector<EpochStats> curve;                   // network "city"; accuracy is the move head's
};

// Keeps the weights of the epoch with the lowest validation loss; `progress` after every epoch.
CityTrainResult train_city(const std::vector<CitySample>& samples, const CityTrainOptions& options,
                           const std::function<void(const EpochStats&)>& progress = {});

// A city model with libtorch's initial weights (benchmarks, tests), its info naming `graph`.
GnnModel untrained_city_model(const StreetGraph& graph, const CityArchitecture& arch = {});

// The libtorch forward of `net` on `samples` (the agreement test): per sample its candidates'
// move scores, then the pickup logit.
std::vector<std::vector<float>> torch_city_forward(const CityNetwork& net, const std::vector<CitySample>& samples);

}  // namespace fleetplay
