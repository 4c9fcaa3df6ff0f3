#include "demand/demand_switcher.h"

#include <algorithm>
#include <stdexcept>

#include "demand/wasserstein.h"

namespace fleetplay {
namespace {

int largest_support(const std::vector<std::vector<double>>& centres) {
  size_t n = 1;
  for (const auto& c : centres) n = std::max(n, c.size());
  return static_cast<int>(n) - 1;
}

}  // namespace

DemandSwitcher::DemandSwitcher(std::vector<std::vector<double>> centres, std::vector<std::string> names, double epoch_s,
                               const SwitcherOptions& options)
    : raw_(centres),
      names_(std::move(names)),
      options_(options),
      recent_(epoch_s, centres.empty() ? 0 : largest_support(centres), options.window_epochs) {
  if (centres.empty() || centres.size() != names_.size())
    throw std::invalid_argument("demand switcher: needs one name per centre and at least one centre");
  for (const auto& c : centres) centres_.push_back(recent_.smoothed(c));
  reset(0);
}

void DemandSwitcher::reset(int initial) {
  if (initial < 0 || initial >= static_cast<int>(centres_.size()))
    throw std::invalid_argument("demand switcher: no model " + std::to_string(initial));
  active_ = initial;
  recent_.reset(raw_[initial]);
  estimate_ = centres_[initial];
  pending_ = -1;
  last_switch_s_ = -1e300;
}

double DemandSwitcher::distance(int i) const { return wasserstein1(estimate_, centres_[i]); }

std::optional<ModelSwitch> DemandSwitcher::update(int epoch, double now_s) {
  estimate_ = recent_.estimate(now_s);
  const double d_active = distance(active_);
  int wanted = active_;
  if (d_active >= options_.radius) {
    double best = d_active;
    for (int i = 0; i < static_cast<int>(centres_.size()); ++i) {
      const double d = distance(i);
      if (d < best - 1e-12) best = d, wanted = i;
    }
  }
  const bool holding = now_s - last_switch_s_ < options_.hold_epochs * recent_.epoch_s() - 1e-9;
  if (wanted == active_ || holding) {
    pending_ = -1;
    return std::nullopt;
  }
  if (wanted != pending_) pending_ = wanted, pending_since_s_ = now_s;
  if (now_s - pending_since_s_ < options_.confirm_epochs * recent_.epoch_s() - 1e-9) return std::nullopt;
  ModelSwitch s{epoch, now_s, names_[active_], names_[wanted], d_active, distance(wanted), options_.radius};
  active_ = wanted;
  pending_ = -1;
  last_switch_s_ = now_s;
  return s;
}

}  // namespace fleetplay
