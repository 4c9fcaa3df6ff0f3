#pragma once
// Two-step stochastic optimisation (the paper's TSS baseline, after Lowalekar et al. 2018):
// each epoch, available taxis are assigned to outstanding requests by a two-stage
// sample-average program: the first stage assigns taxis to the current requests, the second
// stage, for each of S sampled next-epoch request sets, assigns the taxis left free to the
// sampled requests. Cost of an assignment is the taxi's travel time to the pickup (plus one
// epoch for next-epoch requests); a request left unassigned costs P = (m + 1)(D + 1), D the
// graph's diameter, so no current request is left while a taxi is free and the samples
// decide which taxis serve now and which stay for where demand is likely next. The
// program is an exact MILP (CBC); with S = 0 it is the instantaneous assignment.
#include "policy/policy.h"

namespace fleetplay {

class TssPolicy : public Policy {
 public:
  TssPolicy(const PolicyEnv& env, int samples);
  void decide(const State& state, Rng& rng, Controls& out) override;
  // Travel-time total of the last first-stage assignment and how many requests it served.
  int64_t last_first_stage_cost() const { return last_cost_; }
  int last_matched() const { return last_matched_; }

 private:
  const PlanningModel* model_;
  const DemandModel* demand_;
  int samples_;
  int64_t penalty_;
  int64_t last_cost_ = 0;
  int last_matched_ = 0;
};

}  // namespace fleetplay
