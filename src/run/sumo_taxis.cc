#include "run/sumo_taxis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "run/ride_edges.h"
#include "sumo/sumo_bridge.h"

namespace fleetplay {

void SumoTaxis::begin(SumoBridge& sumo, const StreetGraph& g, const std::string& vtype) {
  sumo_ = &sumo;
  vtype_ = vtype;
  in_edge_ = fleetplay::parking_edges(g);
  edge_index_.clear();
  for (int e = 0; e < g.num_edges(); ++e) edge_index_.emplace(g.edge(e).id, e);
  streets_into_.assign(g.num_nodes(), {});
  for (int v = 0; v < g.num_nodes(); ++v) streets_into_[v].push_back(g.edge(in_edge_[v]).id);
  for (int e = 0; e < g.num_edges(); ++e)
    if (e != in_edge_[g.edge(e).to]) streets_into_[g.edge(e).to].push_back(g.edge(e).id);
  mean_speed_ = 0;
  for (const auto& e : g.edges()) mean_speed_ += e.speed_ms / g.num_edges();
  // The hub: a street of the busiest junction. SUMO can drive between two streets when both
  // reach it and are reached from it (its strongly connected part, turn restrictions and
  // lane permissions included); the street graph alone cannot tell.
  int hub_node = 0;
  for (int v = 1; v < g.num_nodes(); ++v)
    if (g.out_degree(v) > g.out_degree(hub_node)) hub_node = v;
  hub_edge_ = g.edge(in_edge_[hub_node]).id;
  reachable_.clear();
  ids_.clear();
  track_.clear();
  counts_ = SumoTaxiCounts();
}

void SumoTaxis::add(const std::string& id, int node, bool own_route) {
  ids_.push_back(id);
  Track t;
  t.last_node = node;
  t.own_route = own_route;
  track_.push_back(t);
}

void SumoTaxis::remove(size_t l) {
  ids_.erase(ids_.begin() + l);
  track_.erase(track_.begin() + l);
}

void SumoTaxis::put_back(size_t l, int node) {
  const int colour = track_[l].shown_colour;
  track_[l] = Track();
  track_[l].last_node = node;
  track_[l].shown_colour = colour;
}

int SumoTaxis::junction_to_hold_at(const StreetGraph& g, int node) {
  if (can_reach(g.edge(in_edge_[node]).id)) return node;
  int best = -1;
  for (int v = 0; v < g.num_nodes(); ++v)
    if ((best < 0 || g.distance(node, v) < g.distance(node, best)) && can_reach(g.edge(in_edge_[v]).id)) best = v;
  return best >= 0 ? best : node;
}

bool SumoTaxis::can_reach(const std::string& edge) {
  const auto it = reachable_.find(edge);
  if (it != reachable_.end()) return it->second;
  const bool both = sumo_->route_exists(hub_edge_, edge, vtype_) && sumo_->route_exists(edge, hub_edge_, vtype_);
  return reachable_[edge] = both;
}

void SumoTaxis::read(const StreetGraph& g, double epoch, double dropoff_s, double now, const SumoRequests& requests,
                     bool show, std::vector<Agent>& agents) {
  agents.assign(ids_.size(), Agent());
  for (size_t l = 0; l < ids_.size(); ++l) {
    const TaxiSnapshot s = sumo_->taxi(ids_[l]);
    if (meter_) meter_->observe(ids_[l], s);
    Agent& a = agents[l];
    Track& t = track_[l];
    // The node at the end of its route: where a moving taxi arrives, and where an occupied
    // one becomes free again (the planning model lets it wait there for tau).
    // A free taxi parked on its way (a scenario's taxi waiting at its first stop, whose trip
    // goes on beyond it) is where it stands. One still driving its scenario's route (to that
    // first stop, often the whole street it departed on) arrives at the junction its street
    // leads to: waiting for it to park there had cost every scenario's fleet its first half
    // minute (SUMO's dispatchers send such a taxi at once).
    const bool scenario_route = t.own_route && s.taxi_state == 0 && edge_index_.count(s.edge);
    const bool on_its_street = scenario_route || (s.stopped && s.taxi_state == 0 && !s.edge.empty());
    const auto e = edge_index_.find(on_its_street || s.target_edge.empty() ? s.edge : s.target_edge);
    a.node = e != edge_index_.end() ? g.edge(e->second).to : t.last_node;
    // The street it arrives by: which moves SUMO can drive from there without a detour.
    a.street = e != edge_index_.end() ? e->second : -1;
    // Drift: what SUMO shows that the planning state cannot say (a street the graph lacks,
    // a passenger on board of a taxi with no ride recorded).
    if (e == edge_index_.end() || ((s.taxi_state & 2) && t.carrying < 0)) ++counts_.drift;
    const double metres_left = scenario_route && !s.stopped
                                   ? std::max(0.0, g.edge(e->second).length_m - s.lane_position)
                                   : s.remaining_route_m;
    const double seconds_left = metres_left / (0.8 * mean_speed_);
    const int epochs_left = static_cast<int>(std::lround(seconds_left / epoch));
    if (s.taxi_state != 0 && t.carrying >= 0) {
      const LiveRequest& q = requests.live[t.carrying];
      a.dropoff = q.request.dropoff;
      // The drive to the dropoff and then its whole stop, or, standing there, what is left of it.
      double stop_left_s = dropoff_s;
      int drive = std::max(epochs_left, g.distance(a.node, a.dropoff));
      if (s.stopped && (s.taxi_state & 2) && s.edge == g.edge(q.dropoff_edge).id) {
        if (t.dropping_since_s < 0) t.dropping_since_s = now;
        stop_left_s = std::max(0.0, dropoff_s - (now - t.dropping_since_s));
        drive = 0;
      } else {
        t.dropping_since_s = -1;
      }
      a.tau = std::max(1, drive + dropoff_epochs(stop_left_s, epoch));
    } else if (s.taxi_state != 0 || (!s.stopped && seconds_left > epoch)) {
      // Driving to a move target it will not reach this epoch (or finishing a ride we lost
      // track of).
      a.transit = std::max(1, epochs_left);
    } else {
      // Parked, or reaching its target within this epoch: free to decide now, so a taxi
      // going on passes the junction without stopping.
      t.carrying = -1;
      t.dropping_since_s = -1;
    }
    t.last_node = a.node;
    if (show) show_state(l, s);
  }
}

// What a viewer of sumo-gui sees of a taxi: green driving empty, grey parked empty, orange
// on the way to a pickup, red carrying a passenger. Sent only when it changes.
void SumoTaxis::show_state(size_t l, const TaxiSnapshot& s) {
  static const int kColours[4][3] = {{40, 170, 60}, {150, 150, 150}, {245, 140, 0}, {215, 30, 30}};
  const int c = s.taxi_state >= 2 ? 3 : s.taxi_state == 1 ? 2 : s.stopped ? 1 : 0;
  if (track_[l].shown_colour == c) return;
  sumo_->set_colour(ids_[l], kColours[c][0], kColours[c][1], kColours[c][2]);
  track_[l].shown_colour = c;
}

void SumoTaxis::apply(const PlanningModel& model, State& state, const Controls& controls, SumoRequests& requests,
                      double now_s, bool verbose) {
  const StreetGraph& g = model.graph();
  const int m = static_cast<int>(state.agents.size());
  counts_.illegal += model.illegal_controls(state, controls);
  for (int l = 0; l < m && l < static_cast<int>(controls.size()); ++l) {
    const Agent& a = state.agents[l];
    if (!a.available()) continue;
    Control c = controls[l];
    int i = -1;  // in state.outstanding: the request a boarding or a dispatch serves
    if (c.type == ControlType::kPickup) {
      i = PlanningModel::pickup_index(state, a.node, c.target);
    } else if (c.type == ControlType::kDispatch) {
      i = PlanningModel::request_index(state, c.target);
      // SUMO 1.15 plans no stop for a taxi sent from the street the person waits on (past
      // the person, it must go round the block): the taxi then drives off its route's end
      // and leaves the simulation. From a street out of the person's junction it moves
      // toward the person instead, and is sent at the next decision.
      if (i >= 0 && a.street >= 0 && g.edge(a.street).from == state.outstanding[i].pickup)
        c = move_toward(g, a, state.outstanding[i].pickup);
    }
    if (c.type == ControlType::kPickup || c.type == ControlType::kDispatch) {
      // A dispatch is the same call for a person elsewhere: SUMO drives the taxi there.
      if (i < 0) continue;
      const int32_t id = state.outstanding[i].id;
      LiveRequest& q = requests.live[id];
      if (q.reservation.empty()) continue;  // SUMO has not registered it yet
      if (!sumo_->dispatch(ids_[l], q.reservation)) {
        ++counts_.unhonoured;
        if (verbose)
          std::fprintf(stderr, "sumo: %s refused to serve %s at %.0f s\n", ids_[l].c_str(), q.person.c_str(),
                       now_s);
        continue;
      }
      track_[l].own_route = false;
      q.state |= 4;
      q.taxi = ids_[l];
      // Later agents must not board the same request this epoch.
      state.outstanding.erase(state.outstanding.begin() + i);
      track_[l].carrying = id;
    } else if (c.type == ControlType::kMove) {
      const int e = g.edge_between(a.node, c.target);
      if (e < 0) continue;
      track_[l].own_route = false;
      const std::vector<std::string> before = sumo_->route_ahead(ids_[l]);
      const bool honoured = sumo_->move_and_hold(ids_[l], g.edge(e).id, parking_position(g.edge(e)), streets_into_[c.target]);
      const std::vector<std::string> route = honoured ? sumo_->route_ahead(ids_[l]) : std::vector<std::string>();
      if (honoured && detoured(g, a, before, route)) {
        ++counts_.detoured;
        if (verbose) {
          std::string way;
          for (const std::string& street : route) way += " " + street;
          std::fprintf(stderr, "sumo: %s drives to %s at %.0f s by a detour:%s\n", ids_[l].c_str(),
                       g.edge(e).id.c_str(), now_s, way.c_str());
        }
      }
      if (!honoured) {
        ++counts_.unhonoured;
        if (verbose)
          std::fprintf(stderr, "sumo: %s cannot park on %s at %.0f s: parked at the nearest place ahead\n",
                       ids_[l].c_str(), g.edge(e).id.c_str(), now_s);
      }
    }
  }
}

// A move is driven as asked when the taxi's new route is its old one up to the street it
// arrives at its junction by, then straight onto the street asked for.
bool SumoTaxis::detoured(const StreetGraph& graph, const Agent& a, const std::vector<std::string>& before, const std::vector<std::string>& after) const {
  if (before.empty() || after.size() < 2) return false;
  size_t keep = 1;  // the street it is on
  if (a.street >= 0) {
    const auto it = std::find(before.begin(), before.end(), graph.edge(a.street).id);
    if (it != before.end()) keep = static_cast<size_t>(it - before.begin()) + 1;
  }
  return after.size() != keep + 1 || !std::equal(before.begin(), before.begin() + keep, after.begin());
}

}  // namespace fleetplay
