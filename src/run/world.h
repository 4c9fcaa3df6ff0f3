#pragma once
// What moves the taxis: the planning model itself ("model", ModelWorld) or SUMO ("sumo",
// SumoWorld); run/world_registry.h has them by name. run_episode drives every world the same
// way, one epoch at a time:
//   reset(draw) -> [ observe() -> policy decides -> apply(controls) -> advance() ] x N -> finish()
#include <cstdint>
#include <string>
#include <vector>

#include "model/planning_model.h"
#include "run/episode.h"

namespace fleetplay {

class World {
 public:
  virtual ~World() = default;
  virtual std::string name() const = 0;
  // The planning model policies plan on (SUMO's may follow its current travel times).
  virtual const PlanningModel& planning_model() const = 0;
  // Starts an episode at time 0 with the draw's taxis; its requests enter epoch by epoch.
  // `seed` seeds the world's own randomness (SUMO's).
  virtual void reset(const EpisodeDraw& draw, uint64_t seed) = 0;
  // The planning state x_k of the current epoch: the taxis the controller dispatches (none
  // when the world runs its own dispatcher) and the requests waiting for them.
  virtual const State& observe() = 0;
  // Applies the controls of the taxis available in the state last observed.
  virtual void apply(const Controls& controls) = 0;
  // Advances one epoch: the epoch's new requests enter (the ones returned, ids as the world
  // numbers them) and the taxis move.
  virtual const std::vector<Request>& advance() = 0;
  // Whether the episode is over before its horizon (a SUMO scenario whose persons have all
  // arrived, and no more will come).
  virtual bool finished() const { return false; }
  // The demand policies should plan with when the world estimates it as it runs (a scenario
  // that brings no demand model: learnt from the requests seen so far); nullptr: the one the
  // run was given. The object stays the same for the world's life; its content changes.
  virtual const DemandModel* planning_demand() const { return nullptr; }
  // Ends the episode and measures it; also after a failure part-way (the episode so far).
  virtual EpisodeResult finish() = 0;
};

}  // namespace fleetplay
