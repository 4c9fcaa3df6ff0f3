#include "policy/rollout.h"

#include <algorithm>
#include <cmath>

#include "demand/demand_model.h"
#include "policy/greedy.h"
#include "policy/significance_gate.h"

namespace fleetplay {

RolloutPolicy::RolloutPolicy(const PolicyEnv& env, const RolloutOptions& options, const BasePolicy& base)
    : model_(env.model),
      demand_(env.demand),
      horizon_(env.horizon),
      options_(options),
      lookahead_(options.steps_for(env.epoch_s)) {
  pool_ = std::make_unique<ThreadPool>(std::max(1, options_.threads > 0 ? options_.threads : env.threads));
  base_ = std::make_unique<BasePolicy>(base.copy());
  base_->bind(*model_);
  workers_.resize(pool_->size());
  for (auto& w : workers_) {
    w.base = std::make_unique<BasePolicy>(base_->copy());
    if (options_.gnn_steps >= 0) {
      w.tail = std::make_unique<BasePolicy>(std::make_unique<GreedyPolicy>(*model_), "greedy");
      w.tail->bind(*model_);
    }
    w.truncation = TruncationCost(*model_, options_.terminal);
  }
}

void RolloutPolicy::decide(const State& x, Rng& rng, Controls& out) {
  const int m = static_cast<int>(x.agents.size());
  mu_.resize(m);
  base_->controls(x, mu_.data());
  chosen_ = mu_;
  out.resize(m);
  const int steps = std::min(lookahead_ + 1, horizon_ - x.time);
  const bool any_available = std::any_of(x.agents.begin(), x.agents.end(), [](const Agent& a) { return a.available(); });
  if (steps <= 0 || !any_available) {
    std::copy(chosen_.begin(), chosen_.end(), out.begin());
    return;
  }
  const bool truncated = x.time + lookahead_ + 1 < horizon_;
  if (options_.futures == Futures::kCertaintyEquivalent)
    futures_.sample_certainty_equivalent(*demand_, rng, options_.samples, steps);
  else
    futures_.sample_stochastic(*demand_, rng, options_.samples, steps);
  ++futures_drawn_;
  carried_ = -1;
  select_agents(x);

  for (int l = 0; l < m; ++l) {
    const Agent& a = x.agents[l];
    if (!selected_[l]) continue;
    candidates_.clear();
    candidates_.push_back(mu_[l]);  // the base control first: ties keep it (cost improvement)
    auto add = [&](const Control& c) {
      if (std::find(candidates_.begin(), candidates_.end(), c) == candidates_.end()) candidates_.push_back(c);
    };
    // Pickup is possible while a request at this node is left after earlier agents' boardings.
    if (mu_[l].type != ControlType::kPickup && PlanningModel::can_board(x, l, chosen_.data())) add(Control::pickup());
    if (options_.stops == Stops::kAny) add(Control::stay());  // else only as the base's own control
    const StreetGraph& g = model_->graph();
    for (int k = 0; k < g.out_degree(a.node); ++k)
      if (g.may_take(a.street, a.node, k)) add(Control::move(g.neighbour(a.node, k)));
    if (candidates_.size() == 1) continue;
    score(x, l, steps, truncated);
    bool held = false;
    const size_t best = best_candidate(q_, sq_, options_.samples, options_.deviate_z, held);
    chosen_[l] = candidates_[best];
    carried_ = static_cast<int>(best);
    ++stats_.decided;
    stats_.deviations += best != 0;
    stats_.held += held;
  }
  std::copy(chosen_.begin(), chosen_.end(), out.begin());
}

bool RolloutPolicy::may_decide(const State& x, int l) const {
  return x.agents[l].available() && !(options_.boardings == Boardings::kBase && mu_[l].type == ControlType::kPickup);
}

void RolloutPolicy::select_agents(const State& x) {
  const int m = static_cast<int>(x.agents.size());
  selected_.assign(m, 0);
  ranked_.clear();
  for (int l = 0; l < m; ++l)
    if (may_decide(x, l)) ranked_.push_back(l);
  if (options_.agents > 0 && static_cast<int>(ranked_.size()) > options_.agents) {
    // Each taxi's travel time to its nearest waiting request; the fewest first, then by index.
    const StreetGraph& g = model_->graph();
    nearest_.assign(m, INT32_MAX);
    for (int l : ranked_)
      for (const Request& r : x.outstanding) nearest_[l] = std::min(nearest_[l], g.distance(x.agents[l].node, r.pickup));
    std::stable_sort(ranked_.begin(), ranked_.end(), [&](int a, int b) { return nearest_[a] < nearest_[b]; });
    ranked_.resize(options_.agents);
  }
  for (int l : ranked_) selected_[l] = 1;
}

// Total cost over the lookahead's samples of each candidate control of `agent`: the earlier
// agents as in chosen_, the later ones as its base policy decides at x.
void RolloutPolicy::score(const State& x, int agent, int steps, bool truncated) {
  const int num_candidates = static_cast<int>(candidates_.size());
  const int samples = options_.samples;
  const int threads = pool_->size();
  const bool no_requests = x.outstanding.empty();
  pool_->run_on_all([&](int w) {
    Worker& wk = workers_[w];
    // Sums in locals, written back once: workers' counters share cache lines otherwise.
    int64_t q[64] = {0}, sq[64] = {0};
    std::vector<int64_t> q_heap(num_candidates > 64 ? 2 * num_candidates : 0, 0);
    int64_t* sums = num_candidates > 64 ? q_heap.data() : q;
    int64_t* squares = options_.deviate_z <= 0 ? nullptr : num_candidates > 64 ? q_heap.data() + num_candidates : sq;
    wk.steps = 0;
    const int batch = std::max(1, wk.base->preferred_batch());
    // This thread's samples (and their tree), once per decision: every agent's scoring uses
    // the same futures and the same x.
    if (wk.futures_of != futures_drawn_) {
      wk.futures_of = futures_drawn_;
      const int begin = static_cast<int>(static_cast<int64_t>(samples) * w / threads);
      const int end = static_cast<int>(static_cast<int64_t>(samples) * (w + 1) / threads);
      wk.active.clear();
      wk.weight.clear();
      int empty_at = -1;  // index in active of this block's first future without requests
      for (int s = begin; s < end; ++s) {
        if (!futures_.empty(s)) {
          wk.active.push_back(s);
          wk.weight.push_back(1);
        } else if (no_requests) {
          continue;  // without any request now or in this future the cost is 0 whatever the control
        } else if (empty_at >= 0) {
          ++wk.weight[empty_at];  // the same trajectories as the first empty future's: counted, not run
        } else {
          empty_at = static_cast<int>(wk.active.size());
          wk.active.push_back(s);
          wk.weight.push_back(1);
        }
      }
      if (batch > 1) build_prefix_tree(wk, steps);
    }
    wk.first = chosen_;
    std::copy(mu_.begin() + agent + 1, mu_.end(), wk.first.begin() + agent + 1);
    if (batch == 1)
      score_sequential(wk, x, agent, steps, truncated, sums, squares);
    else if (!wk.active.empty())
      score_tree(wk, x, agent, steps, truncated, sums, squares);
    wk.q.assign(sums, sums + num_candidates);
    if (squares) wk.sq.assign(squares, squares + num_candidates);
  });
  q_.assign(num_candidates, 0);
  sq_.assign(num_candidates, 0);
  for (const Worker& wk : workers_) {
    for (int c = 0; c < num_candidates; ++c) q_[c] += wk.q[c];
    if (options_.deviate_z > 0)
      for (int c = 0; c < num_candidates; ++c) sq_[c] += wk.sq[c];
    stats_.steps += wk.steps;
  }
  stats_.trajectories += static_cast<int64_t>(samples) * (num_candidates - (carried_ >= 0));
}

// A base policy without gain from batches: one trajectory at a time, its state in the first
// cache level for all its steps (stepping them together cost greedy ~10% more
// instructions, callgrind).
void RolloutPolicy::score_sequential(Worker& wk, const State& x, int agent, int steps, bool truncated,
                                     int64_t* sums, int64_t* squares) {
  const int num_candidates = static_cast<int>(candidates_.size());
  if (wk.states.empty()) wk.states.resize(1);
  State& st = wk.states[0];
  wk.controls.resize(x.agents.size());
  wk.next_costs.resize(wk.active.size() * num_candidates);
  for (size_t a = 0; a < wk.active.size(); ++a) {
    const int s = wk.active[a];
    int64_t* cost_of = wk.next_costs.data() + a * num_candidates;
    for (int c = 0; c < num_candidates; ++c) {
      int64_t cost;
      if (c == 0 && carried_ >= 0) {
        cost = wk.costs[a * wk.cost_stride + carried_];
      } else {
        wk.first[agent] = candidates_[c];
        st = x;
        cost = model_->step(st, wk.first.data(), futures_.arrivals(s, 0), futures_.count(s, 0));
        // A trajectory is finished before step i when nothing waits and nothing more arrives:
        // every later stage cost and the truncation cost are 0 whatever the controls. The
        // futures are read through pointers held out of the loop: the step's writes to the
        // state would have them reloaded every step.
        const Request* future = futures_.requests();
        const int32_t* at = futures_.offsets(s);
        const int32_t none_after = at[futures_.steps()];
        int i = 1;
        for (; i < steps && !(st.outstanding.empty() && at[i] == none_after); ++i) {
          BasePolicy& base = base_at(wk, i);
          if (const Policy::FusedStep step = base.fused_step()) {
            cost += step(*model_, st, future + at[i], at[i + 1] - at[i], wk.boarded);
            continue;
          }
          base.controls(st, wk.controls.data());
          cost += model_->step(st, wk.controls.data(), future + at[i], at[i + 1] - at[i]);
        }
        if (truncated) cost += wk.truncation(st);
        wk.steps += i;
      }
      cost_of[c] = cost;
      sums[c] += cost * wk.weight[a];
      if (squares) squares[c] += (cost - cost_of[0]) * (cost - cost_of[0]) * wk.weight[a];
    }
  }
  std::swap(wk.costs, wk.next_costs);
  wk.cost_stride = num_candidates;
}

}  // namespace fleetplay
