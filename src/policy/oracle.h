#pragma once
// The oracle (Sec. IV-F): knowing every request of the episode in advance (arrival epoch,
// pickup, dropoff), the minimum total wait over the horizon, a lower bound for every policy.
//
// Solved exactly as a MILP on a network of service events, whose size depends on the
// requests, not on the map: a taxi is a unit of flow from its start; "at rho_j in epoch t"
// nodes for a_j + 1 <= t <= N - 1 form a waiting chain per request; serving j in epoch t
// (at most once per request) leads, after the trip, to the earliest epoch it can stand at
// every other request's pickup (t + 1 + d(rho_j, delta_j) + d(delta_j, rho_k)), or to the end.
// Going to a pickup without serving it is never needed (the triangle inequality makes the
// direct way at least as early), so the network is exact. Minimising
//   sum_j (N - a_j) - sum_{j served in t} (N - t)
// is the total wait (served: t - a_j; never served: N - a_j). With a maximum wait W a request
// can be boarded only until a_j + W, and never served costs W and leaving's cost instead. The LP relaxation is solved
// first and is usually integral; otherwise CBC branches within the time limit, and if it
// stops there the best plan is executed and the bound and gap are reported.
#include <string>
#include <vector>

#include "policy/policy.h"

namespace fleetplay {

struct OracleService {
  int32_t request_id, pickup, epoch;  // board request_id at node pickup in epoch
};

struct OraclePlan {
  bool optimal = false;
  double objective = 0;  // total wait in epochs of the plan
  double bound = 0;      // proven lower bound
  // services[l]: taxi l's boardings in time order.
  std::vector<std::vector<OracleService>> services;
};

// Plans the episode for taxis starting at `starts` and the given arrivals; a taxi is free
// again dropoff_epochs after reaching each dropoff (PlanningModel::dropoff_epochs).
OraclePlan plan_oracle(const StreetGraph& g, const std::vector<int32_t>& starts,
                       const std::vector<std::vector<Request>>& arrivals, int horizon, double time_limit_s,
                       int dropoff_epochs = 0, const Abandonment& leave = {});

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
  std::vector<size_t> next_service_;
};

}  // namespace fleetplay
