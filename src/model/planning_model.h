#pragma once
// The transition f_k and stage cost g_k of Sec. II-D, on a StreetGraph.
//
// One step from x_k under u_k with new requests r_k:
//  1. every available agent applies its control: pickup (boards a request waiting at its
//     node; the boarding takes this epoch, then tau = d(node, dropoff)), move to a
//     neighbour (taking the edge's epochs), or stay; busy agents advance one epoch along
//     the shortest path to their dropoff (tau counts down), agents on an edge advance;
//     a model with a drop-off dwell (SUMO's taxis stop dropoff_epochs at the dropoff to let
//     the passenger pay and alight) adds it to every trip: tau = d(node, dropoff) + dwell,
//     the last dwell epochs spent standing at the dropoff;
//  2. the epoch's new requests join the outstanding list;
//  3. the stage cost is g_k = |r_k| after 1 and 2: a request counts in the epoch it
//     arrives and in every later epoch until it is picked up, so sum_k g_k is the total
//     wait in epochs.
// The step allocates nothing once the state's vectors have grown to their working size:
// it is the hot path of every Monte-Carlo lookahead.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "graph/street_graph.h"
#include "model/state.h"

namespace fleetplay {

// Requests picked up in one step (for metrics); filled only when asked for.
struct PickupEvent {
  int32_t agent;
  Request request;
  int32_t delay = 0;  // epochs from this step to the boarding (a dispatch's drive), else 0
};

// A maximum wait: a request not boarded within `max_wait` epochs leaves, and instead of the
// epochs it would have waited on costs `cost` epochs once. 0: requests wait until boarded
// (the paper's model).
struct Abandonment {
  int max_wait = 0;
  int cost = 0;
  bool on() const { return max_wait > 0; }
};

class PlanningModel {
 public:
  // dropoff_epochs: the dwell at each dropoff (0 in the paper's model).
  explicit PlanningModel(const StreetGraph& graph, int dropoff_epochs = 0, Abandonment abandonment = {})
      : graph_(&graph), dropoff_epochs_(dropoff_epochs), abandonment_(abandonment) {}

  const StreetGraph& graph() const { return *graph_; }
  int dropoff_epochs() const { return dropoff_epochs_; }
  const Abandonment& abandonment() const { return abandonment_; }
  // Epochs a passenger boarded at `pickup` keeps the taxi busy: the drive and the dwell (tau).
  int trip_epochs(int pickup, int dropoff) const { return graph_->distance(pickup, dropoff) + dropoff_epochs_; }
  // The same for request r, its ride as the world measured it.
  int trip_epochs(const Request& r) const { return trip_epochs(r.pickup, r.dropoff) + ride_delta(r.id); }

  // Epochs request `id`'s ride takes beyond (negative: short of) the shortest path between
  // its junctions, where the world knows it: a SUMO person waits on a street of its own,
  // which may lead away from where it goes, and asks for a street to be taken to, which may
  // be entered from the far side. 0 for any other request (the lookahead's sampled ones).
  // Kept beside the requests, not in them: Request stays 16 bytes in the lookahead's copies.
  int32_t ride_delta(int32_t id) const {
    return id >= 0 && static_cast<size_t>(id) < ride_delta_.size() ? ride_delta_[id] : 0;
  }
  void set_ride_delta(int32_t id, int32_t delta);
  void clear_ride_deltas() { ride_delta_.clear(); }

  // Applies `controls` (one per agent) and the arrivals (their ids are assigned here from
  // state.next_request_id), advances state.time, and returns the stage cost |r_k|; with a
  // maximum wait, the requests that have waited it leave first (into `abandoned` if given),
  // each costing the abandonment's cost.
  int step(State& state, const Control* controls, const Request* arrivals, int num_arrivals,
           std::vector<PickupEvent>* pickups = nullptr, std::vector<Request>* abandoned = nullptr) const;
  int step(State& state, const Controls& controls, const std::vector<Request>& arrivals,
           std::vector<PickupEvent>* pickups = nullptr, std::vector<Request>* abandoned = nullptr) const {
    return step(state, controls.data(), arrivals.data(), static_cast<int>(arrivals.size()), pickups, abandoned);
  }

