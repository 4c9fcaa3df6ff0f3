#include "demand/wasserstein.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fleetplay {

double wasserstein1(const std::vector<double>& p, const std::vector<double>& q) {
  auto check = [](const std::vector<double>& d, const char* which) {
    double total = 0;
    for (double x : d) {
      if (!(x >= 0) || !std::isfinite(x)) throw std::invalid_argument(std::string("wasserstein1: ") + which +
                                                                      " has a negative or non-finite probability");
      total += x;
    }
    if (std::abs(total - 1.0) > 1e-6)
      throw std::invalid_argument(std::string("wasserstein1: ") + which + " sums to " + std::to_string(total) + ", not 1");
  };
  check(p, "p");
  check(q, "q");
  const size_t n = std::max(p.size(), q.size());
  double cp = 0, cq = 0, distance = 0;
  // The last CDF value is 1 for both: the sum stops one short of the support's end.
  for (size_t k = 0; k + 1 < n; ++k) {
    cp += k < p.size() ? p[k] : 0.0;
    cq += k < q.size() ? q[k] : 0.0;
    distance += std::abs(cp - cq);
  }
  return distance;
}

LogBase parse_log_base(const std::string& text) {
  if (text == "10") return LogBase::kTen;
  if (text == "e") return LogBase::kE;
  throw std::invalid_argument("log base: expected 10 or e, got '" + text + "'");
}

const char* log_base_name(LogBase base) { return base == LogBase::kTen ? "log10" : "ln"; }

double q_valid_radius(double max_per_epoch, double q, double data_points, LogBase base) {
  if (!(max_per_epoch >= 0) || !(q > 0 && q < 1) || !(data_points > 0))
    throw std::invalid_argument("q-valid radius: needs B >= 0, 0 < q < 1 and X > 0");
  const double log = base == LogBase::kTen ? std::log10(1.0 - q) : std::log(1.0 - q);
  const double a = -log / data_points;
  return (max_per_epoch + 0.75) * (a + 2.0 * std::sqrt(a));
}

}  // namespace fleetplay
