#include "run/visited_state.h"

#include "run/episode.h"
#include "run/model_world.h"
#include "run/run_episode.h"

namespace fleetplay {
namespace {

struct LastDecision : EpisodeObserver {
  State state;
  void on_decision(const State& s, const Controls&, double) override { state = s; }
};

}  // namespace

State visited_state(const Scenario& scenario, const DemandModel& demand, Policy& visitor, Rng& rng) {
  const uint64_t episode_seed = rng.next();
  const int epoch = static_cast<int>(rng.below(static_cast<uint32_t>(scenario.horizon)));
  EpisodeDraw draw = draw_episode(scenario, demand, episode_seed);
  draw.arrivals.resize(static_cast<size_t>(epoch) + 1);  // the episode ends with decision `epoch`
  ModelWorld world(scenario);
  LastDecision last;
  EpisodeOptions options;
  options.seed = episode_seed;
  options.observers.push_back(&last);
  run_episode(world, visitor, draw, options);
  return last.state;
}

}  // namespace fleetplay
