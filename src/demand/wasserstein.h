#pragma once
// Distances between demand models for the adaptivity of Sec. III-C: the Wasserstein
// distance of order 1 (Kantorovich) between two distributions of requests per epoch, and the
// q-valid radius of a Wasserstein ambiguity set around a representative demand.
#include <string>
#include <vector>

namespace fleetplay {

// W1 between p and q over the support {0, 1, 2, ...} (a shorter vector is padded with
// zeros). On the line the Kantorovich LP's optimum is the L1 distance between the CDFs:
//   W1 = sum_k |P(k) - Q(k)|, P, Q the cumulative sums. Both must sum to 1 (within 1e-6).
double wasserstein1(const std::vector<double>& p, const std::vector<double>& q);

// The log base in the radius formula. The paper prints 0.114 for B = 6, q = 0.54,
// X = 5000; base 10 gives 0.1113 (the nearer: the default) and base e 0.1693, so neither
// reproduces it exactly.
enum class LogBase { kTen, kE };
LogBase parse_log_base(const std::string& text);  // "10" or "e"; std::invalid_argument else
const char* log_base_name(LogBase base);

// The lower bound on the q-valid radius (Theorem 2 of Ran et al., the paper's Sec. III-C):
//   theta = (B + 0.75) * (-log(1-q)/X + 2 sqrt(-log(1-q)/X)),
// B the diameter of the support (the most requests per epoch), X the number of data points.
// Throws std::invalid_argument unless B >= 0, 0 < q < 1 and X > 0.
double q_valid_radius(double max_per_epoch, double q, double data_points, LogBase base);

}  // namespace fleetplay
