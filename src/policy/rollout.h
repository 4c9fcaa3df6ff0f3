#pragma once
// One-agent-at-a-time rollout (Sec. III-A, Eq. 2). For agents l = 1..m in turn, each
// control u of U^l(x_k) is scored by the Monte-Carlo estimate of
//   g_k(x_k, u_bar) + sum_{i=1..t} g_{k+i}(base policy) + the truncation cost,
// with u_bar = (chosen u^1..u^{l-1}, u, base mu^{l+1..m}(x_k)), and the minimiser is kept
// (policy/significance_gate.h). The lookahead stops at the horizon N (then untruncated).
// Every candidate is scored on the same sampled futures (common random numbers); costs are
// integers and samples are split over threads in fixed blocks, so a decision is the same for
// any thread count. docs/design.md ("Rollout's hot path") says how the lookahead saves work
// without changing any Q-factor: futures without requests run once, trajectories stop when
// nothing waits, and a batching base policy (the GNN) runs over a tree of shared futures
// (rollout_tree.cc).
#include <cstdint>
#include <memory>
#include <vector>

#include "policy/base_policy.h"
#include "policy/lookahead_scenarios.h"
#include "policy/policy.h"
#include "policy/rollout_options.h"
#include "policy/truncation_cost.h"
#include "util/thread_pool.h"

namespace fleetplay {

struct RolloutStats {
  int64_t trajectories = 0;
  int64_t steps = 0;       // model steps simulated
  int64_t decided = 0;     // agents that had more than one candidate
  int64_t deviations = 0;  // of them, those given another control than the base policy's
  int64_t held = 0;        // of them, those the significance gate kept on the base control
};

class RolloutPolicy : public Policy {
 public:
  // options.base names the base policy; `base` is it, built.
  RolloutPolicy(const PolicyEnv& env, const RolloutOptions& options, const BasePolicy& base);
  void decide(const State& state, Rng& rng, Controls& out) override;
  const RolloutStats& stats() const { return stats_; }
  const RolloutOptions& options() const { return options_; }
  // t over this env's epochs (RolloutOptions::steps_for).
  int lookahead_steps() const { return lookahead_; }
  // Q-factor estimates (total over samples) of the last agent optimised, for tests.
  const std::vector<int64_t>& last_q() const { return q_; }
  // Per candidate: the sum over samples of (its cost - the base control's cost)^2, for tests.
  const std::vector<int64_t>& last_sq() const { return sq_; }
  const Controls& last_candidates() const { return candidates_; }
  // The base policy's controls mu(x) of the last decision (the later agents' controls each
  // agent was scored against; training data records them).
  const Controls& last_base() const { return mu_; }

 private:
  // A node of the tree of shared futures (build_prefix_tree).
  struct PrefixNode {
    int32_t parent;     // node of the level before
    int32_t rep;        // one of its samples (all have the same arrivals so far)
    int64_t count;      // how many samples it stands for
    bool empty_after;   // none of them has an arrival from this level's step on
  };
  struct alignas(64) Worker {
    std::unique_ptr<BasePolicy> base;  // this thread's copy
    std::unique_ptr<BasePolicy> tail;  // greedy, for the steps after options_.gnn_steps
    TruncationCost truncation;
    std::vector<State> states, next_states;  // one per node of a level (one trajectory when sequential)
    std::vector<const State*> views;
    int64_t futures_of = -1;       // the futures_drawn_ that active, weight and levels are of
    std::vector<int32_t> active;   // samples with something to score
    std::vector<int64_t> weight;   // per active sample: how many samples it stands for
    std::vector<std::vector<PrefixNode>> levels;
    std::vector<int32_t> order, node_of, next_node_of, live;
    std::vector<uint8_t> alive, next_alive;
    Controls first, controls;
    std::vector<int32_t> boarded;  // greedy_step's scratch
    std::vector<int64_t> q, sq;
    std::vector<int64_t> path, next_path, leaf0;  // score_tree: cost so far per node, leaves' of candidate 0
    // The last scored agent's trajectory costs: per active sample (score_sequential) or per
    // leaf (score_tree, with squares) times its `cost_stride` candidates, and per candidate
    // the total (score_tree). The next agent's candidate 0 has the same trajectories.
    std::vector<int64_t> costs, next_costs, totals;
    int cost_stride = 0;
    int64_t steps = 0;
  };
  // Whether rollout may give agent l another control than the base's at x.
  bool may_decide(const State& x, int l) const;
  // selected_: the agents this decision re-decides (options_.agents).
  void select_agents(const State& x);
  void score(const State& x, int agent, int steps, bool truncated);
  // Who decides step i (>= 1) of the lookahead.
  BasePolicy& base_at(Worker& wk, int i) const {
    return options_.gnn_steps >= 0 && i > options_.gnn_steps ? *wk.tail : *wk.base;
  }
  void score_sequential(Worker& wk, const State& x, int agent, int steps, bool truncated, int64_t* sums,
                        int64_t* squares);
  // rollout_tree.cc
  void build_prefix_tree(Worker& wk, int steps) const;
  void score_tree(Worker& wk, const State& x, int agent, int steps, bool truncated, int64_t* sums,
                  int64_t* squares);

  const PlanningModel* model_;
  const DemandModel* demand_;
  int horizon_;
  RolloutOptions options_;
  int lookahead_;  // t over this env's epochs (RolloutOptions::steps_for)
  std::unique_ptr<ThreadPool> pool_;
  std::unique_ptr<BasePolicy> base_;
  std::vector<Worker> workers_;
  Controls mu_;                // the base policy's controls at the decision's state
  std::vector<int64_t> q_;     // per candidate of the agent scored last: total over samples
  std::vector<int64_t> sq_;    // per candidate: sum of squared differences to candidate 0's cost (deviate_z)
  LookaheadScenarios futures_;
  int64_t futures_drawn_ = 0;  // counts decide()'s draws of futures_
  Controls chosen_, candidates_;
  std::vector<uint8_t> selected_;  // per agent: decided by rollout this decision
  std::vector<int> ranked_;        // select_agents' scratch
  std::vector<int32_t> nearest_;
  // Of the agent scored last in this decision: the index of the candidate it was given, -1
  // before the first. The next agent's candidate 0 (its base control, the later agents on
  // theirs, the earlier ones as chosen) is that candidate's control vector, so its costs on
  // the same futures are carried instead of simulated again.
  int carried_ = -1;
  RolloutStats stats_;
};

}  // namespace fleetplay
