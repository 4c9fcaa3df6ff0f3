#include "graph/street_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "graph/strongly_connected.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

int32_t edge_epochs(const GraphEdge& e, const GraphOptions& options) {
  if (options.edge_time == EdgeTime::kOneEpoch) return 1;
  const double seconds = e.length_m / e.speed_ms;
  return std::max<int32_t>(1, static_cast<int32_t>(std::lround(seconds / options.epoch_s)));
}

}  // namespace

StreetGraph::StreetGraph(const SumoNet& net, const GraphOptions& options) : options_(options) {
  std::vector<GraphNode> nodes;
  nodes.reserve(net.junctions.size());
  for (const auto& j : net.junctions) nodes.push_back({j.id, j.x, j.y});
  std::vector<GraphEdge> edges;
  edges.reserve(net.edges.size());
  for (const auto& e : net.edges) edges.push_back({e.id, e.from, e.to, e.length_m, e.speed_ms, 1});
  location_ = net.location;
  if (options.turns && options.edge_time == EdgeTime::kFreeFlow && !net.connections.empty()) {
    turns_ = std::make_shared<TurnGraph>(net, options.signal_delays);
    report_.turn_aware = true;
    report_.turns = turns_->num_turns();
    report_.signalled_turns = net.signalled_connections;
    report_.replaced_programs = net.replaced_programs;
    for (const auto& e : net.edges) {
      street_from_.push_back(e.from);
      street_to_.push_back(e.to);
      street_ids_.push_back(e.id);
      street_s_.push_back(e.length_m / e.speed_ms);
    }
  }
  report_.skipped_internal_edges = net.skipped_internal_edges;
  report_.skipped_forbidden_edges = net.skipped_forbidden_edges;
  build(std::move(nodes), std::move(edges), net.path);
}

StreetGraph::StreetGraph(std::vector<GraphNode> nodes, std::vector<GraphEdge> edges,
                         const GraphOptions& options, const std::string& name)
    : options_(options) {
  build(std::move(nodes), std::move(edges), name);
}

