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
  std::vector<DemandModel> demands;  // the levels, by name
  PolicyParams params;

  // Throws InputError listing the known levels.
  const DemandModel& demand(const std::string& level) const;
  std::vector<std::string> demand_names() const;
};

}  // namespace fleetplay
