#include "policy/oracle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "policy/milp.h"

namespace fleetplay {

OraclePlan plan_oracle(const StreetGraph& g, const std::vector<int32_t>& starts,
                       const std::vector<std::vector<Request>>& arrivals, int horizon, double time_limit_s,
                       int dropoff_epochs, const Abandonment& leave) {
  const int m = static_cast<int>(starts.size()), N = horizon;
  std::vector<Request> req;
  for (const auto& step : arrivals)
    for (const Request& r : step)
      if (r.arrival + 1 < N) req.push_back(r);  // one arriving in the last epoch cannot be served
  const int R = static_cast<int>(req.size());
  // The last epoch request j can be boarded in (it leaves after max_wait epochs), and what it
  // costs never boarded: its wait until the horizon, or until it leaves and leaving.
  auto last = [&](int j) { return leave.on() ? std::min(N - 1, req[j].arrival + leave.max_wait) : N - 1; };
  auto unserved = [&](const Request& r) {
    return leave.on() && r.arrival + leave.max_wait < N ? leave.max_wait + leave.cost : N - r.arrival;
  };
  // Chain node of request j at epoch t: first_node[j] + (t - (a_j + 1)).
  std::vector<int> first_node(R + 1, 0);
  for (int j = 0; j < R; ++j) first_node[j + 1] = first_node[j] + (last(j) - req[j].arrival);
  const int chain_nodes = first_node[R];
  auto chain = [&](int j, int t) { return first_node[j] + t - (req[j].arrival + 1); };
  const int source0 = chain_nodes, nodes = chain_nodes + m;  // then one source per taxi

  Milp milp;
  std::vector<std::vector<int>> out(nodes), in(nodes), serve_cols(R);
  struct Column {
    int kind;  // 0 travel, wait or end; 1 service
    int request, epoch;
    int head;  // node the arc leads to, -1 = the end
  };
  std::vector<Column> columns;
  auto arc = [&](int from, int to, double cost, int kind, int j, int t) {
    const int c = milp.add_column(0, 1, cost, true);
    columns.push_back({kind, j, t, to});
    out[from].push_back(c);
    if (to >= 0) in[to].push_back(c);
    return c;
  };
  // From a position at a time to the earliest boarding chance of each request.
  auto fan_out = [&](int from, int32_t node, int ready) {
    for (int k = 0; k < R; ++k) {
      const int t = std::max(req[k].arrival + 1, ready + g.distance(node, req[k].pickup));
      if (t <= last(k)) arc(from, chain(k, t), 0, 0, k, t);
    }
    arc(from, -1, 0, 0, -1, -1);  // idle to the end
  };
  for (int l = 0; l < m; ++l) fan_out(source0 + l, starts[l], 0);
  for (int j = 0; j < R; ++j)
    for (int t = req[j].arrival + 1; t <= last(j); ++t) {
      const int at = chain(j, t);
      arc(at, t + 1 <= last(j) ? chain(j, t + 1) : -1, 0, 0, -1, -1);  // wait at the pickup
      // Serving: a column into an "after serving j at t" node, which fans out. Boarded at t
      // instead of never, it costs its wait t - a_j instead of its unserved cost.
      const int after = static_cast<int>(out.size());
      out.emplace_back();
      in.emplace_back();
      serve_cols[j].push_back(arc(at, after, -static_cast<double>(unserved(req[j]) - (t - req[j].arrival)), 1, j, t));
      fan_out(after, req[j].dropoff, t + 1 + g.distance(req[j].pickup, req[j].dropoff) + dropoff_epochs);
    }
  for (int v = 0; v < static_cast<int>(out.size()); ++v) {
    std::vector<int> cols;
    std::vector<double> coef;
    for (int c : out[v]) cols.push_back(c), coef.push_back(1);
    for (int c : in[v]) cols.push_back(c), coef.push_back(-1);
    const double supply = (v >= source0 && v < nodes) ? 1 : 0;
    milp.add_row(cols, coef, supply, supply);
  }
  for (const auto& cols : serve_cols)
    if (!cols.empty()) milp.add_row(cols, std::vector<double>(cols.size(), 1.0), 0, 1);

  double unserved_total = 0;
  for (const auto& step : arrivals)
    for (const Request& r : step) unserved_total += unserved(r);
  OraclePlan plan;
  plan.services.assign(m, {});
  const Milp::Result result = milp.minimize(time_limit_s);
  plan.optimal = result.optimal;
  plan.bound = unserved_total + result.bound;
  plan.objective = unserved_total + (result.feasible ? result.objective : 0);
  if (!result.feasible) return plan;
  // Follow each taxi's unit of flow and record its boardings. Two taxis can meet at a
  // pickup (one waits on, one serves), so each arc's flow is used up as a taxi takes it:
  // otherwise both would follow the same arc and a boarding would be lost.
  std::vector<int> flow(columns.size());
  for (size_t c = 0; c < columns.size(); ++c) flow[c] = static_cast<int>(std::lround(result.values[c]));
  for (int l = 0; l < m; ++l) {
    int v = source0 + l;
    for (;;) {
      int next_col = -1;
      for (int c : out[v])
        if (flow[c] > 0) {
          next_col = c;
          --flow[c];
          break;
        }
      if (next_col < 0) break;
      const Column& col = columns[next_col];
      if (col.kind == 1) plan.services[l].push_back({req[col.request].id, req[col.request].pickup, col.epoch});
      if (col.head < 0) break;
      v = col.head;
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
    plan_ = plan_oracle(model_->graph(), starts, future_.arrivals, horizon_, time_limit_s_, model_->dropoff_epochs(),
                        model_->abandonment());
    next_service_.assign(starts.size(), 0);
    planned_ = true;
    if (!plan_.optimal)
      std::fprintf(stderr, "oracle: not proven optimal within %.0f s: plan %.0f, bound %.1f epochs (gap %.1f%%)\n",
                   time_limit_s_, plan_.objective, plan_.bound,
                   plan_.objective > 0 ? 100.0 * (plan_.objective - plan_.bound) / plan_.objective : 0.0);
  }
  const StreetGraph& g = model_->graph();
  out.assign(state.agents.size(), Control::stay());
  for (size_t l = 0; l < state.agents.size() && l < plan_.services.size(); ++l) {
    const Agent& a = state.agents[l];
    if (!a.available()) continue;
    const auto& services = plan_.services[l];
    size_t& next = next_service_[l];
    // Skip boardings that can no longer happen (another taxi took the request).
    while (next < services.size() && PlanningModel::pickup_index(state, services[next].pickup, services[next].request_id) < 0 &&
           services[next].epoch < state.time)
      ++next;
    if (next >= services.size()) continue;
    const OracleService& s = services[next];
    if (a.node != s.pickup) {
      out[l] = move_toward(g, a, s.pickup);
    } else if (state.time >= s.epoch && PlanningModel::pickup_index(state, s.pickup, s.request_id) >= 0) {
      out[l] = Control::pickup(s.request_id);
      ++next;
    }
  }
}

}  // namespace fleetplay
