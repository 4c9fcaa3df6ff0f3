#include "run/sumo_world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "run/ride_edges.h"
#include "run/sumo_launch.h"
#include "sumo/sumo_bridge.h"
#include "util/input_error.h"

namespace fleetplay {
namespace fs = std::filesystem;
namespace {

// Runs f and adds its wall time to `total` (time inside SUMO).
template <typename F>
void timed(double& total, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

SumoWorld::SumoWorld(const Scenario& scenario, const SumoWorldOptions& options)
    : scenario_(&scenario), options_(options) {
  ensure_sumo_home();
  check_sumo_inputs(scenario, options);
  // The planning model the policy plans on: the scenario's, or a private copy whose edge
  // times follow SUMO's current travel times.
  if (options.refresh_edge_times_s > 0) {
    live_graph_ = std::make_unique<StreetGraph>(*scenario.graph);
    live_model_ = std::make_unique<PlanningModel>(*live_graph_, scenario.model->dropoff_epochs());
  }
}

SumoWorld::~SumoWorld() {
  close_simulation();
  discard_temporary_out();
}

// A temporary folder of SUMO's outputs goes once the episode is measured, and also when it
// never is (SUMO failed, the episode threw, the next reset came first).
void SumoWorld::discard_temporary_out() {
  temporary_out_.reset();
  out_dir_.clear();
}

void SumoWorld::close_simulation() {
  if (sumo_) {
    try {
      timed(simulator_s_, [&] { sumo_->close(); });
    } catch (const SumoError& e) {
      std::fprintf(stderr, "fleetplay: warning: closing SUMO: %s\n", e.what());
    }
    sumo_.reset();
  }
}

void SumoWorld::reset(const EpisodeDraw& draw, uint64_t seed) {
  close_simulation();
  discard_temporary_out();
  draw_ = &draw;
  out_dir_ = options_.out_dir;
  if (out_dir_.empty()) {
    temporary_out_ = std::make_unique<TemporaryFolder>("fleetplay-sumo");
    out_dir_ = temporary_out_->path();
  }
  fs::create_directories(out_dir_);
  simulator_s_ = 0;
  sumo_ = make_sumo_bridge(options_.bridge);
  try {
    timed(simulator_s_, [&] { sumo_->start(sumo_launch(*scenario_, options_, options_.dispatcher, seed, out_dir_)); });
  } catch (const SumoError& e) {
    sumo_.reset();
    throw InputError(std::string("SUMO failed to start: ") + e.what());
  }
  const StreetGraph& g = graph();
  in_edge_ = parking_edges(g);
  edge_index_.clear();
  for (int e = 0; e < g.num_edges(); ++e) edge_index_.emplace(g.edge(e).id, e);
  streets_into_.assign(g.num_nodes(), {});
  for (int v = 0; v < g.num_nodes(); ++v) streets_into_[v].push_back(g.edge(in_edge_[v]).id);
  for (int e = 0; e < g.num_edges(); ++e)
    if (e != in_edge_[g.edge(e).to]) streets_into_[g.edge(e).to].push_back(g.edge(e).id);
  mean_speed_ = 0;
  for (const auto& e : g.edges()) mean_speed_ += e.speed_ms / g.num_edges();
  // SUMO's taxis stop at each dropoff for device.taxi.dropOffDuration (SUMO's default 60 s:
  // "pay and collect bags"); the planning model plans with the scenario's, so SUMO is told it.
  {
    const std::string key = "device.taxi.dropOffDuration";
    char value[32];
    std::snprintf(value, sizeof value, "%g", scenario_->dropoff_s);
    std::string own;
    try {
      own = sumo_->vtype_parameter(options_.vtype, key);
    } catch (const SumoError&) {
      // read only to say that it is overridden
    }
    if (!own.empty() && std::abs(std::atof(own.c_str()) - scenario_->dropoff_s) > 1e-9 && !dropoff_noted_) {
      std::fprintf(stderr, "fleetplay: note: vType %s has %s = %s; fleetplay sets it to [sumo] dropoff_s = %s and plans with it\n",
                   options_.vtype.c_str(), key.c_str(), own.c_str(), value);
      dropoff_noted_ = true;
    }
    sumo_->set_vtype_parameter(options_.vtype, key, value);
  }
  // The hub: a street of the busiest junction. SUMO can drive between two streets when both
  // reach it and are reached from it (its strongly connected part, turn restrictions and
  // lane permissions included); the street graph alone cannot tell.
  int hub_node = 0;
  for (int v = 1; v < g.num_nodes(); ++v)
    if (g.out_degree(v) > g.out_degree(hub_node)) hub_node = v;
  hub_edge_ = g.edge(in_edge_[hub_node]).id;
  reachable_.clear();
  const int m = scenario_->taxis;
  taxi_id_.resize(m);
  last_node_.assign(draw.taxi_nodes.begin(), draw.taxi_nodes.end());
  for (int l = 0; l < m; ++l) {
    taxi_id_[l] = "taxi" + std::to_string(l);
    // A start SUMO could not leave for the rest of the city moves to the nearest junction
    // that can (same for every policy: the draw decides it).
    const int start = junction_to_hold_at(draw.taxi_nodes[l]);
    if (start != draw.taxi_nodes[l])
      std::fprintf(stderr, "fleetplay: warning: %s cannot start at junction %s (SUMO cannot drive from there to the "
                   "rest of the net): starts at %s\n", taxi_id_[l].c_str(), g.node(draw.taxi_nodes[l]).id.c_str(),
                   g.node(start).id.c_str());
    last_node_[l] = start;
    const GraphEdge& e = g.edge(in_edge_[start]);
    sumo_->add_taxi(taxi_id_[l], options_.vtype, e.id, parking_position(e));
  }
  carrying_.assign(m, -1);
  dropping_since_s_.assign(m, -1);
  requests_ = SumoRequests();
  k_ = 0;
  synced_epoch_ = -1;
  teleports_ = 0;
  unhonoured_ = 0;
  detoured_ = 0;
  illegal_ = 0;
  drift_ = 0;
  shown_colour_.assign(scenario_->taxis, -1);
  screenshot_taken_ = false;
  next_refresh_s_ = options_.refresh_edge_times_s;
  // Every episode starts from the scenario's times, whatever the last one measured.
  if (live_graph_) *live_graph_ = *scenario_->graph;
  state_ = State();
  timed(simulator_s_, [&] { sumo_->step_to(now_s()); });  // the first decision
}

double SumoWorld::now_s() const { return decision_time_s(k_, scenario_->epoch_s); }

void SumoWorld::sync_epoch() {
  if (synced_epoch_ == k_) return;
  synced_epoch_ = k_;
  const double now = now_s();
  if (live_graph_ && now >= next_refresh_s_) {
    // SUMO's estimate is the last step's mean speed on the street: a car waiting at a red
    // light makes it spike. Halfway to it each refresh, and never above 10x free flow.
    const std::vector<std::string>& streets = live_graph_->timed_streets();
    const std::vector<double>& free_flow = scenario_->graph->street_seconds();
    std::vector<double> seconds = live_graph_->street_seconds();
    for (size_t f = 0; f < streets.size(); ++f) {
      const double estimate = std::clamp(sumo_->edge_travel_time(streets[f]), free_flow[f], 10 * free_flow[f]);
      seconds[f] = 0.5 * (seconds[f] + estimate);
    }
    live_graph_->set_street_seconds(seconds);
    next_refresh_s_ += options_.refresh_edge_times_s;
  }
  // SUMO's reservation list exists only under dispatch-algorithm traci.
  if (!delegated()) {
    for (const ReservationInfo& r : sumo_->reservations()) {
      const auto it = requests_.by_person.find(r.person);
      if (it == requests_.by_person.end()) continue;
      LiveRequest& q = requests_.live[it->second];
      q.reservation = r.id;
      q.state = r.state;
    }
    // Boardings at epoch resolution, for when SUMO's tripinfo is not there to read (a
    // server of the user's writes it only when it ends).
    std::vector<std::string> dispatched;
    for (const LiveRequest& q : requests_.live)
      if ((q.state & 4) && !(q.state & 8)) dispatched.push_back(q.person);
    if (!dispatched.empty())
      for (const std::string& p : sumo_->boarded(dispatched)) {
        LiveRequest& q = requests_.live[requests_.by_person.at(p)];
        q.state |= 8;
        q.boarded_s = now;
      }
  }
  for (const std::string& v : sumo_->teleporting()) {
    ++teleports_;
    if (options_.verbose) std::fprintf(stderr, "sumo: %s teleported at %.0f s\n", v.c_str(), now);
  }
}

int SumoWorld::junction_to_hold_at(int node) {
  const StreetGraph& g = graph();
  if (fleet_can_reach(g.edge(in_edge_[node]).id)) return node;
  int best = -1;
  for (int v = 0; v < g.num_nodes(); ++v)
    if ((best < 0 || g.distance(node, v) < g.distance(node, best)) && fleet_can_reach(g.edge(in_edge_[v]).id)) best = v;
  return best >= 0 ? best : node;
}

bool SumoWorld::fleet_can_reach(const std::string& edge) {
  const auto it = reachable_.find(edge);
  if (it != reachable_.end()) return it->second;
  const bool both = sumo_->route_exists(hub_edge_, edge, options_.vtype) && sumo_->route_exists(edge, hub_edge_, options_.vtype);
  return reachable_[edge] = both;
}

const State& SumoWorld::observe() {
  if (delegated()) {  // SUMO's dispatcher has the taxis and the requests
    state_ = State();
    state_.time = k_;
    return state_;
  }
  sync_epoch();
  read_taxis();
  state_.outstanding.clear();
  for (const LiveRequest& q : requests_.live)
    if (!q.rejected && !(q.state & (4 | 8))) state_.outstanding.push_back(q.request);
  state_.next_request_id = static_cast<int32_t>(requests_.live.size());
  return state_;
}

void SumoWorld::read_taxis() {
  const StreetGraph& g = graph();
  const double epoch = scenario_->epoch_s;
  const double now = now_s();
  const int m = scenario_->taxis;
  state_.time = k_;
  state_.agents.assign(m, Agent());
  // A taxi whose route ran out without a stop (SUMO removes it) is put back where it was
  // last seen: the fleet never shrinks.
  for (const std::string& id : sumo_->missing(taxi_id_)) {
    const int l = static_cast<int>(std::find(taxi_id_.begin(), taxi_id_.end(), id) - taxi_id_.begin());
    last_node_[l] = junction_to_hold_at(last_node_[l]);  // not back into a street SUMO cannot leave
    const GraphEdge& e = g.edge(in_edge_[last_node_[l]]);
    sumo_->add_taxi(id, options_.vtype, e.id, parking_position(e));
    carrying_[l] = -1;
    dropping_since_s_[l] = -1;
    ++teleports_;
    std::fprintf(stderr, "fleetplay: warning: SUMO removed %s at %.0f s (its route ended); put back at junction %s\n",
                 id.c_str(), now, g.node(last_node_[l]).id.c_str());
  }
  for (int l = 0; l < m; ++l) {
    const TaxiSnapshot s = sumo_->taxi(taxi_id_[l]);
    Agent& a = state_.agents[l];
    // The node at the end of its route: where a moving taxi arrives, and where an occupied
    // one becomes free again (the planning model lets it wait there for tau).
    const auto e = edge_index_.find(s.target_edge.empty() ? s.edge : s.target_edge);
    a.node = e != edge_index_.end() ? g.edge(e->second).to : last_node_[l];
    // The street it arrives by: which moves SUMO can drive from there without a detour.
    a.street = e != edge_index_.end() ? e->second : -1;
    // Drift: what SUMO shows that the planning state cannot say (a street the graph lacks,
    // a passenger on board of a taxi with no ride recorded).
    if (e == edge_index_.end() || ((s.taxi_state & 2) && carrying_[l] < 0)) ++drift_;
    const double seconds_left = s.remaining_route_m / (0.8 * mean_speed_);
    const int epochs_left = static_cast<int>(std::lround(seconds_left / epoch));
    if (s.taxi_state != 0 && carrying_[l] >= 0) {
      const LiveRequest& q = requests_.live[carrying_[l]];
      a.dropoff = q.request.dropoff;
      // The drive to the dropoff and then its whole stop, or, standing there, what is left of it.
      double stop_left_s = scenario_->dropoff_s;
      int drive = std::max(epochs_left, g.distance(a.node, a.dropoff));
      if (s.stopped && (s.taxi_state & 2) && s.edge == g.edge(q.dropoff_edge).id) {
        if (dropping_since_s_[l] < 0) dropping_since_s_[l] = now;
        stop_left_s = std::max(0.0, scenario_->dropoff_s - (now - dropping_since_s_[l]));
        drive = 0;
      } else {
        dropping_since_s_[l] = -1;
      }
      a.tau = std::max(1, drive + dropoff_epochs(stop_left_s, epoch));
    } else if (s.taxi_state != 0 || (!s.stopped && seconds_left > epoch)) {
      // Driving to a move target it will not reach this epoch (or finishing a ride we lost
      // track of).
      a.transit = std::max(1, epochs_left);
    } else {
      // Parked, or reaching its target within this epoch: free to decide now, so a taxi
      // going on passes the junction without stopping.
      carrying_[l] = -1;
      dropping_since_s_[l] = -1;
    }
    last_node_[l] = a.node;
    if (options_.gui || !options_.connect.empty()) show_state(l, s);
  }
}

// What a viewer of sumo-gui sees of a taxi: green driving empty, grey parked empty, orange
// on the way to a pickup, red carrying a passenger. Sent only when it changes.
void SumoWorld::show_state(int l, const TaxiSnapshot& s) {
  static const int kColours[4][3] = {{40, 170, 60}, {150, 150, 150}, {245, 140, 0}, {215, 30, 30}};
  const int c = s.taxi_state >= 2 ? 3 : s.taxi_state == 1 ? 2 : s.stopped ? 1 : 0;
  if (shown_colour_[l] == c) return;
  sumo_->set_colour(taxi_id_[l], kColours[c][0], kColours[c][1], kColours[c][2]);
  shown_colour_[l] = c;
}

void SumoWorld::apply(const Controls& controls) {
  const StreetGraph& g = graph();
  const int m = static_cast<int>(state_.agents.size());
  illegal_ += planning_model().illegal_controls(state_, controls);
  for (int l = 0; l < m && l < static_cast<int>(controls.size()); ++l) {
    const Agent& a = state_.agents[l];
    if (!a.available()) continue;
    const Control& c = controls[l];
    if (c.type == ControlType::kPickup) {
      const int i = PlanningModel::pickup_index(state_, a.node, c.target);
      if (i < 0) continue;
      const int32_t id = state_.outstanding[i].id;
      LiveRequest& q = requests_.live[id];
      if (q.reservation.empty()) continue;  // SUMO has not registered it yet
      if (!sumo_->dispatch(taxi_id_[l], q.reservation)) {
        ++unhonoured_;
        if (options_.verbose)
          std::fprintf(stderr, "sumo: %s refused to serve %s at %.0f s\n", taxi_id_[l].c_str(), q.person.c_str(),
                       now_s());
        continue;
      }
      q.state |= 4;
      q.taxi = taxi_id_[l];
      // Later agents must not board the same request this epoch.
      state_.outstanding.erase(state_.outstanding.begin() + i);
      carrying_[l] = id;
    } else if (c.type == ControlType::kMove) {
      const int e = g.edge_between(a.node, c.target);
      if (e < 0) continue;
      const std::vector<std::string> before = sumo_->route_ahead(taxi_id_[l]);
      const bool honoured = sumo_->move_and_hold(taxi_id_[l], g.edge(e).id, parking_position(g.edge(e)), streets_into_[c.target]);
      const std::vector<std::string> route = honoured ? sumo_->route_ahead(taxi_id_[l]) : std::vector<std::string>();
      if (honoured && detoured(a, before, route)) {
        ++detoured_;
        if (options_.verbose) {
          std::string way;
          for (const std::string& street : route) way += " " + street;
          std::fprintf(stderr, "sumo: %s drives to %s at %.0f s by a detour:%s\n", taxi_id_[l].c_str(),
                       g.edge(e).id.c_str(), now_s(), way.c_str());
        }
      }
      if (!honoured) {
        ++unhonoured_;
        if (options_.verbose)
          std::fprintf(stderr, "sumo: %s cannot park on %s at %.0f s: parked at the nearest place ahead\n",
                       taxi_id_[l].c_str(), g.edge(e).id.c_str(), now_s());
      }
    }
  }
}

// A move is driven as asked when the taxi's new route is its old one up to the street it
// arrives at its junction by, then straight onto the street asked for.
bool SumoWorld::detoured(const Agent& a, const std::vector<std::string>& before, const std::vector<std::string>& after) const {
  if (before.empty() || after.size() < 2) return false;
  size_t keep = 1;  // the street it is on
  if (a.street >= 0) {
    const auto it = std::find(before.begin(), before.end(), graph().edge(a.street).id);
    if (it != before.end()) keep = static_cast<size_t>(it - before.begin()) + 1;
  }
  return after.size() != keep + 1 || !std::equal(before.begin(), before.begin() + keep, after.begin());
}

void SumoWorld::inject(const std::vector<Request>& arrivals, double now) {
  const StreetGraph& g = graph();
  entered_.clear();
  for (const Request& r : arrivals) {
    LiveRequest q;
    q.request = r;
    q.request.id = static_cast<int32_t>(requests_.live.size());
    q.person = "req" + std::to_string(q.request.id);
    q.injected_s = now;
    const RideEdges edges = ride_edges(g, r.pickup, r.dropoff, in_edge_);
    const GraphEdge& from = g.edge(edges.pickup_edge);
    const GraphEdge& to = g.edge(edges.dropoff_edge);
    q.dropoff_edge = edges.dropoff_edge;
    const char* why = !sumo_->route_exists(from.id, to.id, options_.vtype) ? "has no route in SUMO"
                      : !fleet_can_reach(from.id) || !fleet_can_reach(to.id)
                          ? "starts or ends where SUMO cannot take the fleet (turn restrictions, lanes)"
                          : nullptr;
    if (why) {
      q.rejected = true;
      ++requests_.rejected;
      std::fprintf(stderr, "fleetplay: warning: request %s from %s to %s %s: rejected\n", q.person.c_str(),
                   g.node(r.pickup).id.c_str(), g.node(r.dropoff).id.c_str(), why);
    } else {
      sumo_->add_request(q.person, from.id, edges.pickup_pos, to.id);
      entered_.push_back(q.request);
    }
    requests_.by_person[q.person] = requests_.live.size();
    requests_.live.push_back(q);
  }
}

const std::vector<Request>& SumoWorld::advance() {
  sync_epoch();
  ++k_;
  if (!options_.screenshot.empty() && !screenshot_taken_ && now_s() >= options_.screenshot_s) {
    sumo_->screenshot(options_.screenshot);  // written at the end of the coming step
    screenshot_taken_ = true;
  }
  // The epoch's requests appear at its end, and the next decision comes a step later
  // (appear_time_s, decision_time_s).
  const double appear_s = appear_time_s(k_ - 1, scenario_->epoch_s);
  if (appear_s > decision_time_s(k_ - 1, scenario_->epoch_s)) timed(simulator_s_, [&] { sumo_->step_to(appear_s); });
  inject(draw_->arrivals[k_ - 1], appear_s);
  timed(simulator_s_, [&] { sumo_->step_to(now_s()); });
  return entered_;
}

EpisodeResult SumoWorld::finish() {
  close_simulation();
  EpisodeResult r;
  // Nothing to measure when SUMO never ran (it failed to start): no warning about its files.
  if (!out_dir_.empty() && !requests_.live.empty())
    measure_waits(requests_, out_dir_ + "/tripinfo.xml", scenario_->horizon * scenario_->epoch_s, r);
  r.teleports = teleports_;
  r.unhonoured_controls = unhonoured_;
  r.detoured_moves = detoured_;
  r.illegal_controls = illegal_;
  r.state_drift = drift_;
  r.simulator_s = simulator_s_;
  discard_temporary_out();
  return r;
}

}  // namespace fleetplay
