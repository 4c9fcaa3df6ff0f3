#pragma once
// The street graph of the paper (Sec. II-A): intersections are nodes, directed streets are
// edges, one-way streets kept. Built from a SUMO network and restricted to its largest
// strongly connected component, so every node can reach every other. All-pairs shortest
// travel times (in decision epochs) and next hops are precomputed into flat n*n arrays:
// the planning model and every policy look them up in O(1).
#include <cstdint>
#include <string>
#include <vector>

#include "graph/sumo_net.h"

namespace fleetplay {

// How many decision epochs one edge takes.
enum class EdgeTime {
  kOneEpoch,  // every edge one epoch: the paper's assumption
  kFreeFlow,  // SUMO's free-flow time length/speed, rounded to whole epochs (at least one)
};

struct GraphOptions {
  EdgeTime edge_time = EdgeTime::kOneEpoch;
  double epoch_s = 60.0;
  std::string vehicle_class = "taxi";
  // The largest strongly connected component must keep at least this share of the
  // junctions that touch a drivable edge; below it the net counts as disconnected (error).
  double min_kept_fraction = 0.5;
};

struct GraphNode {
  std::string id;  // SUMO junction id
  double x = 0, y = 0;
};

struct GraphEdge {
  std::string id;  // SUMO edge id
  int32_t from = -1, to = -1;
  double length_m = 0, speed_ms = 0;
  int32_t epochs = 1;
};

// What the restriction to a connected graph kept and dropped.
struct GraphReport {
  int junctions_read = 0, edges_read = 0;
  int skipped_internal_edges = 0, skipped_forbidden_edges = 0;
  int self_loops = 0, parallel_edges = 0;
  int components = 0;                // strongly connected components among junctions with edges
  std::vector<int> component_sizes;  // descending
  int isolated_junctions = 0;        // junctions without any drivable edge
  int dropped_nodes = 0, dropped_edges = 0;  // outside the largest component
};

class StreetGraph {
 public:
  static constexpr int32_t kUnreachable = INT32_MAX / 4;

  // Builds the graph from `net`; throws InputError when nothing drivable remains or the net
  // is disconnected beyond options.min_kept_fraction.
  StreetGraph(const SumoNet& net, const GraphOptions& options);
  // A graph from explicit nodes and edges (tests, synthetic maps); same restriction rules.
  StreetGraph(std::vector<GraphNode> nodes, std::vector<GraphEdge> edges,
              const GraphOptions& options, const std::string& name = "graph");

  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  const GraphNode& node(int i) const { return nodes_[i]; }
  const GraphEdge& edge(int e) const { return edges_[e]; }
  const std::vector<GraphNode>& nodes() const { return nodes_; }
  const std::vector<GraphEdge>& edges() const { return edges_; }
  const GraphReport& report() const { return report_; }
  const GraphOptions& options() const { return options_; }
  const NetLocation& location() const { return location_; }
  const std::string& source() const { return source_; }

  // Out-neighbours N(i), ascending by node index, and the matching edge indices.
  const int32_t* neighbours_begin(int i) const { return adj_target_.data() + adj_offset_[i]; }
  const int32_t* neighbours_end(int i) const { return adj_target_.data() + adj_offset_[i + 1]; }
  int out_degree(int i) const { return adj_offset_[i + 1] - adj_offset_[i]; }
  int32_t neighbour_edge(int i, int k) const { return adj_edge_[adj_offset_[i] + k]; }
  // Edge index from i to j, or -1. Inline and linear: street degrees are small, and the
  // planning model's step asks for every move.
  int edge_between(int i, int j) const {
    for (int k = adj_offset_[i]; k < adj_offset_[i + 1]; ++k)
      if (adj_target_[k] == j) return adj_edge_[k];
    return -1;
  }

  // Shortest travel time from i to j in epochs (kUnreachable never occurs after restriction).
  int32_t distance(int i, int j) const { return dist_[static_cast<size_t>(i) * nodes_.size() + j]; }
  // First node after i on a shortest path to j (j itself when adjacent, i when i == j).
  int32_t next_hop(int i, int j) const { return next_[static_cast<size_t>(i) * nodes_.size() + j]; }
  const int32_t* distance_row(int i) const { return dist_.data() + static_cast<size_t>(i) * nodes_.size(); }

  // New travel times (epochs >= 1, one per edge), e.g. SUMO's current estimates; shortest
  // paths are recomputed. Returns whether anything changed.
  bool set_edge_epochs(const std::vector<int32_t>& epochs);

  // Node index by SUMO junction id, or -1.
  int find_node(const std::string& id) const;
  // Nearest node to network coordinates (x, y), and its distance in metres.
  int nearest_node(double x, double y, double* distance_m = nullptr) const;

 private:
  void build(std::vector<GraphNode> nodes, std::vector<GraphEdge> edges, const std::string& name);
  void compute_shortest_paths();
  void build_spatial_index();

  GraphOptions options_;
  GraphReport report_;
  NetLocation location_;
  std::string source_;
  std::vector<GraphNode> nodes_;
  std::vector<GraphEdge> edges_;
  std::vector<int32_t> adj_offset_, adj_target_, adj_edge_;
  std::vector<int32_t> dist_, next_;
  // Uniform grid of node indices for nearest-node queries.
  double grid_x0_ = 0, grid_y0_ = 0, grid_cell_ = 1;
  int grid_w_ = 1, grid_h_ = 1;
  std::vector<int32_t> grid_offset_, grid_nodes_;
};

// Reads a SUMO net and builds its street graph.
StreetGraph load_street_graph(const std::string& net_path, const GraphOptions& options = {});

}  // namespace fleetplay