void StreetGraph::build(std::vector<GraphNode> nodes, std::vector<GraphEdge> edges,
                        const std::string& name) {
  source_ = name;
  if (!(options_.epoch_s > 0)) throw InputError(name, 0, "the epoch length must be positive");
  report_.junctions_read = static_cast<int>(nodes.size());
  report_.edges_read = static_cast<int>(edges.size());
  const int n = static_cast<int>(nodes.size());

  // Drop self-loops; of parallel edges keep the fastest (then the first read).
  std::map<std::pair<int, int>, int> best;
  std::vector<GraphEdge> unique;
  for (auto& e : edges) {
    if (e.from < 0 || e.to < 0 || e.from >= n || e.to >= n)
      throw InputError(name, 0, "edge '" + e.id + "' refers to a node that does not exist");
    if (e.from == e.to) {
      ++report_.self_loops;
      continue;
    }
    e.epochs = edge_epochs(e, options_);
    const auto key = std::make_pair(e.from, e.to);
    const auto it = best.find(key);
    if (it == best.end()) {
      best.emplace(key, static_cast<int>(unique.size()));
      unique.push_back(std::move(e));
    } else {
      ++report_.parallel_edges;
      GraphEdge& kept = unique[it->second];
      if (e.length_m / e.speed_ms < kept.length_m / kept.speed_ms) kept = std::move(e);
    }
  }
  if (unique.empty()) throw InputError(name, 0, "the network has no edge a taxi may drive on");

  // Largest strongly connected component among junctions that touch an edge.
  std::vector<std::pair<int, int>> arcs;
  arcs.reserve(unique.size());
  std::vector<char> touched(n, 0);
  for (const auto& e : unique) {
    arcs.emplace_back(e.from, e.to);
    touched[e.from] = touched[e.to] = 1;
  }
  int count = 0;
  const std::vector<int> component = strongly_connected_components(n, arcs, &count);
  std::vector<int> size(count, 0);
  int touched_total = 0;
  for (int v = 0; v < n; ++v) {
    if (!touched[v]) {
      ++report_.isolated_junctions;
      continue;
    }
    ++touched_total;
    ++size[component[v]];
  }
  int largest = 0;
  for (int c = 0; c < count; ++c)
    if (size[c] > size[largest]) largest = c;
  for (int c = 0; c < count; ++c)
    if (size[c] > 0) report_.component_sizes.push_back(size[c]);
  std::sort(report_.component_sizes.rbegin(), report_.component_sizes.rend());
  report_.components = static_cast<int>(report_.component_sizes.size());
  if (size[largest] < 2)
    throw InputError(name, 0, "no two junctions of the network are connected in both directions");
  if (size[largest] < options_.min_kept_fraction * touched_total)
    throw InputError(name, 0,
                     "the network is disconnected: its largest strongly connected component has " +
                         std::to_string(size[largest]) + " of " + std::to_string(touched_total) +
                         " junctions (at least " +
                         std::to_string(static_cast<int>(options_.min_kept_fraction * 100)) +
                         "% expected)");

  std::vector<int> new_index(n, -1);
  for (int v = 0; v < n; ++v) {
    if (touched[v] && component[v] == largest) {
      new_index[v] = static_cast<int>(nodes_.size());
      nodes_.push_back(std::move(nodes[v]));
    }
  }
  report_.dropped_nodes = touched_total - static_cast<int>(nodes_.size());
  for (auto* v : {&street_from_, &street_to_})
    for (int32_t& j : *v) j = new_index[j];
  for (auto& e : unique) {
    if (new_index[e.from] < 0 || new_index[e.to] < 0) {
      ++report_.dropped_edges;
      continue;
    }
    e.from = new_index[e.from];
    e.to = new_index[e.to];
    edges_.push_back(std::move(e));
  }
  // Edges sorted by (from, to): the adjacency lists become ascending and deterministic.
  std::sort(edges_.begin(), edges_.end(), [](const GraphEdge& a, const GraphEdge& b) {
    return a.from != b.from ? a.from < b.from : a.to < b.to;
  });
  const int m = num_nodes();
  adj_offset_.assign(m + 1, 0);
  for (const auto& e : edges_) ++adj_offset_[e.from + 1];
  for (int v = 0; v < m; ++v) adj_offset_[v + 1] += adj_offset_[v];
  adj_target_.resize(edges_.size());
  adj_edge_.resize(edges_.size());
  for (size_t k = 0; k < edges_.size(); ++k) {
    adj_target_[k] = edges_[k].to;
    adj_edge_[k] = static_cast<int32_t>(k);
  }
  if (turns_) {
    std::unordered_map<std::string, int32_t> street_of;
    for (size_t f = 0; f < street_ids_.size(); ++f) street_of.emplace(street_ids_[f], static_cast<int32_t>(f));
    for (const auto& e : edges_) edge_street_.push_back(street_of.at(e.id));
    street_kept_ = turns_->largest_component();
    for (size_t f = 0; f < street_kept_.size(); ++f)
      if (street_from_[f] < 0 || street_to_[f] < 0) street_kept_[f] = 0;
    for (int32_t f : edge_street_) report_.streets_outside_turns += !street_kept_[f];
    turns_after_.assign(edges_.size(), ~0u);
    enterable_.assign(nodes_.size(), ~0u);
    for (size_t v = 0; v < nodes_.size(); ++v)
      for (int k = 0; k < std::min(32, adj_offset_[v + 1] - adj_offset_[v]); ++k)
        if (!street_kept_[edge_street_[adj_edge_[adj_offset_[v] + k]]]) enterable_[v] &= ~(1u << k);
    for (size_t e = 0; e < edges_.size(); ++e) {
      const int v = edges_[e].to;
      for (int k = 0; k < std::min(32, adj_offset_[v + 1] - adj_offset_[v]); ++k)
        if (!turns_->permits(edge_street_[e], edge_street_[adj_edge_[adj_offset_[v] + k]])) turns_after_[e] &= ~(1u << k);
    }
  } else {
    for (const auto& e : edges_) {
      street_ids_.push_back(e.id);
      street_s_.push_back(e.length_m / e.speed_ms);
    }
  }
  choose_parking_edges();
  compute_shortest_paths();
  build_spatial_index();
}

int32_t StreetGraph::next_hop_after(int e, int i, int j) const {
  if (i == j) return -1;
  const int32_t hop = next_hop(i, j);
  if (turns_after_.empty()) return hop;
  int best = -1;
  int64_t best_d = 0;
  for (int k = 0; k < adj_offset_[i + 1] - adj_offset_[i]; ++k) {
    if (!may_take(e, i, k)) continue;
    const int32_t v = adj_target_[adj_offset_[i] + k];
    if (v == hop) return hop;
    const int64_t d = static_cast<int64_t>(edges_[adj_edge_[adj_offset_[i] + k]].epochs) + distance(v, j);
    if (best < 0 || d < best_d) best = v, best_d = d;
  }
  return best;
}

