#include "run/episode.h"

#include "run/demand_schedule.h"

namespace fleetplay {

EpisodeDraw draw_episode(const Scenario& scenario, const DemandModel& demand, uint64_t seed) {
  DemandSchedule one;
  one.label = demand.name;
  one.pieces.push_back({0, &demand});
  return draw_episode(scenario, one, seed);
}

}  // namespace fleetplay
