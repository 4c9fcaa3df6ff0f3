#include "policy/oracle.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "policy/milp.h"

namespace fleetplay {
namespace {

struct Arc {
  int from, to;           // state indices; to = -1 is the end of the horizon
  Control control;
  int32_t request = -1;   // index into the flat request list for service arcs
};

}  // namespace

OraclePlan plan_oracle(const StreetGraph& g, const std::vector<int32_t>& starts,
                       const std::vector<std::vector<Request>>& arrivals, int horizon, double time_limit_s) {
  const int n = g.num_nodes(), m = static_cast<int>(starts.size()), N = horizon;
  std::vector<Request> requests;
  for (const auto& step : arrivals)
    for (const Request& r : step) requests.push_back(r);
  // States (v, t) a taxi can reach: min_l d(start_l, v) <= t.
  std::vector<int32_t> earliest(n, StreetGraph::kUnreachable);
  for (int32_t s : starts)
    for (int v = 0; v < n; ++v) earliest[v] = std::min(earliest[v], g.distance(s, v));
  std::vector<int> state_of(static_cast<size_t>(n) * N, -1), state_time;
  int states = 0;
  for (int t = 0; t < N; ++t)
    for (int v = 0; v < n; ++v)
      if (earliest[v] <= t) {
        state_of[static_cast<size_t>(t) * n + v] = states++;
        state_time.push_back(t);
      }
  auto state = [&](int v, int t) { return t >= N ? -1 : state_of[static_cast<size_t>(t) * n + v]; };

  std::vector<std::vector<int>> serving_node_time(static_cast<size_t>(n) * N);
  for (size_t j = 0; j < requests.size(); ++j)
    for (int t = requests[j].arrival + 1; t < N; ++t)
      serving_node_time[static_cast<size_t>(t) * n + requests[j].pickup].push_back(static_cast<int>(j));

  Milp milp;
  std::vector<Arc> arcs;
  std::vector<std::vector<int>> out_arcs(states), in_arcs(states), request_arcs(requests.size());
  std::vector<int> end_arcs;
  auto add_arc = [&](int from, int to, Control c, int32_t req, double cost) {
    const int col = milp.add_column(0, m, cost, true);
    arcs.push_back({from, to, c, req});
    out_arcs[from].push_back(col);
    if (to >= 0) in_arcs[to].push_back(col);
    else end_arcs.push_back(col);
    if (req >= 0) request_arcs[req].push_back(col);
  };
  for (int t = 0; t < N; ++t)
    for (int v = 0; v < n; ++v) {
      const int s = state(v, t);
      if (s < 0) continue;
      add_arc(s, state(v, t + 1), Control::stay(), -1, 0);
      for (int k = 0; k < g.out_degree(v); ++k) {
        const GraphEdge& e = g.edge(g.neighbour_edge(v, k));
        add_arc(s, state(e.to, t + e.epochs), Control::move(e.to), -1, 0);
      }
      for (int j : serving_node_time[static_cast<size_t>(t) * n + v]) {
        const Request& r = requests[j];
        const int done = t + 1 + g.distance(r.pickup, r.dropoff);
        add_arc(s, state(r.dropoff, done), Control::pickup(r.id), j, -static_cast<double>(N - t));
      }
    }
  // Flow conservation: supply at the starts, the end of the horizon absorbs all taxis.
  std::vector<int> supply(states, 0);
  for (int32_t s : starts) ++supply[state(s, 0)];
  for (int s = 0; s < states; ++s) {
    std::vector<int> cols;
    std::vector<double> coef;
    for (int c : out_arcs[s]) cols.push_back(c), coef.push_back(1);
    for (int c : in_arcs[s]) cols.push_back(c), coef.push_back(-1);
    milp.add_row(cols, coef, supply[s], supply[s]);
  }
  for (const auto& cols : request_arcs)
    if (!cols.empty()) milp.add_row(cols, std::vector<double>(cols.size(), 1.0), 0, 1);

  double unserved_total = 0;
  for (const Request& r : requests) unserved_total += N - r.arrival;
  OraclePlan plan;
  plan.controls.assign(N, Controls(m, Control::stay()));
  const Milp::Result result = milp.minimize(time_limit_s);
  plan.optimal = result.optimal;
  plan.bound = unserved_total + result.bound;
  if (!result.feasible) {
    plan.objective = unserved_total;
    return plan;
  }
  plan.objective = unserved_total + result.objective;
  // Decompose the flow into one path per taxi.
  std::vector<int> flow(arcs.size());
  for (size_t a = 0; a < arcs.size(); ++a) flow[a] = static_cast<int>(std::lround(result.values[a]));
  for (int l = 0; l < m; ++l) {
    int s = state(starts[l], 0), t = 0;
    while (s >= 0 && t < N) {
      int chosen = -1;
      for (int c : out_arcs[s])
        if (flow[c] > 0) {
          chosen = c;
          break;
        }
      if (chosen < 0) break;
      --flow[chosen];
      plan.controls[t][l] = arcs[chosen].control;
      s = arcs[chosen].to;
      if (s >= 0) t = state_time[s];
    }
  }
  return plan;
}

void OraclePolicy::begin_episode(const State& initial) {
  initial_ = initial;
  planned_ = false;
}

void OraclePolicy::decide(const State& state, Rng& /*rng*/, Controls& out) {
  if (!planned_) {
    std::vector<int32_t> starts;
    for (const Agent& a : initial_.agents) starts.push_back(a.node);
    plan_ = plan_oracle(model_->graph(), starts, future_.arrivals, horizon_, time_limit_s_);
    planned_ = true;
    if (!plan_.optimal)
      std::fprintf(stderr, "oracle: not proven optimal within %.0f s: plan %.0f, bound %.1f epochs (gap %.1f%%)\n",
                   time_limit_s_, plan_.objective, plan_.bound,
                   plan_.objective > 0 ? 100.0 * (plan_.objective - plan_.bound) / plan_.objective : 0.0);
  }
  out.assign(state.agents.size(), Control::stay());
  if (state.time < static_cast<int>(plan_.controls.size())) out = plan_.controls[state.time];
}

}  // namespace fleetplay
