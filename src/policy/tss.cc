#include "policy/tss.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/arrivals.h"
#include "policy/milp.h"

namespace fleetplay {

TssPolicy::TssPolicy(const PolicyEnv& env, int samples, double time_limit_s)
    : model_(env.model), demand_(env.demand), samples_(samples), time_limit_s_(time_limit_s), greedy_(*env.model) {
  const StreetGraph& g = model_->graph();
  int32_t diameter = 0;
  for (int i = 0; i < g.num_nodes(); ++i)
    for (int j = 0; j < g.num_nodes(); ++j) diameter = std::max(diameter, g.distance(i, j));
  penalty_ = diameter + 1;  // times (m + 1) per decision
}

void TssPolicy::decide(const State& state, Rng& rng, Controls& out) {
  const StreetGraph& g = model_->graph();
  const int m = static_cast<int>(state.agents.size());
  out.assign(m, Control::stay());
  last_cost_ = 0;
  last_matched_ = 0;
  std::vector<int> taxis;
  for (int l = 0; l < m; ++l)
    if (state.agents[l].available()) taxis.push_back(l);
  const int f = static_cast<int>(taxis.size()), r = static_cast<int>(state.outstanding.size());
  if (f == 0 || r == 0) return;
  const double unassigned = static_cast<double>((m + 1) * penalty_);

  Milp milp;
  // First stage: x[t][q] taxi t -> current request q; u[q] unassigned.
  std::vector<std::vector<int>> x(f, std::vector<int>(r));
  std::vector<std::vector<int>> taxi_rows(f);  // columns using taxi t in the first stage
  for (int q = 0; q < r; ++q) {
    std::vector<int> cols;
    for (int t = 0; t < f; ++t) {
      x[t][q] = milp.add_column(0, 1, g.distance(state.agents[taxis[t]].node, state.outstanding[q].pickup), true);
      cols.push_back(x[t][q]);
      taxi_rows[t].push_back(x[t][q]);
    }
    cols.push_back(milp.add_column(0, 1, unassigned, true));
    milp.add_row(cols, std::vector<double>(cols.size(), 1.0), 1, 1);
  }
  // Second stage, per sample: y taxi t -> sampled request k, weight 1/S.
  std::vector<Request> sample;
  const double w = samples_ > 0 ? 1.0 / samples_ : 0.0;
  for (int s = 0; s < samples_; ++s) {
    sample.clear();
    sample_arrivals(*demand_, rng, sample);
    if (sample.empty()) continue;
    std::vector<std::vector<int>> per_taxi(f);
    for (const Request& k : sample) {
      std::vector<int> cols;
      for (int t = 0; t < f; ++t) {
        const int c = milp.add_column(0, 1, w * (1 + g.distance(state.agents[taxis[t]].node, k.pickup)), false);
        cols.push_back(c);
        per_taxi[t].push_back(c);
      }
      cols.push_back(milp.add_column(0, 1, w * unassigned, false));
      milp.add_row(cols, std::vector<double>(cols.size(), 1.0), 1, 1);
    }
    // A taxi serves a current request or one sampled request, not both.
    for (int t = 0; t < f; ++t) {
      std::vector<int> cols = taxi_rows[t];
      cols.insert(cols.end(), per_taxi[t].begin(), per_taxi[t].end());
      milp.add_row(cols, std::vector<double>(cols.size(), 1.0), 0, 1);
    }
  }
  for (int t = 0; t < f; ++t) milp.add_row(taxi_rows[t], std::vector<double>(r, 1.0), 0, 1);
  const Milp::Result result = milp.minimize(time_limit_s_);
  if (!result.feasible) {
    ++fallbacks_;
    if (!warned_) {
      std::fprintf(stderr, "fleetplay: warning: tss found no assignment within %g s at epoch %d (%d requests, %d free "
                   "taxis, %d samples); greedy decides such epochs instead (counted as fallbacks)\n", time_limit_s_,
                   state.time, r, f, samples_);
      warned_ = true;
    }
    greedy_.decide(state, rng, out);
    return;
  }
  for (int t = 0; t < f; ++t)
    for (int q = 0; q < r; ++q)
      if (result.values[x[t][q]] > 0.5) {
        const int l = taxis[t];
        const Request& req = state.outstanding[q];
        const int32_t node = state.agents[l].node;
        out[l] = node == req.pickup ? Control::pickup(req.id) : move_toward(g, state.agents[l], req.pickup);
        last_cost_ += g.distance(node, req.pickup);
        ++last_matched_;
      }
}

}  // namespace fleetplay
