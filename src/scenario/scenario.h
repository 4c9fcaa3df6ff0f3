#pragma once
// A scenario: street graph + fleet + demand levels + horizon + policy parameters
// (docs/design.md). Built from a ScenarioConfig (src/config/) after command-line
// overrides are applied.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "demand/demand_model.h"
#include "graph/street_graph.h"
#include "policy/policy.h"

namespace fleetplay {

struct Scenario {
  std::string name;
  std::string net_path;
  std::shared_ptr<const StreetGraph> graph;
  std::shared_ptr<const PlanningModel> model;
  int taxis = 3;
  int horizon = 60;  // N, decision epochs per episode
  double epoch_s = 60;
  double dropoff_s = 0;  // each dropoff's stop; the planning model's dwell is it in whole epochs
  double max_wait_min = 0;      // a request not boarded within it leaves (0: never)
  double abandon_cost_min = 0;  // what the planning model charges for one that leaves
  bool plan_max_wait = true;    // whether the planning model knows the maximum wait
  std::vector<DemandModel> demands;  // every model of the demand file (or the synthetic levels)
  std::vector<std::string> levels;   // demand.levels: the default ones (empty: all)
  PolicyParams params;

  // Throws InputError listing the known levels.
  const DemandModel& demand(const std::string& level) const;
  // The default levels (demand.levels), else every model's name.
  std::vector<std::string> demand_names() const;
};

// Epochs a stop of `dropoff_s` keeps a taxi: it is free at the first decision after it.
inline int dropoff_epochs(double dropoff_s, double epoch_s) {
  return dropoff_s <= 0 ? 0 : static_cast<int>(std::ceil(dropoff_s / epoch_s - 1e-9));
}

// The scenario's maximum wait in its epochs: whole epochs a request may wait (at least one),
// and what leaving costs the planning model.
inline Abandonment abandonment(const Scenario& s) {
  if (s.max_wait_min <= 0) return {};
  const double epoch_min = s.epoch_s / 60.0;
  return {std::max(1, static_cast<int>(std::floor(s.max_wait_min / epoch_min + 1e-9))),
          static_cast<int>(std::lround(s.abandon_cost_min / epoch_min))};
}

}  // namespace fleetplay
