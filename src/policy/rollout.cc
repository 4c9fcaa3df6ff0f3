#include "policy/rollout.h"

#include <algorithm>
#include <cmath>

#include "demand/demand_model.h"
#include "policy/greedy.h"

namespace fleetplay {

RolloutPolicy::RolloutPolicy(const PolicyEnv& env, const RolloutOptions& options, const BasePolicy& base,
                             const BasePolicy* second)
    : model_(env.model), demand_(env.demand), horizon_(env.horizon), options_(options) {
  options_.threads = std::max(1, options_.threads);
  pool_ = std::make_unique<ThreadPool>(options_.threads);
  auto add = [&](const BasePolicy& b, int samples) {
    Lookahead& la = lookaheads_.emplace_back();
    la.base = std::make_unique<BasePolicy>(b.copy());
    la.samples = samples;
    la.workers.resize(pool_->size());
    for (auto& w : la.workers) {
      w.base = std::make_unique<BasePolicy>(b.copy());
      if (options_.base_steps >= 0) w.tail = std::make_unique<BasePolicy>(std::make_unique<GreedyPolicy>(*model_), "greedy");
    }
  };
  lookaheads_.reserve(2);
  add(base, options_.samples);
  if (second && options_.second_samples > 0) add(*second, options_.second_samples);
}

void RolloutPolicy::decide(const State& x, Rng& rng, Controls& out) {
  const int m = static_cast<int>(x.agents.size());
  for (Lookahead& la : lookaheads_) {
    la.mu.resize(m);
    la.base->controls(x, la.mu.data());
  }
  const Controls& mu = lookaheads_[0].mu;  // the first base policy's: candidates and ties
  chosen_ = mu;
  out.resize(m);
  const int steps = std::min(options_.lookahead + 1, horizon_ - x.time);
  const bool any_available = std::any_of(x.agents.begin(), x.agents.end(), [](const Agent& a) { return a.available(); });
  if (steps <= 0 || !any_available) {
    std::copy(chosen_.begin(), chosen_.end(), out.begin());
    return;
  }
  const bool truncated = x.time + options_.lookahead + 1 < horizon_;
  int samples = 0;
  for (const Lookahead& la : lookaheads_) samples = std::max(samples, la.samples);
  if (options_.certainty_equivalent)
    futures_.sample_certainty_equivalent(*demand_, rng, samples, steps);
  else
    futures_.sample_stochastic(*demand_, rng, samples, steps);
  ++futures_drawn_;

  for (int l = 0; l < m; ++l) {
    const Agent& a = x.agents[l];
    if (!a.available()) continue;
    candidates_.clear();
    candidates_.push_back(mu[l]);  // the base control first: ties keep it (cost improvement)
    auto add = [&](const Control& c) {
      if (std::find(candidates_.begin(), candidates_.end(), c) == candidates_.end()) candidates_.push_back(c);
    };
    // Pickup is possible while a request at this node is left after earlier agents' boardings.
    if (mu[l].type != ControlType::kPickup && PlanningModel::can_board(x, l, chosen_.data())) add(Control::pickup());
    if (options_.stop_any) add(Control::stay());  // else only as the base's own control
    const StreetGraph& g = model_->graph();
    for (int k = 0; k < g.out_degree(a.node); ++k)
      if (g.may_take(a.street, a.node, k)) add(Control::move(g.neighbour(a.node, k)));
    if (candidates_.size() == 1) continue;
    for (Lookahead& la : lookaheads_) score(la, x, l, steps, truncated);
    bool held = false;
    const size_t best = best_candidate(held);
    chosen_[l] = candidates_[best];
    ++stats_.decided;
    stats_.deviations += best != 0;
    stats_.held += held;
  }
  std::copy(chosen_.begin(), chosen_.end(), out.begin());
}

size_t RolloutPolicy::best_candidate(bool& held) const {
  // A candidate's value q / samples over the base that rates it lowest, compared exactly as
  // fractions (q_a / n_a < q_b / n_b  <=>  q_a n_b < q_b n_a).
  struct Value {
    int64_t q, n;
    bool operator<(const Value& o) const { return static_cast<__int128>(q) * o.n < static_cast<__int128>(o.q) * n; }
  };
  auto value = [&](size_t c) {
    Value v{lookaheads_[0].q[c], lookaheads_[0].samples};
    for (size_t h = 1; h < lookaheads_.size(); ++h) v = std::min(v, Value{lookaheads_[h].q[c], lookaheads_[h].samples});
    return v;
  };
  size_t best = 0;
  Value best_value = value(0);
  for (size_t c = 1; c < candidates_.size(); ++c) {
    const Value v = value(c);
    if (v < best_value) best = c, best_value = v;
  }
  if (options_.deviate_z <= 0 || best == 0) return best;
  // The gate: a candidate may replace the base control only if some base rates it lower by
  // more than z standard errors of the paired difference (its cost minus the base control's
  // on the same future, a sample).
  auto significant = [&](size_t c) {
    for (const Lookahead& la : lookaheads_) {
      const double n = static_cast<double>(la.samples);
      const double mean = static_cast<double>(la.q[c] - la.q[0]) / n;
      if (mean >= 0) continue;
      const double var = n > 1 ? std::max(0.0, (static_cast<double>(la.sq[c]) / n - mean * mean) * n / (n - 1)) : 0;
      if (-mean > options_.deviate_z * std::sqrt(var / n)) return true;
    }
    return false;
  };
  size_t gated = 0;
  Value gated_value = value(0);
  for (size_t c = 1; c < candidates_.size(); ++c) {
    const Value v = value(c);
    if (v < gated_value && significant(c)) gated = c, gated_value = v;
  }
  held = gated == 0;
  return gated;
}

// Total cost over the lookahead's samples of each candidate control of `agent`: the earlier
// agents as in chosen_, the later ones as its base policy decides at x.
void RolloutPolicy::score(Lookahead& la, const State& x, int agent, int steps, bool truncated) {
  const int num_candidates = static_cast<int>(candidates_.size());
  const int samples = la.samples;
  const int threads = pool_->size();
  const bool no_requests = x.outstanding.empty();
  pool_->run_on_all([&](int w) {
    Worker& wk = la.workers[w];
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
    std::copy(la.mu.begin() + agent + 1, la.mu.end(), wk.first.begin() + agent + 1);
    if (batch == 1)
      score_sequential(wk, x, agent, steps, truncated, sums, squares);
    else if (!wk.active.empty())
      score_tree(wk, x, agent, steps, truncated, sums, squares);
    wk.q.assign(sums, sums + num_candidates);
    if (squares) wk.sq.assign(squares, squares + num_candidates);
  });
  la.q.assign(num_candidates, 0);
  la.sq.assign(num_candidates, 0);
  for (const Worker& wk : la.workers) {
    for (int c = 0; c < num_candidates; ++c) la.q[c] += wk.q[c];
    if (options_.deviate_z > 0)
      for (int c = 0; c < num_candidates; ++c) la.sq[c] += wk.sq[c];
    stats_.steps += wk.steps;
  }
  stats_.trajectories += static_cast<int64_t>(samples) * num_candidates;
}

// Taxi `by` reaches request r at epoch `reach`: busy boarding (one epoch), then with the trip,
// free again at r's dropoff.
void RolloutPolicy::serve(Worker& wk, size_t by, int64_t reach, const Request& r) const {
  wk.free_at[by] = static_cast<int32_t>(reach + 1 + model_->trip_epochs(r.pickup, r.dropoff));
  wk.free_node[by] = r.dropoff;
}

int64_t RolloutPolicy::terminal_cost(const State& st, Worker& wk) const {
  const int64_t waiting = static_cast<int64_t>(st.outstanding.size());
  if (options_.terminal == TerminalCost::kCount || waiting == 0) return waiting;
  const StreetGraph& g = model_->graph();
  const size_t m = st.agents.size();
  // When and where each taxi is next free to drive to a request.
  wk.free_at.resize(m);
  wk.free_node.resize(m);
  for (size_t j = 0; j < m; ++j) {
    const Agent& a = st.agents[j];
    wk.free_at[j] = a.tau > 0 ? a.tau : a.transit;
    wk.free_node[j] = a.tau > 0 ? a.dropoff : a.node;
  }
  if (options_.terminal == TerminalCost::kSoonest) return waiting + soonest_cost(st, wk);
  const bool queue = options_.terminal == TerminalCost::kQueue;
  int64_t total = waiting;
  for (const Request& r : st.outstanding) {  // oldest first
    int64_t best = StreetGraph::kUnreachable;
    size_t by = 0;
    for (size_t j = 0; j < m; ++j) {
      const int64_t reach = wk.free_at[j] + static_cast<int64_t>(g.distance(wk.free_node[j], r.pickup));
      if (reach < best) best = reach, by = j;
    }
    total += best;
    if (queue && best < StreetGraph::kUnreachable) serve(wk, by, best, r);
  }
  return total;
}

// The waiting requests' time to pickup when each time the request and the taxi that can meet
// soonest are paired, the taxi then busy with the boarding and the trip (wk.free_at and
// wk.free_node hold when and where each taxi is next free).
int64_t RolloutPolicy::soonest_cost(const State& st, Worker& wk) const {
  const StreetGraph& g = model_->graph();
  const size_t m = st.agents.size();
  const size_t waiting = st.outstanding.size();
  wk.served.assign(waiting, 0);
  int64_t total = 0;
  for (size_t n = 0; n < waiting; ++n) {
    int64_t best = StreetGraph::kUnreachable;
    size_t by = 0, which = waiting;
    for (size_t r = 0; r < waiting; ++r) {
      if (wk.served[r]) continue;
      if (which == waiting) which = r;  // an unreachable one is charged kUnreachable, as in queue
      const int32_t pickup = st.outstanding[r].pickup;
      for (size_t j = 0; j < m; ++j) {
        const int64_t reach = wk.free_at[j] + static_cast<int64_t>(g.distance(wk.free_node[j], pickup));
        if (reach < best) best = reach, by = j, which = r;
      }
    }
    total += best;
    wk.served[which] = 1;
    if (best < StreetGraph::kUnreachable) serve(wk, by, best, st.outstanding[which]);
  }
  return total;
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
  for (size_t a = 0; a < wk.active.size(); ++a) {
    int64_t base_cost = 0;  // candidate 0's (scored first) on this sample
    for (int c = 0; c < num_candidates; ++c) {
      const int s = wk.active[a];
      wk.first[agent] = candidates_[c];
      st = x;
      int64_t cost = model_->step(st, wk.first.data(), futures_.arrivals(s, 0), futures_.count(s, 0));
      int i = 1;
      for (; i < steps && !finished(st, s, i); ++i) {
        base_at(wk, i).controls(st, wk.controls.data());
        cost += model_->step(st, wk.controls.data(), futures_.arrivals(s, i), futures_.count(s, i));
      }
      if (truncated) cost += terminal_cost(st, wk);
      sums[c] += cost * wk.weight[a];
      if (c == 0) base_cost = cost;
      if (squares) squares[c] += (cost - base_cost) * (cost - base_cost) * wk.weight[a];
      wk.steps += i;
    }
  }
}

// The samples of this worker as a tree of shared futures: a node of level i stands for the
// samples whose arrivals in steps 0..i-1 are the same, hence (for any candidate) the same
// state before step i. Level i's nodes are ordered by their parent at level i-1.
void RolloutPolicy::build_prefix_tree(Worker& wk, int steps) const {
  const int n = static_cast<int>(wk.active.size());
  wk.levels.resize(steps + 1);
  wk.levels[0].assign(1, PrefixNode{-1, n > 0 ? wk.active[0] : 0, 0, false});
  for (int a = 0; a < n; ++a) wk.levels[0][0].count += wk.weight[a];
  wk.node_of.assign(n, 0);
  wk.order.resize(n);
  for (int a = 0; a < n; ++a) wk.order[a] = a;
  // Arrivals of step i of two samples: -1, 0 or 1 as the first sorts before, with, after.
  auto compare = [&](int sa, int sb, int i) {
    const int ca = futures_.count(sa, i), cb = futures_.count(sb, i);
    if (ca != cb) return ca < cb ? -1 : 1;
    const Request* ra = futures_.arrivals(sa, i);
    const Request* rb = futures_.arrivals(sb, i);
    for (int k = 0; k < ca; ++k) {
      if (ra[k].pickup != rb[k].pickup) return ra[k].pickup < rb[k].pickup ? -1 : 1;
      if (ra[k].dropoff != rb[k].dropoff) return ra[k].dropoff < rb[k].dropoff ? -1 : 1;
    }
    return 0;
  };
  for (int i = 1; i <= steps; ++i) {
    std::vector<int32_t>& node_of = wk.node_of;
    std::sort(wk.order.begin(), wk.order.end(), [&](int a, int b) {
      if (node_of[a] != node_of[b]) return node_of[a] < node_of[b];
      return compare(wk.active[a], wk.active[b], i - 1) < 0;
    });
    std::vector<PrefixNode>& level = wk.levels[i];
    level.clear();
    wk.next_node_of.resize(n);
    for (int r = 0; r < n; ++r) {
      const int a = wk.order[r];
      const int s = wk.active[a];
      const bool empty_after = futures_.empty_from(s, i);
      if (r == 0 || node_of[a] != node_of[wk.order[r - 1]] || compare(s, wk.active[wk.order[r - 1]], i - 1) != 0) {
        level.push_back(PrefixNode{node_of[a], s, wk.weight[a], empty_after});
      } else {
        level.back().count += wk.weight[a];
        level.back().empty_after = level.back().empty_after && empty_after;
      }
      wk.next_node_of[a] = static_cast<int32_t>(level.size() - 1);
    }
    std::swap(wk.node_of, wk.next_node_of);
  }
}

// Every candidate over the prefix tree (built by score for this decision), level by level: the base policy decides once per
// node (one batched call per level for all of them), and each child steps its parent's
// state with its own arrivals. A node whose state has nothing waiting and whose samples have
// nothing more arriving is finished: its later costs are 0. The totals equal those of
// running every sample's trajectory on its own.
void RolloutPolicy::score_tree(Worker& wk, const State& x, int agent, int steps, bool truncated, int64_t* sums,
                               int64_t* squares) {
  const int num_candidates = static_cast<int>(candidates_.size());
  const size_t m = x.agents.size();
  const PlanningModel& model = *model_;
  size_t widest = 1;
  for (const auto& level : wk.levels) widest = std::max(widest, level.size());
  if (wk.states.size() < widest) wk.states.resize(widest);
  if (wk.next_states.size() < widest) wk.next_states.resize(widest);
  wk.views.resize(widest);
  wk.live.resize(widest);
  wk.alive.resize(widest);
  wk.next_alive.resize(widest);
  wk.controls.resize(widest * m);
  if (squares) {  // each leaf's cost (its samples' trajectory cost), for the paired differences
    wk.path.resize(widest);
    wk.next_path.resize(widest);
  }
  for (int c = 0; c < num_candidates; ++c) {
    wk.first[agent] = candidates_[c];
    int64_t total = 0;
    wk.states[0] = x;
    wk.alive[0] = 1;
    if (squares) wk.path[0] = 0;
    int level_reached = 0;  // the level whose nodes wk.alive (and wk.path) describe
    bool all_finished = false;
    for (int i = 0; i < steps && !all_finished; ++i) {
      const std::vector<PrefixNode>& level = wk.levels[i];
      const std::vector<PrefixNode>& children = wk.levels[i + 1];
      // Controls of this level's live nodes: the candidate's first, then the base policy's.
      const Control* controls = wk.first.data();
      if (i > 0) {
        int n = 0;
        for (size_t k = 0; k < level.size(); ++k)
          if (wk.alive[k]) {
            wk.live[k] = n;
            wk.views[n++] = &wk.states[k];
          }
        if (n == 0) {
          all_finished = true;  // nothing waits in any node: no cost later, none at truncation
          break;
        }
        base_at(wk, i).controls(wk.views.data(), n, wk.controls.data());
        controls = wk.controls.data();
      } else {
        wk.live[0] = 0;
      }
      for (size_t k = 0; k < children.size(); ++k) {
        const PrefixNode& child = children[k];
        wk.next_alive[k] = 0;
        if (squares) wk.next_path[k] = wk.path[child.parent];
        if (!wk.alive[child.parent]) continue;
        State& st = wk.next_states[k];
        st = wk.states[child.parent];
        const int cost = model.step(st, controls + static_cast<size_t>(wk.live[child.parent]) * m,
                                    futures_.arrivals(child.rep, i), futures_.count(child.rep, i));
        total += cost * child.count;
        if (squares) wk.next_path[k] += cost;
        wk.next_alive[k] = !(st.outstanding.empty() && child.empty_after);
        ++wk.steps;
      }
      std::swap(wk.states, wk.next_states);
      std::swap(wk.alive, wk.next_alive);
      if (squares) std::swap(wk.path, wk.next_path);
      level_reached = i + 1;
    }
    const std::vector<PrefixNode>& leaves = wk.levels[steps];
    if (truncated && !all_finished)
      for (size_t k = 0; k < leaves.size(); ++k)
        if (wk.alive[k]) {
          const int64_t cost = terminal_cost(wk.states[k], wk);
          total += cost * leaves[k].count;
          if (squares) wk.path[k] += cost;
        }
    sums[c] += total;
    if (!squares) continue;
    // Finished early: the leaves' costs are their ancestors' at the level reached.
    for (int i = level_reached; i < steps; ++i) {
      const std::vector<PrefixNode>& children = wk.levels[i + 1];
      for (size_t k = 0; k < children.size(); ++k) wk.next_path[k] = wk.path[children[k].parent];
      std::swap(wk.path, wk.next_path);
    }
    if (c == 0) wk.leaf0.assign(wk.path.begin(), wk.path.begin() + static_cast<std::ptrdiff_t>(leaves.size()));
    for (size_t k = 0; k < leaves.size(); ++k) {
      const int64_t d = wk.path[k] - wk.leaf0[k];
      squares[c] += d * d * leaves[k].count;
    }
  }
}

}  // namespace fleetplay
