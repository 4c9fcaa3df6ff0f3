#include "policy/rollout.h"

#include <algorithm>

#include "demand/demand_model.h"

namespace fleetplay {

RolloutPolicy::RolloutPolicy(const PolicyEnv& env, const RolloutOptions& options,
                             const BasePolicy& base)
    : model_(env.model), demand_(env.demand), horizon_(env.horizon), options_(options),
      base_(std::make_unique<BasePolicy>(base.copy())) {
  options_.threads = std::max(1, options_.threads);
  pool_ = std::make_unique<ThreadPool>(options_.threads);
  workers_.resize(pool_->size());
  for (auto& w : workers_) w.base = std::make_unique<BasePolicy>(base.copy());
}

void RolloutPolicy::decide(const State& x, Rng& rng, Controls& out) {
  const int m = static_cast<int>(x.agents.size());
  mu_.resize(m);
  base_->controls(x, mu_.data());
  chosen_ = mu_;
  out.resize(m);
  const int steps = std::min(options_.lookahead + 1, horizon_ - x.time);
  const bool any_available = std::any_of(x.agents.begin(), x.agents.end(), [](const Agent& a) { return a.available(); });
  if (steps <= 0 || !any_available) {
    std::copy(chosen_.begin(), chosen_.end(), out.begin());
    return;
  }
  const bool truncated = x.time + options_.lookahead + 1 < horizon_;
  if (options_.certainty_equivalent)
    futures_.sample_certainty_equivalent(*demand_, rng, options_.samples, steps);
  else
    futures_.sample_stochastic(*demand_, rng, options_.samples, steps);

  for (int l = 0; l < m; ++l) {
    const Agent& a = x.agents[l];
    if (!a.available()) continue;
    candidates_.clear();
    candidates_.push_back(mu_[l]);  // the base control first: ties keep it (cost improvement)
    auto add = [&](const Control& c) {
      if (std::find(candidates_.begin(), candidates_.end(), c) == candidates_.end()) candidates_.push_back(c);
    };
    // Pickup is possible while a request at this node is left after earlier agents' boardings.
    if (mu_[l].type != ControlType::kPickup && PlanningModel::can_board(x, l, chosen_.data())) add(Control::pickup());
    add(Control::stay());
    const StreetGraph& g = model_->graph();
    for (const int32_t* n = g.neighbours_begin(a.node); n != g.neighbours_end(a.node); ++n) add(Control::move(*n));
    if (candidates_.size() == 1) continue;
    score(x, l, steps, truncated);
    size_t best = 0;
    for (size_t c = 1; c < candidates_.size(); ++c)
      if (last_q_[c] < last_q_[best]) best = c;
    chosen_[l] = candidates_[best];
  }
  std::copy(chosen_.begin(), chosen_.end(), out.begin());
}

// Total cost over all samples of each candidate control of `agent`, others as in chosen_.
void RolloutPolicy::score(const State& x, int agent, int steps, bool truncated) {
  const int num_candidates = static_cast<int>(candidates_.size());
  const int samples = futures_.samples();
  const int threads = pool_->size();
  const bool no_requests = x.outstanding.empty();
  pool_->run_on_all([&](int w) {
    Worker& wk = workers_[w];
    // Sums in locals, written back once: workers' counters share cache lines otherwise.
    int64_t q[64] = {0};
    std::vector<int64_t> q_heap(num_candidates > 64 ? num_candidates : 0, 0);
    int64_t* sums = num_candidates > 64 ? q_heap.data() : q;
    wk.steps = 0;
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
    // Trajectory j is (sample active[j / candidates], candidate j % candidates).
    const int trajectories = static_cast<int>(wk.active.size()) * num_candidates;
    const int batch = std::max(1, wk.base->preferred_batch());
    wk.first = chosen_;
    if (batch == 1) {
      score_sequential(wk, x, agent, steps, truncated, sums);
    } else {
      for (int first = 0; first < trajectories; first += batch)
        score_block(wk, x, agent, steps, truncated, first, std::min(batch, trajectories - first), sums);
    }
    wk.q.assign(sums, sums + num_candidates);
  });
  last_q_.assign(num_candidates, 0);
  for (const Worker& wk : workers_) {
    for (int c = 0; c < num_candidates; ++c) last_q_[c] += wk.q[c];
    stats_.steps += wk.steps;
  }
  stats_.trajectories += static_cast<int64_t>(samples) * num_candidates;
}

// A base policy without gain from batches: one trajectory at a time, its state in the first
// cache level for all its steps (lock-step costs greedy ~10% more instructions, callgrind).
void RolloutPolicy::score_sequential(Worker& wk, const State& x, int agent, int steps, bool truncated,
                                     int64_t* sums) {
  const int num_candidates = static_cast<int>(candidates_.size());
  if (wk.states.empty()) wk.states.resize(1);
  State& st = wk.states[0];
  wk.controls.resize(x.agents.size());
  for (size_t a = 0; a < wk.active.size(); ++a)
    for (int c = 0; c < num_candidates; ++c) {
      const int s = wk.active[a];
      wk.first[agent] = candidates_[c];
      st = x;
      int64_t cost = model_->step(st, wk.first.data(), futures_.arrivals(s, 0), futures_.count(s, 0));
      int i = 1;
      for (; i < steps && !finished(st, s, i); ++i) {
        wk.base->controls(st, wk.controls.data());
        cost += model_->step(st, wk.controls.data(), futures_.arrivals(s, i), futures_.count(s, i));
      }
      if (truncated) cost += static_cast<int64_t>(st.outstanding.size());
      sums[c] += cost * wk.weight[a];
      wk.steps += i;
    }
}

// Trajectories first .. first+n-1 advanced together: the first step under the candidate's
// controls, then `steps - 1` base-policy steps, one batched call for all n per step.
void RolloutPolicy::score_block(Worker& wk, const State& x, int agent, int steps, bool truncated, int first, int n,
                                int64_t* sums) {
  const int num_candidates = static_cast<int>(candidates_.size());
  const size_t m = x.agents.size();
  if (static_cast<int>(wk.states.size()) < n) {
    wk.states.resize(n);
    wk.views.resize(n);
    wk.cost.resize(n);
    wk.sample.resize(n);
    wk.live.resize(n);
  }
  wk.controls.resize(static_cast<size_t>(n) * m);
  // Locals: the steps write through State pointers, so members of wk would be reloaded.
  State* states = wk.states.data();
  const State** views = wk.views.data();
  int64_t* cost = wk.cost.data();
  int32_t* sample = wk.sample.data();
  Control* controls = wk.controls.data();
  BasePolicy& base = *wk.base;
  const PlanningModel& model = *model_;
  for (int j = 0; j < n; ++j) {
    const int s = wk.active[(first + j) / num_candidates];
    sample[j] = s;
    wk.first[agent] = candidates_[(first + j) % num_candidates];
    states[j] = x;
    cost[j] = model.step(states[j], wk.first.data(), futures_.arrivals(s, 0), futures_.count(s, 0));
    views[j] = &states[j];
  }
  // live[0..alive): the trajectories still running; a finished one leaves the batch, so the
  // base policy (a GNN forward per agent) is asked only for the others.
  int32_t* live = wk.live.data();
  int alive = n;
  for (int j = 0; j < n; ++j) live[j] = j;
  wk.steps += n;
  for (int i = 1; i < steps; ++i) {
    int kept = 0;
    for (int r = 0; r < alive; ++r)
      if (!finished(states[live[r]], sample[live[r]], i)) live[kept++] = live[r];
    alive = kept;
    if (alive == 0) break;
    for (int r = 0; r < alive; ++r) views[r] = &states[live[r]];
    base.controls(views, alive, controls);
    for (int r = 0; r < alive; ++r) {
      const int j = live[r];
      cost[j] += model.step(states[j], controls + r * m, futures_.arrivals(sample[j], i), futures_.count(sample[j], i));
    }
    wk.steps += alive;
  }
  for (int j = 0; j < n; ++j) {
    if (truncated) cost[j] += static_cast<int64_t>(states[j].outstanding.size());
    sums[(first + j) % num_candidates] += cost[j] * wk.weight[(first + j) / num_candidates];
  }
}

}  // namespace fleetplay
