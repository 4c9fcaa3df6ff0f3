// Rollout's lookahead over a tree of shared futures, for a base policy that prefers batches
// (the GNN): samples whose arrivals agree up to step i share their state before it, so the
// base policy decides once per distinct state, all of a level in one batched call (at 9
// requests an hour and t = 10, about half the states of a sample-by-sample lookahead). A base
// policy that prefers batches of 1 (greedy, auction) runs its trajectories one after another
// instead (score_sequential): for it the tree's state copies cost more than they save.
#include <algorithm>

#include "policy/rollout.h"

namespace fleetplay {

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
  const size_t leaves_count = wk.levels[steps].size();
  std::vector<int64_t> next_totals(num_candidates);
  if (squares) wk.next_costs.resize(leaves_count * num_candidates);
  for (int c = 0; c < num_candidates; ++c) {
    if (c == 0 && carried_ >= 0) {  // the last scored agent's chosen candidate: the same trajectories
      next_totals[0] = wk.totals[carried_];
      sums[0] += next_totals[0];
      if (squares) {
        wk.leaf0.resize(leaves_count);
        for (size_t k = 0; k < leaves_count; ++k)
          wk.next_costs[k * num_candidates] = wk.leaf0[k] = wk.costs[k * wk.cost_stride + carried_];
      }
      continue;
    }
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
          const int64_t cost = wk.truncation(wk.states[k]);
          total += cost * leaves[k].count;
          if (squares) wk.path[k] += cost;
        }
    sums[c] += total;
    next_totals[c] = total;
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
      wk.next_costs[k * num_candidates + c] = wk.path[k];
    }
  }
  wk.totals.swap(next_totals);
  if (squares) std::swap(wk.costs, wk.next_costs);
  wk.cost_stride = num_candidates;
}

}  // namespace fleetplay
