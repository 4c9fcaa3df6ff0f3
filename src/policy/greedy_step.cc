#include "policy/greedy_step.h"

#include <algorithm>

#include "policy/greedy.h"

namespace fleetplay {

int greedy_step(const PlanningModel& model, State& state, const Request* arrivals, int num_arrivals,
                std::vector<int32_t>& boarded) {
  const StreetGraph& g = model.graph();
  const Request* requests = state.outstanding.data();
  const size_t n = state.outstanding.size();
  boarded.clear();
  for (Agent& a : state.agents) {
    if (a.tau > 0) {
      model.carry(a, false);
      continue;
    }
    if (a.transit > 0) {
      --a.transit;
      continue;
    }
    const int32_t node = a.node;
    const GreedyScan scan = greedy_scan(g.distance_row(node), node, requests, n);
    if (scan.at_node > 0) {
      int before = 0;  // boarded here by the earlier agents: the first `before` requests here
      for (int32_t i : boarded) before += requests[i].pickup == node;
      if (scan.at_node > before) {
        size_t i = 0;
        for (int skip = before;; ++i)
          if (requests[i].pickup == node && skip-- == 0) break;
        model.board(a, requests[i]);
        boarded.push_back(static_cast<int32_t>(i));
        continue;
      }
    }
    if (scan.nearest < 0) continue;
    const int32_t hop = g.next_hop_after(a.street, node, requests[scan.nearest].pickup);
    if (hop >= 0) model.move(a, hop);
  }
  auto& out = state.outstanding;
  if (boarded.size() == 1) {
    out.erase(out.begin() + boarded[0]);
  } else if (!boarded.empty()) {  // erased in one pass, the others keeping their order
    std::sort(boarded.begin(), boarded.end());
    size_t kept = 0, next = 0;
    for (size_t i = 0; i < out.size(); ++i) {
      if (next < boarded.size() && static_cast<size_t>(boarded[next]) == i) {
        ++next;
        continue;
      }
      out[kept++] = out[i];
    }
    out.resize(kept);
  }
  PlanningModel::add_arrivals(state, arrivals, num_arrivals);
  ++state.time;
  return static_cast<int>(state.outstanding.size());
}

}  // namespace fleetplay
