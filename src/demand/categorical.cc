#include "demand/categorical.h"

#include <cmath>
#include <stdexcept>

namespace fleetplay {

Categorical::Categorical(std::vector<double> weights) : p_(std::move(weights)) {
  double total = 0;
  for (double w : p_) {
    if (!(w >= 0) || !std::isfinite(w)) throw std::invalid_argument("categorical: bad weight");
    total += w;
  }
  if (p_.empty() || !(total > 0)) throw std::invalid_argument("categorical: all weights zero");
  for (double& w : p_) w /= total;
  const int n = size();
  threshold_.assign(n, 1.0);
  alias_.resize(n);
  for (int k = 0; k < n; ++k) alias_[k] = k;
  std::vector<double> scaled(n);
  std::vector<int> small, large;
  for (int k = 0; k < n; ++k) {
    scaled[k] = p_[k] * n;
    (scaled[k] < 1.0 ? small : large).push_back(k);
  }
  while (!small.empty() && !large.empty()) {
    const int s = small.back(), l = large.back();
    small.pop_back();
    threshold_[s] = scaled[s];
    alias_[s] = l;
    scaled[l] -= 1.0 - scaled[s];
    if (scaled[l] < 1.0) {
      large.pop_back();
      small.push_back(l);
    }
  }
  // Leftovers are 1 up to rounding.
  for (int k : small) threshold_[k] = 1.0;
  for (int k : large) threshold_[k] = 1.0;
}

double Categorical::mean() const {
  double m = 0;
  for (int k = 0; k < size(); ++k) m += k * p_[k];
  return m;
}

}  // namespace fleetplay
