#include "policy/greedy.h"

#include "policy/greedy_step.h"

namespace fleetplay {

Control GreedyPolicy::control_for(const StreetGraph& g, const State& state, int l, const Control* earlier) {
  const Agent& a = state.agents[l];
  if (!a.available()) return Control::stay();
  const GreedyScan scan = greedy_scan(g.distance_row(a.node), a.node, state.outstanding.data(), state.outstanding.size());
  // can_board() without its second scan; the earlier taxis' boardings counted only when one waits here.
  if (scan.at_node > 0 && scan.at_node > PlanningModel::boarded_before(state, l, earlier)) return Control::pickup();
  if (scan.nearest < 0) return Control::stay();
  return move_toward(g, a, state.outstanding[scan.nearest].pickup);
}

void GreedyPolicy::decide_all(const StreetGraph& g, const State& state, Control* out) {
  const int m = static_cast<int>(state.agents.size());
  for (int l = 0; l < m; ++l) out[l] = control_for(g, state, l, out);
}

void GreedyPolicy::decide(const State& state, Rng& /*rng*/, Controls& out) {
  out.resize(state.agents.size());
  decide_all(*g_, state, out.data());
}

// The lookahead's hot call: flattened, so that greedy's scan is inlined into it.
[[gnu::flatten]] void GreedyPolicy::decide_batch(const State* const* states, int n, Rng& /*rng*/, Control* out) {
  if (n == 1) return decide_all(*g_, *states[0], out);  // the lookahead's case: no loop set-up
  for (int i = 0; i < n; ++i) {
    decide_all(*g_, *states[i], out);
    out += states[i]->agents.size();
  }
}

Policy::FusedStep GreedyPolicy::fused_step(const PlanningModel& model) const {
  return greedy_step_covers(model) ? &greedy_step : nullptr;
}

}  // namespace fleetplay
