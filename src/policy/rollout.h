#pragma once
// One-agent-at-a-time rollout (Sec. III-A, Eq. 2). For agents l = 1..m in turn, each
// control u of U^l(x_k) is scored by the Monte-Carlo estimate of
//   g_k(x_k, u_bar) + sum_{i=1..t} g_{k+i}(base policy) + |r| at truncation,
// with u_bar = (chosen u^1..u^{l-1}, u, base mu^{l+1..m}(x_k)), and the minimiser is kept.
// The lookahead stops at the horizon N (then without terminal cost).
//
// The base policy is any policy that can serve as one (rollout.base); the futures are
// independent demand draws or certainty-equivalent ones (rollout.futures, Sec. IV-H).
// `rollout-ce` is the preset auction base + certainty-equivalent futures + 2000 samples
// (futures=auto: stochastic when the lookahead covers under 10 minutes, world sumo's 8-s epochs).
// All candidates are scored on the same sampled futures (common random numbers). A base
// policy's controls depend on the state alone (greedy, auction, the GNN), so the samples
// without any request in the lookahead (most of them at low demand: 57% at 3 requests an
// hour and t = 10) all give one trajectory per candidate: it is run once and counted for
// each. A trajectory stops once nothing waits and nothing more arrives (its later costs
// are 0). Both leave every Q-factor exactly as if each sample had run in full. Samples
// are split over threads in fixed blocks and costs are integers, so the decision is the
// same for any thread count. A base policy that prefers batches (the GNN) is run over a tree
// of the thread's futures: samples whose arrivals agree up to step i share their state
// before it, so the base policy decides once per distinct state, all of a level in one
// batched call (at 9 requests an hour and t = 10, ~half the states of a sample-by-sample
// lookahead). A base policy that prefers batches of 1 (greedy, auction) has its
// trajectories run one after another instead: for it the tree's state copies cost more
// than they save.
//
// A second base policy (`greedy_samples` > 0 adds greedy beside online play's GNN) makes
// this rollout with multiple base heuristics (Bertsekas' "superheuristic", "Rollout, Policy
// Iteration, and Distributed Reinforcement Learning", 2020): each candidate is scored over
// each base (the later agents and the lookahead following that base, on the first samples of
// the same futures) and ranked by the lower of its mean Q-factors. With exact Q-factors (a
// deterministic problem) that improves on each of the bases, not only on the first.
//
// A significance gate (`deviate_z` > 0) keeps the base control unless a candidate beats it
// by more than z standard errors of their paired difference over the same futures. The
// argmin over sampled Q-factors is biased towards candidates whose noise happened to be low
// (the winner's curse); where the true differences are small (an idle taxi's moves, SUMO's
// 8-s epochs) every such deviation moves the taxi off its base policy's course for nothing.
// With exact Q-factors (zero variance) the gate is the plain argmin.
//
// `base_steps` (online play's gnn_steps) hands the lookahead from the base policy to greedy
// after that many steps: the candidates and the later agents of this stage still follow the
// base, and the GNN's cost (hundreds of greedy steps a step) is paid for the first steps only.
//
// `stops` = base keeps "stay" out of the candidates of a taxi the base policy sends on (to a
// neighbour or a pickup): rollout may send it elsewhere, not stop it. In SUMO a stop is a
// parking manoeuvre and a merge back into the traffic, which the planning model does not
// charge (a stay there costs one epoch); over SUMO's 8-s epochs near-ties made rollout stop
// taxis on their way hundreds of times an hour (Bologna, BENCHMARKS.md "Stops the plan does
// not charge").
#include <cstdint>
#include <memory>
#include <vector>

#include "policy/base_policy.h"
#include "policy/lookahead_scenarios.h"
#include "policy/policy.h"
#include "util/thread_pool.h"