  // Step 1 for an agent carrying a passenger (tau > 0): one epoch along the shortest path to
  // its dropoff, or of its dwell there. `streets`: graph().streets_matter(), hoisted by the
  // caller out of its loop over the agents.
  inline void carry(Agent& a, bool streets) const;
  // Step 1 for a free agent's move to neighbour `target`: onto the street there, at the
  // other end after its epochs; no such street leaves it where it is.
  void move(Agent& a, int32_t target) const {
    const int e = graph_->edge_between(a.node, target);
    if (e < 0) return;
    a.transit = graph_->edge(e).epochs - 1;
    a.node = target;
    a.street = e;
  }
  // Step 1 for a free agent boarding request r, `drive` epochs away (0: at its junction):
  // busy for the drive, the ride and the dwell; a ride of no epochs leaves it free.
  void board(Agent& a, const Request& r, int drive = 0) const {
    a.tau = drive + trip_epochs(r);
    a.dropoff = a.tau > 0 ? r.dropoff : -1;
  }
  // Step 2: the epoch's new requests join the outstanding list, numbered in arrival order.
  static void add_arrivals(State& state, const Request* arrivals, int num_arrivals) {
    for (int i = 0; i < num_arrivals; ++i) {
      Request r = arrivals[i];
      r.id = state.next_request_id++;
      r.arrival = state.time;
      state.outstanding.push_back(r);
    }
  }

  // Whether `c` is a legal control for agent `l` in `state` (Sec. II-C).
  bool is_legal(const State& state, int l, const Control& c) const;
  // How many available agents' controls step() could not carry out (no such street, no
  // request left to board after the earlier agents' pickups): a policy bug, which step()
  // turns into "stay". The worlds count them into EpisodeResult::illegal_controls.
  int illegal_controls(const State& state, const Controls& controls) const;
  // U^l(x): stay, a move to each neighbour, and pickup (oldest request) when one waits at
  // the agent's node and `pickup_allowed`. An unavailable agent gets {stay} (its forced
  // move needs no decision).
  void legal_controls(const State& state, int l, bool pickup_allowed, Controls& out) const;

  // Index in state.outstanding of the request `c` would board for agent at `node`, or -1.
  static int pickup_index(const State& state, int node, int32_t request_id);
  // Index in state.outstanding of request `id`, -1 if it does not wait.
  static int request_index(const State& state, int32_t id);
  // Whether free agent l could board a request at its node that the earlier agents 0..l-1
  // do not board under `controls` (one control per agent; only those before l are read).
  static bool can_board(const State& state, int l, const Control* controls) {
    const int32_t node = state.agents[l].node;
    int waiting = 0;
    for (const Request& r : state.outstanding) waiting += r.pickup == node;
    return waiting > 0 && waiting > boarded_before(state, l, controls);
  }
  // How many requests at agent l's node the free agents 0..l-1 board under `controls`.
  static int boarded_before(const State& state, int l, const Control* controls) {
    const int32_t node = state.agents[l].node;
    int boarded = 0;
    for (int j = 0; j < l; ++j)
      boarded += controls[j].type == ControlType::kPickup && state.agents[j].available() && state.agents[j].node == node;
    return boarded;
  }

 private:
  // Control::dispatch of agent l: the request's wait over the drive there (step's cost).
  int dispatch(State& state, int l, int32_t request_id, std::vector<PickupEvent>* pickups) const;

  const StreetGraph* graph_;
  int dropoff_epochs_;
  Abandonment abandonment_;
  std::vector<int32_t> ride_delta_;  // by request id
};

void PlanningModel::carry(Agent& a, bool streets) const {
  const StreetGraph& g = *graph_;
  auto put_at_dropoff = [&g, streets](Agent& a) {
    if (a.node == a.dropoff && a.transit == 0) return;
    a.node = a.dropoff;
    a.transit = 0;
    if (streets) a.street = g.parking_edge(a.dropoff);
  };
  if (a.tau <= dropoff_epochs_ || (a.transit == 0 && a.node == a.dropoff)) {
    // At the dropoff: its dwell, or a trip time estimated from outside (e.g. SUMO) that ran
    // longer than the drive.
    put_at_dropoff(a);
    if (--a.tau == 0) a.dropoff = -1;
    return;
  }
  if (a.transit > 0) {
    --a.transit;
  } else {
    const int32_t h = g.next_hop(a.node, a.dropoff);
    // Without turns the distances chain along next hops and this is the street's time. With
    // turns they need not (distances are the permitted ways from each junction's parking
    // edge, next hops the street graph's paths): the difference can be 0 or negative, and a
    // negative transit would never count down.
    a.transit = std::max<int32_t>(0, g.distance(a.node, a.dropoff) - g.distance(h, a.dropoff) - 1);
    if (streets) a.street = g.edge_between(a.node, h);
    a.node = h;
  }
  if (--a.tau == 0) {
    put_at_dropoff(a);
    a.dropoff = -1;
  }
}

// A fresh state at time 0 with agents at `nodes`, no requests.
State initial_state(const std::vector<int32_t>& nodes);

// Agent a's move toward node `target` by a street it may take (StreetGraph::next_hop_after),
// or stay where it may take none (with turns: no permitted way on from the street it is on).
inline Control move_toward(const StreetGraph& g, const Agent& a, int32_t target) {
  const int32_t hop = g.next_hop_after(a.street, a.node, target);
  return hop >= 0 ? Control::move(hop) : Control::stay();
}

}  // namespace fleetplay
