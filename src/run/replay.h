#pragma once
// Replaying real trips as requests instead of sampling them: the trips whose pickup lies
// in the map and whose request time falls in [start, start + horizon) arrive in their
// epoch. A trip whose dropoff lies outside the map rides to the map node nearest to its
// real dropoff (where it leaves the map towards its destination). Taxis start at random
// nodes drawn from the seed, as in sampled episodes.
#include <string>
#include <vector>

#include "demand/trip.h"
#include "run/episode.h"

namespace fleetplay {

EpisodeDraw replay_draw(const Scenario& scenario, const std::vector<Trip>& trips, double start_s, uint64_t seed);

// SUMO's route-file form of an episode: the taxis (parked where they start) and every
// request as a person with a taxi ride, for SUMO alone (`sumo -r FILE`) to serve with its
// own dispatcher. `vtype` must be defined by an additional file.
void write_sumo_routes(const std::string& path, const Scenario& scenario, const EpisodeDraw& draw,
                       const std::string& vtype);

}  // namespace fleetplay