namespace fleetplay {

// The cost charged when the lookahead is truncated: the paper's |r| (each outstanding request
// waits one more epoch), or `nearest`: each outstanding request waits one epoch plus the time
// its nearest taxi needs to reach it (free after its trip or street, then the shortest path).
// |r| is blind to a request no taxi reaches within the lookahead, so with short epochs
// (SUMO's 8 s: 88 s ahead) rollout leaves far requests waiting (Bologna: 3x greedy's wait in
// some episodes); with the paper's one-minute epochs the lookahead reaches nearly all of them.
// `queue` serves the outstanding requests oldest first, each by the taxi that reaches it
// first, that taxi then busy with the trip: nearest's estimate when the fleet keeps up, but
// when requests outnumber the free taxis (high demand) the later ones wait for a taxi's trip
// to end instead of all counting on the same nearest taxi. Nearest made rollout in Bologna's
// traffic hold free taxis while requests waited (their nearest taxi "would" come for all of
// them); queue, the `auto` choice for a short lookahead, cut its wait by a third at medium and
// high demand (BENCHMARKS.md, "A truncation cost that queues").
// `soonest` serves them as a dispatcher without regard to age would: repeatedly the waiting
// request and taxi that can meet soonest, that taxi then busy with the trip.
enum class TerminalCost { kCount, kNearest, kQueue, kSoonest };

struct RolloutOptions {
  int samples = 5000;
  int lookahead = 10;  // t, base-policy steps after the first
  int threads = 1;
  bool certainty_equivalent = false;
  TerminalCost terminal = TerminalCost::kCount;
  int second_samples = 0;  // trajectories per candidate over the second base policy, if any
  double deviate_z = 0;    // > 0: leave the base control only when better by z standard errors
  // false: a free taxi is stopped only where the base policy stops it (rollout.stops=base).
  bool stop_any = true;
  // >= 0: the base policy decides the first base_steps steps of the lookahead and greedy the
  // rest (online play's gnn_steps);
  // -1: the base policy decides every step.
  int base_steps = -1;
};

struct RolloutStats {
  int64_t trajectories = 0;
  int64_t steps = 0;  // model steps simulated
  int64_t decided = 0;     // agents that had more than one candidate
  int64_t deviations = 0;  // of them, those given another control than the base policy's
  int64_t held = 0;        // of them, those the significance gate kept on the base control
};

class RolloutPolicy : public Policy {
 public:
  // `second`: a second base policy, scored with options.second_samples (> 0) trajectories.
  RolloutPolicy(const PolicyEnv& env, const RolloutOptions& options, const BasePolicy& base,
                const BasePolicy* second = nullptr);
  void decide(const State& state, Rng& rng, Controls& out) override;
  const RolloutStats& stats() const { return stats_; }
  // Q-factor estimates (total over samples) of the last agent optimised, over the first base
  // policy (base 1: the second), for tests.
  const std::vector<int64_t>& last_q(int base = 0) const { return lookaheads_[base].q; }
  // Per candidate: the sum over samples of (its cost - the base control's cost)^2, for tests.
  const std::vector<int64_t>& last_sq(int base = 0) const { return lookaheads_[base].sq; }
  const Controls& last_candidates() const { return candidates_; }
  // The base policy's controls mu(x) of the last decision (the later agents' controls each
  // agent was scored against; training data records them).
  const Controls& last_base() const { return lookaheads_[0].mu; }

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
    std::unique_ptr<BasePolicy> tail;  // greedy, for the steps after options_.base_steps
    std::vector<State> states, next_states;  // one per node of a level (one trajectory when sequential)
    std::vector<const State*> views;
    int64_t futures_of = -1;       // the futures_drawn_ that active, weight and levels are of
    std::vector<int32_t> active;   // samples with something to score
    std::vector<int64_t> weight;   // per active sample: how many samples it stands for
    std::vector<std::vector<PrefixNode>> levels;
    std::vector<int32_t> order, node_of, next_node_of, live;
    std::vector<uint8_t> alive, next_alive;
    Controls first, controls;
    std::vector<int64_t> q, sq;
    std::vector<int64_t> path, next_path, leaf0;  // score_tree: cost so far per node, leaves' of candidate 0
    std::vector<int32_t> free_at, free_node;  // terminal_cost's queue: when and where each taxi is free
    std::vector<uint8_t> served;  // terminal_cost's soonest: requests already given a taxi
    int64_t steps = 0;
  };
  // The lookahead over one base policy: its samples (the first of futures_) and threads.
  struct Lookahead {
    std::unique_ptr<BasePolicy> base;
    int samples = 0;
    std::vector<Worker> workers;
    Controls mu;                // its controls at the decision's state
    std::vector<int64_t> q;     // per candidate of the agent scored last: total over samples
    std::vector<int64_t> sq;    // per candidate: sum of squared differences to candidate 0's cost (deviate_z)
  };
  void score(Lookahead& la, const State& x, int agent, int steps, bool truncated);
  // Index of the candidate with the lowest mean Q-factor over the best base (ties: the first);
  // with deviate_z, among those significantly better than candidate 0 (none: 0, and `held`).
  size_t best_candidate(bool& held) const;
  int64_t terminal_cost(const State& st, Worker& wk) const;
  int64_t soonest_cost(const State& st, Worker& wk) const;
  void serve(Worker& wk, size_t by, int64_t reach, const Request& r) const;
  // A trajectory of `sample` is finished before step i when nothing waits and nothing more
  // arrives: every later stage cost and the truncation cost are 0 whatever the controls.
  bool finished(const State& st, int sample, int i) const {
    return st.outstanding.empty() && futures_.empty_from(sample, i);
  }
  // Who decides step i (>= 1) of the lookahead.
  BasePolicy& base_at(Worker& wk, int i) const {
    return options_.base_steps >= 0 && i > options_.base_steps ? *wk.tail : *wk.base;
  }
  void score_sequential(Worker& wk, const State& x, int agent, int steps, bool truncated, int64_t* sums,
                        int64_t* squares);
  void build_prefix_tree(Worker& wk, int steps) const;
  void score_tree(Worker& wk, const State& x, int agent, int steps, bool truncated, int64_t* sums,
                  int64_t* squares);

  const PlanningModel* model_;
  const DemandModel* demand_;
  int horizon_;
  RolloutOptions options_;
  std::unique_ptr<ThreadPool> pool_;
  std::vector<Lookahead> lookaheads_;  // the first base policy's, then the second's
  LookaheadScenarios futures_;
  int64_t futures_drawn_ = 0;  // counts decide()'s draws of futures_
  Controls chosen_, candidates_;
  RolloutStats stats_;
};

}  // namespace fleetplay
