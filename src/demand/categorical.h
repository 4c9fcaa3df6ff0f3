#pragma once
// A categorical distribution over {0, ..., K-1}, sampled in O(1) with Walker's alias method
// (sampling sits in the Monte-Carlo hot path: every simulated step draws requests).
#include <cstdint>
#include <vector>

#include "util/rng.h"

namespace fleetplay {

class Categorical {
 public:
  Categorical() = default;
  // Probabilities need not be normalised; they must be finite, >= 0 and not all zero.
  explicit Categorical(std::vector<double> weights);

  int size() const { return static_cast<int>(p_.size()); }
  double probability(int k) const { return p_[k]; }
  const std::vector<double>& probabilities() const { return p_; }
  double mean() const;

  int sample(Rng& rng) const {
    const uint32_t k = rng.below(static_cast<uint32_t>(p_.size()));
    return rng.uniform() < threshold_[k] ? static_cast<int>(k) : alias_[k];
  }

 private:
  std::vector<double> p_, threshold_;
  std::vector<int32_t> alias_;
};

}  // namespace fleetplay
