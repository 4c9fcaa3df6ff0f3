#pragma once
// The street graph of the paper (Sec. II-A): intersections are nodes, directed streets are
// edges, one-way streets kept. Built from a SUMO network and restricted to its largest
// strongly connected component, so every node can reach every other. All-pairs shortest
// travel times (in decision epochs) and next hops are precomputed into flat n*n arrays:
// the planning model and every policy look them up in O(1) (street_graph_paths.cc computes
// them, over the net's permitted turns when asked).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "graph/nearest_node_index.h"
#include "graph/sumo_net.h"
#include "graph/turn_graph.h"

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
  // Plan with the net's lane connections (when it has them): distances from the street a
  // taxi parks on at a junction, over the turns SUMO permits the class, junction passages
  // included, in seconds rounded to epochs once per path (not once per street). Needs
  // edge_time = kFreeFlow; the paper's one-epoch streets ignore it.
  bool turns = false;
  // With turns: each turn through a traffic light also costs its mean wait at the light
  // (NetConnection::signal_s); SUMO's router, and the planned times without it, leave it out.
  bool signal_delays = false;
  // Files SUMO loads after the net whose traffic light programs replace the net's (a user's
  // SUMO configuration's additional files; read_sumo_net).
  std::vector<std::string> signal_program_files;
};

// Streets shorter than this are no place to park a taxi or to wait for one: a taxi cannot
// brake on them (OSM nets have pieces of 0.2 m) and SUMO refuses stops there.
constexpr double kMinHoldLength_m = 10.0;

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
  // With GraphOptions::turns: whether the net had connections to plan with, how many of the
  // graph's streets lie outside the largest set SUMO can drive around in (they keep
  // free-flow times and are never a planned way), and how many ordered junction pairs have
  // no permitted way between them (planned on the street graph alone).
  bool turn_aware = false;
  int turns = 0;
  int signalled_turns = 0;  // turns through a traffic light (their waits planned with signal_delays)
  int replaced_programs = 0;  // lights whose net program one of signal_program_files replaced
  int streets_outside_turns = 0;
  long pairs_without_turn_route = 0;
};

class StreetGraph {
 public:
  static constexpr int32_t kUnreachable = INT32_MAX / 4;
  // With turns, the epochs of a street SUMO cannot drive around from (see GraphReport).
  static constexpr int32_t kOutsideTurnsEpochs = 1000;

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
  int32_t neighbour(int i, int k) const { return adj_target_[adj_offset_[i] + k]; }
  int32_t neighbour_edge(int i, int k) const { return adj_edge_[adj_offset_[i] + k]; }
  // Edge index from i to j, or -1. Inline and linear: street degrees are small, and the
  // planning model's step asks for every move.
  int edge_between(int i, int j) const {
    for (int k = adj_offset_[i]; k < adj_offset_[i + 1]; ++k)
      if (adj_target_[k] == j) return adj_edge_[k];
    return -1;
  }

  // The street into i a taxi "at" i parks on, at its end: long enough to stop on where one
  // is (kMinHoldLength_m), with turns one SUMO can drive on from and back to.
  int parking_edge(int i) const { return parking_[i]; }
  // Whether a taxi can stop at i and drive on from there and back: always without turns;
  // with them, its parking street and some street out of it lie in the drivable component.
  bool servable(int i) const {
    if (!turn_.graph) return true;
    if (!turn_.street_kept[turn_.edge_street[parking_[i]]]) return false;
    for (int k = adj_offset_[i]; k < adj_offset_[i + 1]; ++k)
      if (turn_.street_kept[turn_.edge_street[adj_edge_[k]]]) return true;
    return false;
  }
  const std::vector<int32_t>& parking_edges() const { return parking_; }

  // Shortest travel time from i to j in epochs (kUnreachable never occurs after restriction).
  int32_t distance(int i, int j) const { return dist_[static_cast<size_t>(i) * n_ + j]; }
  // First node after i on a shortest path to j (j itself when adjacent, i when i == j).
  int32_t next_hop(int i, int j) const { return next_[static_cast<size_t>(i) * n_ + j]; }
  const int32_t* distance_row(int i) const { return dist_.data() + static_cast<size_t>(i) * n_; }
  // Names the tables' contents: new with every computation of the shortest paths (no two
  // computations share one), kept by copies. A cache of distances (DistanceColumns) keyed
  // by it stays right when edge times change.
  uint64_t distances_id() const { return distances_id_; }

