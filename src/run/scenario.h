#pragma once
// A scenario: street graph + fleet + demand levels + horizon + policy parameters
// (DESIGN, Data flow). Built from a ScenarioConfig (src/config/) after command-line
// overrides are applied.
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
  std::vector<DemandModel> demands;  // every model of the demand file (or the synthetic levels)
  std::vector<std::string> levels;   // demand.levels: the default ones (empty: all)
  PolicyParams params;

  // Throws InputError listing the known levels.
  const DemandModel& demand(const std::string& level) const;
  // The default levels (demand.levels), else every model's name.
  std::vector<std::string> demand_names() const;
};

}  // namespace fleetplay
