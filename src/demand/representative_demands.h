#pragma once
// Choosing the representative demands a model library is trained on (Sec. III-C): among
// historical demand models (e.g. one per hour of the day), the k whose p_eta are the
// medoids under the Wasserstein distance, so every historical model is close to one
// representative and each representative is a demand that really occurred.
#include <vector>

namespace fleetplay {

// Indices (increasing) of the k of `etas` minimising sum_i weight_i * min_j W1(eta_i, eta_rep_j),
// by exhaustive search (hours of a day: at most ~10^5 subsets); ties go to the smaller
// indices. Throws std::invalid_argument unless 1 <= k <= etas.size() <= 40 and the
// weights (one per eta, empty = all 1) are >= 0.
std::vector<int> choose_representatives(const std::vector<std::vector<double>>& etas, int k,
                                        const std::vector<double>& weights = {});

}  // namespace fleetplay
