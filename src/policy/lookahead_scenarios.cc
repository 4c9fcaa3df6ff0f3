#include "policy/lookahead_scenarios.h"

#include <algorithm>
#include <cmath>

#include "model/arrivals.h"

namespace fleetplay {
namespace {

// The node at quantile u of a categorical distribution over nodes.
int32_t quantile(const Categorical& c, double u) {
  double cdf = 0;
  for (int k = 0; k < c.size(); ++k) {
    cdf += c.probability(k);
    if (u < cdf) return k;
  }
  return c.size() - 1;
}

}  // namespace

void LookaheadScenarios::begin(int samples, int steps) {
  samples_ = samples;
  steps_ = steps;
  requests_.clear();
  offset_.assign(static_cast<size_t>(samples) * steps + 1, 0);
}

void LookaheadScenarios::sample_stochastic(const DemandModel& demand, Rng& rng, int samples, int steps) {
  begin(samples, steps);
  for (int s = 0; s < samples; ++s)
    for (int i = 0; i < steps; ++i) {
      sample_arrivals(demand, rng, requests_);
      offset_[index(s, i) + 1] = static_cast<int32_t>(requests_.size());
    }
}

void LookaheadScenarios::sample_certainty_equivalent(const DemandModel& demand, Rng& rng, int samples, int steps) {
  begin(samples, steps);
  const double mean = demand.eta.mean();
  std::vector<int> per_step(steps);
  for (int i = 0; i < steps; ++i)
    per_step[i] = static_cast<int>(std::floor(mean * (i + 1) + 0.5) - std::floor(mean * i + 0.5));
  const int total = static_cast<int>(std::floor(mean * steps + 0.5));
  std::vector<int32_t> pickups(total), dropoffs(total);
  for (int j = 0; j < total; ++j) {
    pickups[j] = quantile(demand.pickup, (j + 0.5) / total);
    dropoffs[j] = quantile(demand.dropoff, (j + 0.5) / total);
  }
  auto shuffle = [&rng](std::vector<int32_t>& v) {
    for (int k = static_cast<int>(v.size()) - 1; k > 0; --k) std::swap(v[k], v[rng.below(k + 1)]);
  };
  std::vector<int32_t> order = pickups, pairing = dropoffs;
  for (int s = 0; s < samples; ++s) {
    shuffle(order);
    shuffle(pairing);
    int next = 0;
    for (int i = 0; i < steps; ++i) {
      for (int c = 0; c < per_step[i]; ++c, ++next) {
        Request r;
        r.pickup = order[next];
        r.dropoff = pairing[next];
        requests_.push_back(r);
      }
      offset_[index(s, i) + 1] = static_cast<int32_t>(requests_.size());
    }
  }
}

}  // namespace fleetplay