// The first street into the junction long enough to stop on, else the longest; with turns
// streets SUMO can drive around from come first.
void StreetGraph::choose_parking_edges() {
  auto kept = [&](int e) { return !turns_ || street_kept_[edge_street_[e]]; };
  parking_.assign(nodes_.size(), -1);
  for (int e = 0; e < num_edges(); ++e) {
    int32_t& best = parking_[edges_[e].to];
    const bool better_kept = best >= 0 && kept(e) && !kept(best);
    const bool same_kept = best >= 0 && kept(e) == kept(best);
    if (best < 0 || better_kept ||
        (same_kept && edges_[best].length_m < kMinHoldLength_m && edges_[e].length_m > edges_[best].length_m))
      best = e;
  }
}

void StreetGraph::compute_shortest_paths() {
  if (turns_) {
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
    epochs[e] = street_kept_[edge_street_[e]]
                    ? std::max<int32_t>(1, static_cast<int32_t>(std::lround(street_s_[edge_street_[e]] / options_.epoch_s)))
                    : kOutsideTurnsEpochs;
  std::vector<double> seconds;
  std::vector<int32_t> first;
  for (int s = 0; s < n; ++s) {
    const int32_t source = edge_street_[parking_[s]];
    if (!street_kept_[source]) continue;
    turns_->shortest_from(source, street_s_, seconds, first);
    double* row = turn_s.data() + static_cast<size_t>(s) * n;
    for (size_t f = 0; f < seconds.size(); ++f) {
      const int32_t j = street_to_[f];
      if (!street_kept_[f] || j < 0 || !(seconds[f] < row[j])) continue;
      row[j] = seconds[f];
    }
    row[s] = 0;
    for (int k = adj_offset_[s]; k < adj_offset_[s + 1]; ++k) {
      const int32_t f = edge_street_[adj_edge_[k]];
      if (street_kept_[f] && std::isfinite(seconds[f]))
        epochs[adj_edge_[k]] = std::max<int32_t>(1, static_cast<int32_t>(std::lround(seconds[f] / options_.epoch_s)));
    }
  }
  for (size_t e = 0; e < edges_.size(); ++e) edges_[e].epochs = epochs[e];
  compute_node_paths(epochs);
  report_.pairs_without_turn_route = 0;
  turn_routed_.assign(static_cast<size_t>(n) * n, 0);
  for (int s = 0; s < n; ++s)
    for (int j = 0; j < n; ++j) {
      const size_t k = static_cast<size_t>(s) * n + j;
      if (!std::isfinite(turn_s[k])) {
        report_.pairs_without_turn_route += s != j;
        continue;
      }
      seconds_[k] = turn_s[k];
      turn_routed_[k] = 1;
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
          secs[w] = secs[v] + street_s_[turns_ ? edge_street_[adj_edge_[k]] : adj_edge_[k]];
          first[w] = (v == s) ? w : first[v];
          queue.emplace(nd, nl, w);
        }
      }
    }
  }
}

bool StreetGraph::set_edge_epochs(const std::vector<int32_t>& epochs) {
  bool changed = false;
  for (size_t e = 0; e < edges_.size() && e < epochs.size(); ++e) {
    const int32_t t = std::max<int32_t>(1, epochs[e]);
    changed = changed || edges_[e].epochs != t;
    edges_[e].epochs = t;
  }
  if (changed) compute_shortest_paths();
  return changed;
}

bool StreetGraph::set_street_seconds(const std::vector<double>& seconds) {
  if (seconds.size() != street_s_.size())
    throw std::invalid_argument("set_street_seconds: " + std::to_string(seconds.size()) + " times for " +
                                std::to_string(street_s_.size()) + " streets");
  for (size_t f = 0; f < seconds.size(); ++f) street_s_[f] = std::max(0.0, seconds[f]);
  const std::vector<int32_t> before = dist_;
  if (!turns_)
    for (size_t e = 0; e < edges_.size(); ++e)
      edges_[e].epochs = std::max<int32_t>(1, static_cast<int32_t>(std::lround(street_s_[e] / options_.epoch_s)));
  compute_shortest_paths();
  return dist_ != before;
}

