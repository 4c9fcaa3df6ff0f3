#pragma once
// The sampled futures of one rollout decision: for each Monte-Carlo sample, the requests
// arriving in each lookahead step. Every candidate control of the decision is scored on the
// same futures (common random numbers), so their difference is not drowned in sampling noise.
#include <cstdint>
#include <vector>

#include "demand/demand_model.h"
#include "model/state.h"
#include "util/rng.h"

namespace fleetplay {

class LookaheadScenarios {
 public:
  int samples() const { return samples_; }
  int steps() const { return steps_; }
  const Request* arrivals(int sample, int step) const { return requests_.data() + offset_[index(sample, step)]; }
  int count(int sample, int step) const {
    const size_t k = index(sample, step);
    return offset_[k + 1] - offset_[k];
  }
  // The same through pointers a loop over one sample's steps can hold: step i's arrivals are
  // requests() + offsets(sample)[i] .. offsets(sample)[i + 1], none after step i when
  // offsets(sample)[i] == offsets(sample)[steps()].
  const Request* requests() const { return requests_.data(); }
  const int32_t* offsets(int sample) const { return offset_.data() + index(sample, 0); }
  // No request in any step of this sample.
  bool empty(int sample) const { return empty_from(sample, 0); }
  // No request in steps `step`..steps()-1 of this sample.
  bool empty_from(int sample, int step) const { return offset_[index(sample, step)] == offset_[index(sample, steps_)]; }

  // Independent draws from the demand model in every step (the paper's rollout).
  void sample_stochastic(const DemandModel& demand, Rng& rng, int samples, int steps);
  // Certainty equivalence (Sec. IV-H): the number of requests per step and the sets of
  // pickup and dropoff nodes are fixed to representative values (expected counts, quantiles
  // of p_rho and p_delta); only the arrival order and the pickup-dropoff pairing are random.
  void sample_certainty_equivalent(const DemandModel& demand, Rng& rng, int samples, int steps);

 private:
  size_t index(int sample, int step) const { return static_cast<size_t>(sample) * steps_ + step; }
  void begin(int samples, int steps);
  int samples_ = 0, steps_ = 0;
  std::vector<Request> requests_;
  std::vector<int32_t> offset_;
};

}  // namespace fleetplay
