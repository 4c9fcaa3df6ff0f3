#include "policy/greedy.h"

namespace fleetplay {

Control GreedyPolicy::control_for(const StreetGraph& g, const State& state, int l, const Control* earlier) {
  const Agent& a = state.agents[l];
  if (!a.available()) return Control::stay();
  const int32_t* dist = g.distance_row(a.node);
  const Request* requests = state.outstanding.data();
  const size_t n = state.outstanding.size();
  // One pass, without early exit: the requests waiting here are counted, the nearest other
  // one kept. Keys are distance - 1 unsigned, so the 0 of a request here never wins and one
  // compare tests 0 < d < best_d; strict: the older request wins ties.
  int best = -1;
  uint32_t best_key = static_cast<uint32_t>(StreetGraph::kUnreachable) - 1u;
  int at_node = 0;
  for (size_t i = 0; i < n; ++i) {
    const int32_t p = requests[i].pickup;
    at_node += p == a.node;
    const uint32_t key = static_cast<uint32_t>(dist[p]) - 1u;
    if (key < best_key) {
      best_key = key;
      best = static_cast<int>(i);
    }
  }
  // can_board() without its second scan; the earlier taxis' boardings counted only when one waits here.
  if (at_node > 0 && at_node > PlanningModel::boarded_before(state, l, earlier)) return Control::pickup();
  if (best < 0) return Control::stay();
  return move_toward(g, a, requests[best].pickup);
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

}  // namespace fleetplay
