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
    turn_.graph = std::make_shared<TurnGraph>(net, options.signal_delays);
    report_.turn_aware = true;
    report_.turns = turn_.graph->num_turns();
    report_.signalled_turns = net.signalled_connections;
    report_.replaced_programs = net.replaced_programs;
    for (const auto& e : net.edges) {
      turn_.street_from.push_back(e.from);
      turn_.street_to.push_back(e.to);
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
  n_ = nodes_.size();
  report_.dropped_nodes = touched_total - static_cast<int>(nodes_.size());
  for (auto* v : {&turn_.street_from, &turn_.street_to})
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
  if (turn_.graph) {
    std::unordered_map<std::string, int32_t> street_of;
    for (size_t f = 0; f < street_ids_.size(); ++f) street_of.emplace(street_ids_[f], static_cast<int32_t>(f));
    for (const auto& e : edges_) turn_.edge_street.push_back(street_of.at(e.id));
    turn_.street_kept = turn_.graph->largest_component();
    for (size_t f = 0; f < turn_.street_kept.size(); ++f)
      if (turn_.street_from[f] < 0 || turn_.street_to[f] < 0) turn_.street_kept[f] = 0;
    for (int32_t f : turn_.edge_street) report_.streets_outside_turns += !turn_.street_kept[f];
    turn_.after.assign(edges_.size(), ~0u);
    turn_.enterable.assign(nodes_.size(), ~0u);
    for (size_t v = 0; v < nodes_.size(); ++v)
      for (int k = 0; k < std::min(32, adj_offset_[v + 1] - adj_offset_[v]); ++k)
        if (!turn_.street_kept[turn_.edge_street[adj_edge_[adj_offset_[v] + k]]]) turn_.enterable[v] &= ~(1u << k);
    for (size_t e = 0; e < edges_.size(); ++e) {
      const int v = edges_[e].to;
      for (int k = 0; k < std::min(32, adj_offset_[v + 1] - adj_offset_[v]); ++k)
        if (!turn_.graph->permits(turn_.edge_street[e], turn_.edge_street[adj_edge_[adj_offset_[v] + k]])) turn_.after[e] &= ~(1u << k);
    }
  } else {
    for (const auto& e : edges_) {
      street_ids_.push_back(e.id);
      street_s_.push_back(e.length_m / e.speed_ms);
    }
  }
  choose_parking_edges();
  compute_shortest_paths();
  nearest_ = NearestNodeIndex(nodes_);
}

int32_t StreetGraph::next_hop_after_turns(int e, int i, int j) const {
  if (i == j) return -1;
  const int32_t hop = next_hop(i, j);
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

double StreetGraph::seconds_between_edges(int a, int b) const {
  const double inf = std::numeric_limits<double>::infinity();
  if (!turn_.graph) {
    const double between = edges_[a].to == edges_[b].from ? 0.0 : travel_s(edges_[a].to, edges_[b].from);
    return distance(edges_[a].to, edges_[b].from) >= kUnreachable ? inf : between + street_s_[b];
  }
  std::vector<double> seconds;
  std::vector<int32_t> first;
  turn_.graph->shortest_from(turn_.edge_street[a], street_s_, seconds, first);
  return seconds[turn_.edge_street[b]];
}

// The first street into the junction long enough to stop on, else the longest; with turns
// streets SUMO can drive around from come first.
void StreetGraph::choose_parking_edges() {
  auto kept = [&](int e) { return !turn_.graph || turn_.street_kept[turn_.edge_street[e]]; };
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
  if (!turn_.graph)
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

int StreetGraph::nearest_node(double x, double y, double* distance_m) const {
  return nearest_.nearest(nodes_, x, y, distance_m);
}

StreetGraph load_street_graph(const std::string& net_path, const GraphOptions& options) {
  return StreetGraph(read_sumo_net(net_path, options.vehicle_class, options.signal_program_files), options);
}

}  // namespace fleetplay
