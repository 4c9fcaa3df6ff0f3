#include "scenario/scenario.h"

#include "util/input_error.h"

namespace fleetplay {

const DemandModel& Scenario::demand(const std::string& level) const {
  for (const auto& d : demands)
    if (d.name == level) return d;
  std::string known;
  for (const auto& d : demands) known += (known.empty() ? "" : ", ") + d.name;
  throw InputError("unknown demand level '" + level + "' for scenario '" + name +
                   "' (known: " + known + ")");
}

std::vector<std::string> Scenario::demand_names() const {
  if (!levels.empty()) return levels;
  std::vector<std::string> names;
  for (const auto& d : demands) names.push_back(d.name);
  return names;
}

}  // namespace fleetplay
