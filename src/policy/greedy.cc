#include "policy/greedy.h"

namespace fleetplay {

Control GreedyPolicy::control_for(const StreetGraph& g, const State& state, int l, int boarded_here) {
  const Agent& a = state.agents[l];
  if (!a.available()) return Control::stay();
  const int32_t* dist = g.distance_row(a.node);
  int best = -1;
  int32_t best_d = StreetGraph::kUnreachable;
  int at_node = 0;
  for (size_t i = 0; i < state.outstanding.size(); ++i) {
    const int32_t p = state.outstanding[i].pickup;
    if (p == a.node && at_node++ >= boarded_here) return Control::pickup();
    const int32_t d = dist[p];
    if (d > 0 && d < best_d) {  // strict: the older request wins ties
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return Control::stay();
  return move_toward(g, a, state.outstanding[best].pickup);
}

void GreedyPolicy::decide_all(const StreetGraph& g, const State& state, Control* out) {
  const int m = static_cast<int>(state.agents.size());
  for (int l = 0; l < m; ++l) {
    int boarded_here = 0;
    if (state.agents[l].available())
      for (int j = 0; j < l; ++j)
        if (out[j].type == ControlType::kPickup && state.agents[j].node == state.agents[l].node)
          ++boarded_here;
    out[l] = control_for(g, state, l, boarded_here);
  }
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

}  // namespace fleetplay
