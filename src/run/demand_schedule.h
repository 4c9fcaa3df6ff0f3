#pragma once
// Demand that changes within an episode: pieces "minute:level", each level's model from the
// minute it starts until the next piece (e.g. "0:low,30:high"). A plain level name is a
// schedule of one piece. Policies plan with the first piece's model; the world's requests
// follow the clock.
#include <string>
#include <vector>

#include "run/episode.h"

namespace fleetplay {

struct DemandSchedule {
  struct Piece {
    double start_min = 0;
    const DemandModel* demand = nullptr;
  };
  std::string label;          // the level's name, or "0:low 30:high" (a results.csv demand)
  std::vector<Piece> pieces;  // starts increasing, the first at 0

  const DemandModel& first() const { return *pieces.front().demand; }
  const DemandModel& at(double minute) const;
  bool changes() const { return pieces.size() > 1; }
};

// "LEVEL" or "MIN:LEVEL,MIN:LEVEL,..." (pieces separated by ',' or ' '). Throws InputError
// naming the piece for a bad minute, an unknown level (listing the known), a first piece
// after minute 0 or starts that do not increase.
DemandSchedule parse_demand_schedule(const std::string& text, const Scenario& scenario);

// The episode's taxis and requests, epoch k's requests from the piece of minute k*epoch_s/60.
// For a one-piece schedule, the same draw as draw_episode(scenario, demand, seed).
EpisodeDraw draw_episode(const Scenario& scenario, const DemandSchedule& schedule, uint64_t seed);

}  // namespace fleetplay
