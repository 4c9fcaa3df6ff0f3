#include "run/episode.h"

#include "model/arrivals.h"

namespace fleetplay {

EpisodeDraw draw_episode(const Scenario& scenario, const DemandModel& demand, uint64_t seed) {
  Rng world(mix_seed(seed, 0x776f726c64ull));  // "world"
  EpisodeDraw draw;
  const int n = scenario.graph->num_nodes();
  for (int l = 0; l < scenario.taxis; ++l) draw.taxi_nodes.push_back(static_cast<int32_t>(world.below(n)));
  draw.arrivals.resize(scenario.horizon);
  int32_t next_id = 0;
  for (int k = 0; k < scenario.horizon; ++k) {
    sample_arrivals(demand, world, draw.arrivals[k]);
    for (auto& r : draw.arrivals[k]) {
      r.id = next_id++;
      r.arrival = k;
    }
  }
  return draw;
}

}  // namespace fleetplay
