#include "demand/representative_demands.h"

#include <limits>
#include <stdexcept>

#include "demand/wasserstein.h"

namespace fleetplay {

std::vector<int> choose_representatives(const std::vector<std::vector<double>>& etas, int k,
                                        const std::vector<double>& weights) {
  const int n = static_cast<int>(etas.size());
  if (k < 1 || k > n || n > 40) throw std::invalid_argument("representatives: needs 1 <= k <= models <= 40");
  if (!weights.empty() && static_cast<int>(weights.size()) != n)
    throw std::invalid_argument("representatives: one weight per model");
  for (double w : weights)
    if (!(w >= 0)) throw std::invalid_argument("representatives: weights must be >= 0");
  std::vector<std::vector<double>> d(n, std::vector<double>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d[i][j] = wasserstein1(etas[i], etas[j]);
  std::vector<int> pick(k), best;
  for (int j = 0; j < k; ++j) pick[j] = j;
  double best_cost = std::numeric_limits<double>::infinity();
  while (true) {  // subsets in lexicographic order: the first of equal cost is kept
    double cost = 0;
    for (int i = 0; i < n; ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int j : pick) nearest = std::min(nearest, d[i][j]);
      cost += (weights.empty() ? 1.0 : weights[i]) * nearest;
    }
    if (cost < best_cost - 1e-12) {
      best_cost = cost;
      best = pick;
    }
    int j = k - 1;
    while (j >= 0 && pick[j] == n - k + j) --j;
    if (j < 0) break;
    ++pick[j];
    for (int t = j + 1; t < k; ++t) pick[t] = pick[t - 1] + 1;
  }
  return best;
}

}  // namespace fleetplay
