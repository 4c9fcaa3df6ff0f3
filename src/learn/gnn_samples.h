#pragma once
// The (feature, label) pairs of labelled states, as both networks train on them:
//   pickup samples: free agents that could board a request at their node (after the
//                   boardings of earlier agents); label 1 when the rollout boarded;
//   move samples:   free agents the rollout did not board; label the node it moved to, or
//                   its own node when it stayed; `legal` lists the allowed outputs.
// No torch here: the Eigen inference tests and the trainer share it.
#include <cstdint>
#include <vector>

#include "learn/gnn_features.h"
#include "learn/training_data.h"

namespace fleetplay {

struct SampleSet {
  FeatureShape shape;
  std::vector<float> node, global;   // count x node_values, count x global
  std::vector<int32_t> label;        // pickup: 0/1; move: node index
  std::vector<int32_t> state;        // index into the labelled states (for the validation split)
  std::vector<uint8_t> legal;        // move only: count x nodes
  int64_t count() const { return static_cast<int64_t>(label.size()); }
};

struct GnnSamples {
  SampleSet pickup, move;
};

GnnSamples gnn_samples(const StreetGraph& graph, const std::vector<LabelledState>& states, int agents);

}  // namespace fleetplay
