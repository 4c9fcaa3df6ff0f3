#pragma once
// Two-step stochastic optimisation (the paper's TSS baseline, after Lowalekar et al. 2018):
// each epoch, available taxis are assigned to outstanding requests by a two-stage
// sample-average program: the first stage assigns taxis to the current requests, the second
// stage, for each of S sampled next-epoch request sets, assigns the taxis left free to the
// sampled requests. Cost of an assignment is the taxi's travel time to the pickup (plus one
// epoch for next-epoch requests); a request left unassigned costs P = (m + 1)(D + 1), D the
// graph's diameter, so no current request is left while a taxi is free and the samples
// decide which taxis serve now and which stay for where demand is likely next. The
// program is an exact MILP (CBC); with S = 0 it is the instantaneous assignment. CBC gets
// tss.time_limit_s per decision; a decision without any solution by then is made by greedy
// instead, said once on stderr and counted (fallbacks()).
#include "policy/policy.h"
#include "policy/greedy.h"

namespace fleetplay {

class TssPolicy : public Policy {
 public:
  TssPolicy(const PolicyEnv& env, int samples, double time_limit_s = 30);
  void begin_episode(const State& initial) override { fallbacks_ = 0; }
  void decide(const State& state, Rng& rng, Controls& out) override;
  int fallbacks() const override { return fallbacks_; }
  // Travel-time total of the last first-stage assignment and how many requests it served.
  int64_t last_first_stage_cost() const { return last_cost_; }
  int last_matched() const { return last_matched_; }

 private:
  const PlanningModel* model_;
  const DemandModel* demand_;
  int samples_;
  double time_limit_s_;
  int64_t penalty_;
  int fallbacks_ = 0;
  bool warned_ = false;
  GreedyPolicy greedy_;
  int64_t last_cost_ = 0;
  int last_matched_ = 0;
};

}  // namespace fleetplay
