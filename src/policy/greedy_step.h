#pragma once
// One step of the planning model under the greedy base policy, fused: each agent's greedy
// control decided and carried out in one pass over the agents, without a controls vector,
// a virtual call or a second search for the request a taxi boards. The rollout's lookahead
// over greedy spends nearly all its time here (the paper's default-grid tables).
//
// To the bit the same as GreedyPolicy::decide_all followed by PlanningModel::step: greedy
// decides on the state before the step, so the requests the agents board are erased only
// after the loop (a later agent still heads for one boarded now, as greedy would), and a
// taxi boards the first request at its junction that the earlier taxis there do not.
#include <cstdint>
#include <vector>

#include "model/planning_model.h"

namespace fleetplay {

// Whether greedy_step covers `model`: a graph without turns (greedy's moves need no street
// a taxi came by) and no maximum wait.
inline bool greedy_step_covers(const PlanningModel& model) {
  return !model.graph().streets_matter() && !model.abandonment().on();
}

// The step; returns its stage cost. `boarded`: scratch, kept by the caller so that the step
// allocates nothing once it has grown.
int greedy_step(const PlanningModel& model, State& state, const Request* arrivals, int num_arrivals,
                std::vector<int32_t>& boarded);

}  // namespace fleetplay
