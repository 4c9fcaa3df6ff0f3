#pragma once
// A state a policy meets in its own episodes: training data for the GNN where random states
// do not reach (DAgger, Ross, Gordon & Bagnell 2011). A network trained on random states
// alone (a request or two waiting) falls behind in long runs, requests pile up, and it then
// decides in states unlike any it was trained on: on the Mission cut over 7.5 simulated
// hours its taxis stood parked most of the time while requests waited for hours. Labelling
// the states the network itself visits teaches it those.
#include <cstdint>

#include "model/state.h"
#include "policy/policy.h"
#include "scenario/scenario.h"
#include "util/rng.h"

namespace fleetplay {

// The state at a decision epoch k uniform in [0, scenario.horizon) of a model-world episode
// of `demand` under `visitor` (its draw and seed from `rng`, so the state depends only on
// rng's state). Costs k of the visitor's decisions.
State visited_state(const Scenario& scenario, const DemandModel& demand, Policy& visitor, Rng& rng);

}  // namespace fleetplay
