#include "demand/recent_demand.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "demand/demand_model.h"

namespace fleetplay {

RecentDemand::RecentDemand(double epoch_s, int max_per_epoch, int window_epochs)
    : epoch_s_(epoch_s), max_(max_per_epoch), window_(window_epochs) {
  if (!(epoch_s > 0) || max_per_epoch < 0 || window_epochs < 1)
    throw std::invalid_argument("demand estimate: needs epoch_s > 0, B >= 0 and a window of at least one epoch");
  prior_.assign(max_ + 1, 0.0);
  prior_[0] = 1;
}

std::vector<double> RecentDemand::fit(const std::vector<double>& p) const {
  std::vector<double> out(max_ + 1, 0.0);
  for (size_t k = 0; k < p.size(); ++k) out[std::min<size_t>(k, max_)] += p[k];
  double total = 0;
  for (double x : out) total += x;
  if (!(total > 0)) throw std::invalid_argument("demand estimate: a distribution with no mass");
  for (double& x : out) x /= total;
  return out;
}

void RecentDemand::reset(const std::vector<double>& prior) {
  prior_ = fit(prior);
  arrivals_.clear();
}

void RecentDemand::set_forecast(std::function<std::vector<double>(double)> forecast, int lead_epochs) {
  if (lead_epochs < 0 || lead_epochs >= window_ || (lead_epochs > 0 && !forecast))
    throw std::invalid_argument("demand estimate: the forecast lead must be in [0, W) epochs, with a forecast");
  forecast_ = std::move(forecast);
  lead_ = lead_epochs;
}

void RecentDemand::add(double time_s, int count) {
  if (!arrivals_.empty() && time_s < arrivals_.back().first)
    throw std::invalid_argument("demand estimate: arrivals out of time order");
  if (count > 0) arrivals_.emplace_back(time_s, count);
  // What can never again fall into a window (windows only move forward).
  const double oldest_needed = time_s - window_ * epoch_s_;
  while (!arrivals_.empty() && arrivals_.front().first < oldest_needed) arrivals_.pop_front();
}

std::vector<double> RecentDemand::estimate(double now_s) const {
  // Whole epochs of the clock only: the estimate moves once an epoch, not with every
  // decision of a world that decides more often (sliding bins made it flicker).
  const double end = std::floor(now_s / epoch_s_ + 1e-9) * epoch_s_;
  const int seen = window_ - lead_;  // observed epochs; the last lead_ are forecast
  const double start = end - seen * epoch_s_;
  std::vector<int> per_epoch(seen, 0);  // [i] = epoch [start + i*E, start + (i+1)*E)
  for (const auto& [t, c] : arrivals_) {
    if (t < start || t >= end) continue;
    const int i = std::min(seen - 1, static_cast<int>(std::floor((t - start) / epoch_s_)));
    per_epoch[i] += c;
  }
  std::vector<double> hist(max_ + 1, 0.0);
  for (int i = 0; i < seen; ++i) {
    if (start + i * epoch_s_ < -1e-9) {  // begins before time 0: not seen whole, the prior's share
      for (int y = 0; y <= max_; ++y) hist[y] += prior_[y];
    } else {
      hist[std::min(per_epoch[i], max_)] += 1;
    }
  }
  for (int i = 0; i < lead_; ++i) {
    const std::vector<double> f = fit(forecast_(end + i * epoch_s_));
    for (int y = 0; y <= max_; ++y) hist[y] += f[y];
  }
  return smoothed_node_distribution(hist);  // the histogram holds W epochs
}

std::vector<double> RecentDemand::smoothed(const std::vector<double>& p) const {
  std::vector<double> counts = fit(p);
  for (double& x : counts) x *= window_;
  return smoothed_node_distribution(counts);
}

}  // namespace fleetplay