  // Whether distances follow the net's turns (GraphOptions::turns and the net had them).
  bool turn_aware() const { return turn_.graph != nullptr; }
  // Whether the street a vehicle came by changes where it may go (may_take, next_hop_after).
  bool streets_matter() const { return !turn_.after.empty(); }
  // Whether a vehicle at `node` that came by street e (-1: unknown) may take neighbour k:
  // with turns, a street SUMO can drive on from (never into a dead end it cannot leave),
  // by a turn SUMO permits from e. The planning state is the junction; the street a taxi
  // came by decides which moves SUMO can drive without a detour around the block. Always
  // true without turns and past the 32nd neighbour.
  bool may_take(int e, int node, int k) const {
    if (k >= 32 || turn_.after.empty()) return true;
    if (!(turn_.enterable[node] >> k & 1u)) return false;
    return e < 0 || edges_[e].to != node || (turn_.after[e] >> k & 1u);
  }
  // The first node toward j from i for a vehicle that came to i by street e: next_hop(i, j)
  // where may_take allows it, else the allowed neighbour v of least epochs(i, v) +
  // distance(v, j) (the lower index on ties); -1 if none is (or i == j).
  // Inline for graphs without turns: every greedy move of the lookahead asks.
  int32_t next_hop_after(int e, int i, int j) const {
    if (!streets_matter()) return i == j ? -1 : next_hop(i, j);
    return next_hop_after_turns(e, i, j);
  }
  // Planned seconds from i to j before rounding to epochs: with turns the permitted way from
  // i's parking edge, else the sum of the path's street times.
  double travel_s(int i, int j) const { return seconds_[static_cast<size_t>(i) * n_ + j]; }
  // Seconds from the end of edge a to the end of edge b (b driven whole): with turns by the
  // ways SUMO permits, else b's time after travel_s from a's end to b's start; infinity
  // where no way leads. A search per call: for a ride, not for the lookahead.
  double seconds_between_edges(int a, int b) const;
  // With turns, whether a permitted way leads from i's parking edge into j (else distance and
  // travel_s are the street graph's: GraphReport::pairs_without_turn_route).
  bool turn_routed(int i, int j) const { return turn_.graph && turn_.routed[static_cast<size_t>(i) * n_ + j]; }

  // New travel times (epochs >= 1, one per edge); shortest paths are recomputed. Returns
  // whether anything changed. For graphs without turns.
  bool set_edge_epochs(const std::vector<int32_t>& epochs);
  // The streets whose seconds set_street_seconds takes, in its order (SUMO edge ids): the
  // graph's edges, or with turns every street of the turn graph.
  const std::vector<std::string>& timed_streets() const { return street_ids_; }
  // Their current seconds (free flow until set_street_seconds).
  const std::vector<double>& street_seconds() const { return street_s_; }
  // New seconds per timed street (e.g. SUMO's current estimates); recomputes the shortest
  // paths and returns whether any distance in epochs changed.
  bool set_street_seconds(const std::vector<double>& seconds);

  // Node index by SUMO junction id, or -1.
  int find_node(const std::string& id) const;
  // Nearest node to network coordinates (x, y), and its distance in metres.
  int nearest_node(double x, double y, double* distance_m = nullptr) const;

 private:
  int32_t next_hop_after_turns(int e, int i, int j) const;
  void build(std::vector<GraphNode> nodes, std::vector<GraphEdge> edges, const std::string& name);
  void choose_parking_edges();
  void compute_shortest_paths();
  void compute_node_paths(const std::vector<int32_t>& edge_epochs);
  void compute_turn_paths();

  GraphOptions options_;
  GraphReport report_;
  NetLocation location_;
  std::string source_;
  std::vector<GraphNode> nodes_;
  size_t n_ = 0;  // nodes_.size(), the tables' row stride: kept, not divided out per lookup
  uint64_t distances_id_ = 0;
  std::vector<GraphEdge> edges_;
  std::vector<int32_t> adj_offset_, adj_target_, adj_edge_;
  std::vector<int32_t> dist_, next_;
  std::vector<double> seconds_;       // travel_s
  std::vector<int32_t> parking_;
  std::vector<std::string> street_ids_;  // timed_streets
  std::vector<double> street_s_;         // seconds per timed street
  // With turns: the turn graph over the net's streets, each street's graph nodes (-1 when
  // dropped), whether it lies in the drivable component, and each graph edge's street.
  struct Turns {
    std::shared_ptr<const TurnGraph> graph;
    std::vector<int32_t> street_from, street_to;
    std::vector<char> street_kept;
    std::vector<char> routed;          // n * n: turn_routed
    std::vector<int32_t> edge_street;
    std::vector<uint32_t> after;       // per edge: bit k = SUMO permits the turn onto neighbour k of its end
    std::vector<uint32_t> enterable;   // per node: neighbours whose street is drivable on from
  } turn_;
  NearestNodeIndex nearest_;
};

// Reads a SUMO net and builds its street graph.
StreetGraph load_street_graph(const std::string& net_path, const GraphOptions& options = {});

}  // namespace fleetplay
