#include "policy/significance_gate.h"

#include <algorithm>
#include <cmath>

namespace fleetplay {

size_t best_candidate(const std::vector<int64_t>& q, const std::vector<int64_t>& sq, int64_t samples,
                      double deviate_z, bool& held) {
  held = false;
  size_t best = 0;
  for (size_t c = 1; c < q.size(); ++c)
    if (q[c] < q[best]) best = c;
  if (deviate_z <= 0 || best == 0) return best;
  const double n = static_cast<double>(samples);
  auto significant = [&](size_t c) {
    const double mean = static_cast<double>(q[c] - q[0]) / n;
    if (mean >= 0) return false;
    const double var = n > 1 ? std::max(0.0, (static_cast<double>(sq[c]) / n - mean * mean) * n / (n - 1)) : 0;
    return -mean > deviate_z * std::sqrt(var / n);
  };
  size_t gated = 0;
  for (size_t c = 1; c < q.size(); ++c)
    if (q[c] < q[gated] && significant(c)) gated = c;
  held = gated == 0;
  return gated;
}

}  // namespace fleetplay
