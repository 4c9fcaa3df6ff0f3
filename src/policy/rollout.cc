#include "policy/rollout.h"

#include <algorithm>

#include "demand/demand_model.h"

namespace fleetplay {

RolloutPolicy::RolloutPolicy(const PolicyEnv& env, const RolloutOptions& options,
                             std::unique_ptr<BaseHeuristic> base)
    : model_(env.model), demand_(env.demand), horizon_(env.horizon), options_(options), base_(std::move(base)) {
  options_.threads = std::max(1, options_.threads);
  pool_ = std::make_unique<ThreadPool>(options_.threads);
  workers_.resize(pool_->size());
  for (auto& w : workers_) w.base = base_->clone();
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
    // Pickup is possible while a request at this node is left after earlier agents' boardings.
    int waiting = 0, boarded = 0;
    for (const Request& r : x.outstanding) waiting += r.pickup == a.node;
    for (int j = 0; j < l; ++j)
      boarded += chosen_[j].type == ControlType::kPickup && x.agents[j].available() && x.agents[j].node == a.node;
    candidates_.clear();
    candidates_.push_back(mu_[l]);  // the base control first: ties keep it (cost improvement)
    auto add = [&](const Control& c) {
      if (std::find(candidates_.begin(), candidates_.end(), c) == candidates_.end()) candidates_.push_back(c);
    };
    if (waiting > boarded && mu_[l].type != ControlType::kPickup) add(Control::pickup());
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
    wk.controls.resize(x.agents.size());
    // Sums in locals, written back once: workers' counters share cache lines otherwise.
    int64_t q[64] = {0};
    std::vector<int64_t> q_heap(num_candidates > 64 ? num_candidates : 0, 0);
    int64_t* sums = num_candidates > 64 ? q_heap.data() : q;
    int64_t steps_done = 0;
    Controls first = chosen_;
    const int begin = static_cast<int>(static_cast<int64_t>(samples) * w / threads);
    const int end = static_cast<int>(static_cast<int64_t>(samples) * (w + 1) / threads);
    for (int s = begin; s < end; ++s) {
      // Without any request now or in this future the cost is 0 whatever the control.
      if (no_requests && futures_.empty(s)) continue;
      for (int c = 0; c < num_candidates; ++c) {
        first[agent] = candidates_[c];
        State& st = wk.scratch;
        st = x;
        int64_t cost = model_->step(st, first.data(), futures_.arrivals(s, 0), futures_.count(s, 0));
        for (int i = 1; i < steps; ++i) {
          wk.base->controls(st, wk.controls.data());
          cost += model_->step(st, wk.controls.data(), futures_.arrivals(s, i), futures_.count(s, i));
        }
        if (truncated) cost += static_cast<int64_t>(st.outstanding.size());
        sums[c] += cost;
        steps_done += steps;
      }
    }
    wk.q.assign(sums, sums + num_candidates);
    wk.steps = steps_done;
  });
  last_q_.assign(num_candidates, 0);
  for (const Worker& wk : workers_) {
    for (int c = 0; c < num_candidates; ++c) last_q_[c] += wk.q[c];
    stats_.steps += wk.steps;
  }
  stats_.trajectories += static_cast<int64_t>(samples) * num_candidates;
}

}  // namespace fleetplay