int StreetGraph::find_node(const std::string& id) const {
  for (int i = 0; i < num_nodes(); ++i)
    if (nodes_[i].id == id) return i;
  return -1;
}

void StreetGraph::build_spatial_index() {
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  grid_x0_ = grid_y0_ = std::numeric_limits<double>::infinity();
  for (const auto& v : nodes_) {
    grid_x0_ = std::min(grid_x0_, v.x);
    grid_y0_ = std::min(grid_y0_, v.y);
    x1 = std::max(x1, v.x);
    y1 = std::max(y1, v.y);
  }
  const double area = std::max(1.0, (x1 - grid_x0_) * (y1 - grid_y0_));
  // About one node per cell, but never more than 4096 cells a side: a map of a few far-apart
  // junctions (a long thin net) must not ask for a grid of billions of cells.
  grid_cell_ = std::max({1.0, std::sqrt(area / nodes_.size()), (x1 - grid_x0_) / 4096, (y1 - grid_y0_) / 4096});
  grid_w_ = static_cast<int>((x1 - grid_x0_) / grid_cell_) + 1;
  grid_h_ = static_cast<int>((y1 - grid_y0_) / grid_cell_) + 1;
  std::vector<int32_t> cell(nodes_.size());
  grid_offset_.assign(static_cast<size_t>(grid_w_) * grid_h_ + 1, 0);
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const int cx = static_cast<int>((nodes_[i].x - grid_x0_) / grid_cell_);
    const int cy = static_cast<int>((nodes_[i].y - grid_y0_) / grid_cell_);
    cell[i] = cy * grid_w_ + cx;
    ++grid_offset_[cell[i] + 1];
  }
  for (size_t c = 1; c < grid_offset_.size(); ++c) grid_offset_[c] += grid_offset_[c - 1];
  grid_nodes_.resize(nodes_.size());
  std::vector<int32_t> fill(grid_offset_.begin(), grid_offset_.end() - 1);
  for (size_t i = 0; i < nodes_.size(); ++i) grid_nodes_[fill[cell[i]]++] = static_cast<int32_t>(i);
}

int StreetGraph::nearest_node(double x, double y, double* distance_m) const {
  const int cx = std::clamp(static_cast<int>(std::floor((x - grid_x0_) / grid_cell_)), 0, grid_w_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor((y - grid_y0_) / grid_cell_)), 0, grid_h_ - 1);
  // Distance from the query to the clamped cell: rings start there.
  const double outside = std::max({0.0, grid_x0_ - x, x - (grid_x0_ + grid_w_ * grid_cell_),
                                   grid_y0_ - y, y - (grid_y0_ + grid_h_ * grid_cell_)});
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int ring = 0;; ++ring) {
    for (int gy = cy - ring; gy <= cy + ring; ++gy) {
      if (gy < 0 || gy >= grid_h_) continue;
      const bool edge_row = (gy == cy - ring || gy == cy + ring);
      for (int gx = cx - ring; gx <= cx + ring; gx += edge_row ? 1 : 2 * ring) {
        if (gx >= 0 && gx < grid_w_) {
          const int c = gy * grid_w_ + gx;
          for (int k = grid_offset_[c]; k < grid_offset_[c + 1]; ++k) {
            const GraphNode& v = nodes_[grid_nodes_[k]];
            const double d2 = (v.x - x) * (v.x - x) + (v.y - y) * (v.y - y);
            if (d2 < best_d2 || (d2 == best_d2 && grid_nodes_[k] < best)) {
              best_d2 = d2;
              best = grid_nodes_[k];
            }
          }
        }
        if (ring == 0) break;
      }
    }
    // Every node not yet seen lies at least max(ring * cell, outside) away.
    const double reach = std::max(ring * grid_cell_, outside);
    if (best >= 0 && reach * reach >= best_d2) break;
    if (ring > grid_w_ + grid_h_) break;
  }
  if (distance_m) *distance_m = std::sqrt(best_d2);
  return best;
}

StreetGraph load_street_graph(const std::string& net_path, const GraphOptions& options) {
  return StreetGraph(read_sumo_net(net_path, options.vehicle_class, options.signal_program_files), options);
}

}  // namespace fleetplay
