#pragma once
// The oracle (Sec. IV-F): knowing every request of the episode in advance (arrival epoch,
// pickup, dropoff), the minimum total wait over the horizon, a lower bound for every policy.
//
// Solved exactly as a MILP on the time-expanded street graph: taxis are units of flow from
// their start (node, epoch 0) through arcs "stay", "move along an edge" (its epochs) and
// "serve request j at epoch t" (from (rho_j, t) to (delta_j, t + 1 + d_j), for
// a_j + 1 <= t <= N - 1), with each request served at most once. Minimising
//   sum_j (N - a_j) - sum_{served at t} (N - t)
// is the total wait (served: t - a_j; never served: N - a_j). The network LP is nearly
// integral, so CBC proves optimality quickly on the paper's maps; if the time limit stops it,
// the plan of the best solution is executed and the bound and gap are reported.
#include <string>
#include <vector>

#include "policy/policy.h"

namespace fleetplay {

struct OraclePlan {
  bool optimal = false;
  double objective = 0;  // total wait in epochs of the plan
  double bound = 0;      // proven lower bound
  // controls[t][l]: taxi l's control in epoch t (ignored while it is busy).
  std::vector<Controls> controls;
};

// Plans the episode for taxis starting at `starts` and the given arrivals.
OraclePlan plan_oracle(const StreetGraph& g, const std::vector<int32_t>& starts,
                       const std::vector<std::vector<Request>>& arrivals, int horizon, double time_limit_s);

class OraclePolicy : public Policy {
 public:
  OraclePolicy(const PolicyEnv& env, double time_limit_s)
      : model_(env.model), horizon_(env.horizon), time_limit_s_(time_limit_s) {}
  bool wants_foresight() const override { return true; }
  void set_foresight(const EpisodeForesight& future) override { future_ = future; }
  void begin_episode(const State& initial) override;
  void decide(const State& state, Rng& rng, Controls& out) override;
  const OraclePlan& plan() const { return plan_; }

 private:
  const PlanningModel* model_;
  int horizon_;
  double time_limit_s_;
  EpisodeForesight future_;
  State initial_;
  bool planned_ = false;
  OraclePlan plan_;
};

}  // namespace fleetplay
