// The street graph's all-pairs shortest travel times and next hops: Dijkstra from every
// junction over whole epochs per street, or over the net's permitted turns (TurnGraph).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>

#include "graph/street_graph.h"

namespace fleetplay {

void StreetGraph::compute_shortest_paths() {
  static std::atomic<uint64_t> computations{0};
  distances_id_ = ++computations;
  if (turn_.graph) {
    compute_turn_paths();
    return;
  }
  std::vector<int32_t> epochs(edges_.size());
  for (size_t e = 0; e < edges_.size(); ++e) epochs[e] = edges_[e].epochs;
  compute_node_paths(epochs);
}

// One Dijkstra over the turns from each junction's parking edge gives the distances. A move
// to a neighbour takes what driving onto that street from the parking edge takes (a detour
// where the turn is forbidden). Next hops are the street graph's shortest paths over those
// move times: the planning state is the junction, not the street a taxi came by, so first
// hops of the turn paths need not chain into a path (from the next junction's parking
// edge the best way may lead back); these always do. Pairs the turns cannot connect keep
// the street graph's own distances.
void StreetGraph::compute_turn_paths() {
  const int n = num_nodes();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> turn_s(static_cast<size_t>(n) * n, inf);
  std::vector<int32_t> epochs(edges_.size());
  // A street outside the drivable component is a trap in SUMO (no way on, or none back):
  // no plan should take it, so it costs kOutsideTurnsEpochs.
  for (size_t e = 0; e < edges_.size(); ++e)
    epochs[e] = turn_.street_kept[turn_.edge_street[e]]
                    ? std::max<int32_t>(1, static_cast<int32_t>(std::lround(street_s_[turn_.edge_street[e]] / options_.epoch_s)))
                    : kOutsideTurnsEpochs;
  std::vector<double> seconds;
  std::vector<int32_t> first;
  for (int s = 0; s < n; ++s) {
    const int32_t source = turn_.edge_street[parking_[s]];
    if (!turn_.street_kept[source]) continue;
    turn_.graph->shortest_from(source, street_s_, seconds, first);
    double* row = turn_s.data() + static_cast<size_t>(s) * n;
    for (size_t f = 0; f < seconds.size(); ++f) {
      const int32_t j = turn_.street_to[f];
      if (!turn_.street_kept[f] || j < 0 || !(seconds[f] < row[j])) continue;
      row[j] = seconds[f];
    }
    row[s] = 0;
    for (int k = adj_offset_[s]; k < adj_offset_[s + 1]; ++k) {
      const int32_t f = turn_.edge_street[adj_edge_[k]];
      if (turn_.street_kept[f] && std::isfinite(seconds[f]))
        epochs[adj_edge_[k]] = std::max<int32_t>(1, static_cast<int32_t>(std::lround(seconds[f] / options_.epoch_s)));
    }
  }
  for (size_t e = 0; e < edges_.size(); ++e) edges_[e].epochs = epochs[e];
  compute_node_paths(epochs);
  report_.pairs_without_turn_route = 0;
  turn_.routed.assign(static_cast<size_t>(n) * n, 0);
  for (int s = 0; s < n; ++s)
    for (int j = 0; j < n; ++j) {
      const size_t k = static_cast<size_t>(s) * n + j;
      if (!std::isfinite(turn_s[k])) {
        report_.pairs_without_turn_route += s != j;
        continue;
      }
      seconds_[k] = turn_s[k];
      turn_.routed[k] = 1;
      dist_[k] = s == j ? 0 : std::max<int32_t>(1, static_cast<int32_t>(std::lround(turn_s[k] / options_.epoch_s)));
    }
}

// Dijkstra from every node on integer epochs per edge; ties broken by fewer metres, then by
// the lower node index, so next hops are deterministic.
void StreetGraph::compute_node_paths(const std::vector<int32_t>& edge_epochs) {
  const int n = num_nodes();
  dist_.assign(static_cast<size_t>(n) * n, kUnreachable);
  next_.assign(static_cast<size_t>(n) * n, -1);
  seconds_.assign(static_cast<size_t>(n) * n, 0.0);
  std::vector<double> metres(n), secs(n);
  std::vector<int32_t> first(n);
  std::vector<char> done(n);
  using Item = std::tuple<int32_t, double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int s = 0; s < n; ++s) {
    int32_t* dist = dist_.data() + static_cast<size_t>(s) * n;
    int32_t* next = next_.data() + static_cast<size_t>(s) * n;
    std::fill(metres.begin(), metres.end(), std::numeric_limits<double>::infinity());
    std::fill(done.begin(), done.end(), 0);
    dist[s] = 0;
    metres[s] = 0;
    secs[s] = 0;
    first[s] = s;
    queue.emplace(0, 0.0, s);
    while (!queue.empty()) {
      const auto [d, len, v] = queue.top();
      queue.pop();
      if (done[v]) continue;
      done[v] = 1;
      next[v] = first[v];
      seconds_[static_cast<size_t>(s) * n + v] = secs[v];
      for (int k = adj_offset_[v]; k < adj_offset_[v + 1]; ++k) {
        const GraphEdge& e = edges_[adj_edge_[k]];
        const int w = e.to;
        const int32_t nd = d + edge_epochs[adj_edge_[k]];
        const double nl = len + e.length_m;
        if (done[w]) continue;
        if (nd < dist[w] || (nd == dist[w] && nl < metres[w])) {
          dist[w] = nd;
          metres[w] = nl;
          secs[w] = secs[v] + street_s_[turn_.graph ? turn_.edge_street[adj_edge_[k]] : adj_edge_[k]];
          first[w] = (v == s) ? w : first[v];
          queue.emplace(nd, nl, w);
        }
      }
    }
  }
}

}  // namespace fleetplay
