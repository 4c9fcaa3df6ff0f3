#include "demand/online_demand.h"

#include <algorithm>

namespace fleetplay {

OnlineDemand::OnlineDemand(int nodes, double epoch_s, int max_per_epoch)
    : pickups_(nodes, 0.0), dropoffs_(nodes, 0.0), per_epoch_(max_per_epoch + 1, 0.0) {
  model_.name = "online";
  model_.epoch_s = epoch_s;
  std::vector<double> none(max_per_epoch + 1, 0.0);
  none[0] = 1;
  model_.eta = Categorical(none);
  model_.pickup = Categorical(smoothed_node_distribution(pickups_));
  model_.dropoff = Categorical(smoothed_node_distribution(dropoffs_));
}

void OnlineDemand::observe_epoch(const std::vector<std::pair<int, int>>& entered) {
  const int b = static_cast<int>(per_epoch_.size()) - 1;
  ++epochs_;
  per_epoch_[std::min<size_t>(entered.size(), static_cast<size_t>(b))] += 1;
  for (const auto& [pickup, dropoff] : entered) {
    ++requests_;
    if (pickup >= 0 && pickup < static_cast<int>(pickups_.size())) pickups_[pickup] += 1;
    if (dropoff >= 0 && dropoff < static_cast<int>(dropoffs_.size())) dropoffs_[dropoff] += 1;
  }
  // p(y) = (s_y + 1/(B+1)) / (1 + W) over the W epochs elapsed.
  model_.eta = Categorical(smoothed_node_distribution(per_epoch_));
  if (!entered.empty()) {
    model_.pickup = Categorical(smoothed_node_distribution(pickups_));
    model_.dropoff = Categorical(smoothed_node_distribution(dropoffs_));
  }
}

}  // namespace fleetplay
