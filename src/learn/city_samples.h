#pragma once
// The (input, label) pairs of labelled states for the city family: one sample per free agent
// of a state, its ego-network input (city_features.h) under the context the labelling
// rollout saw (the earlier agents' chosen controls, the later agents' base controls), and
//   pickup label  1 when the rollout boarded, 0 when it could have and did not, -1 when it
//                 could not board (no request left here for it);
//   move label    the candidate of the rollout's control (0: stay), -1 when it boarded or
//                 moved where the candidates do not reach (never, for labels of this map).
// No torch here: the agreement tests and the trainer share it.
#include <cstdint>
#include <vector>

#include "learn/city_features.h"
#include "learn/training_data.h"

namespace fleetplay {

struct CitySample {
  CityInput input;
  int32_t pickup_label = -1, move_label = -1;
  int32_t state = 0;  // labelled state, counted over every map's states (the validation split)
};

// Appends the samples of `states` (labelled on `graph` with `demand`) to `out`; `first_state`
// numbers the states (several maps' data in one set).
void append_city_samples(const StreetGraph& graph, const DemandModel& demand, double epoch_s, int hops,
                         const std::vector<LabelledState>& states, int32_t first_state, std::vector<CitySample>& out);

}  // namespace fleetplay
