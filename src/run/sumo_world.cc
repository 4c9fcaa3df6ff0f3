#include "run/sumo_world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <unordered_set>

#include "run/ride_edges.h"
#include "run/sumo_launch.h"
#include "sumo/sumo_bridge.h"
#include "util/input_error.h"

namespace fleetplay {
namespace fs = std::filesystem;

SumoWorld::SumoWorld(const Scenario& scenario, const SumoWorldOptions& options)
    : scenario_(&scenario), options_(options) {
  ensure_sumo_home();
  check_sumo_inputs(scenario, options);
  // The planning model the policy plans on: the scenario's, or a private copy whose edge
  // times follow SUMO's current travel times.
  if (options.refresh_edge_times_s > 0) {
    live_graph_ = std::make_unique<StreetGraph>(*scenario.graph);
    live_model_ = std::make_unique<PlanningModel>(*live_graph_, scenario.model->dropoff_epochs(), scenario.model->abandonment());
  }
}

SumoWorld::~SumoWorld() = default;

void SumoWorld::reset(const EpisodeDraw& draw, uint64_t seed) {
  session_.prepare(options_.out_dir);
  draw_ = &draw;
  session_.start(options_.bridge, sumo_launch(*scenario_, options_, options_.dispatcher, seed, session_.out_dir()));
  SumoBridge& sumo = session_.sumo();
  const StreetGraph& g = graph();
  taxis_.begin(sumo, g, options_.vtype);
  meter_ = SumoFleetMeter();
  taxis_.set_meter(&meter_);
  // SUMO's taxis stop at each dropoff for device.taxi.dropOffDuration (SUMO's default 60 s:
  // "pay and collect bags"); the planning model plans with the scenario's, so SUMO is told it.
  {
    const std::string key = "device.taxi.dropOffDuration";
    char value[32];
    std::snprintf(value, sizeof value, "%g", scenario_->dropoff_s);
    std::string own;
    try {
      own = sumo.vtype_parameter(options_.vtype, key);
    } catch (const SumoError&) {
      // read only to say that it is overridden
    }
    if (!own.empty() && std::abs(std::atof(own.c_str()) - scenario_->dropoff_s) > 1e-9 && !dropoff_noted_) {
      std::fprintf(stderr, "fleetplay: note: vType %s has %s = %s; fleetplay sets it to [sumo] dropoff_s = %s and plans with it\n",
                   options_.vtype.c_str(), key.c_str(), own.c_str(), value);
      dropoff_noted_ = true;
    }
    sumo.set_vtype_parameter(options_.vtype, key, value);
  }
  const int m = scenario_->taxis;
  for (int l = 0; l < m; ++l) {
    const std::string id = "taxi" + std::to_string(l);
    // A start SUMO could not leave for the rest of the city moves to the nearest junction
    // that can (same for every policy: the draw decides it).
    const int start = taxis_.junction_to_hold_at(g, draw.taxi_nodes[l]);
    if (start != draw.taxi_nodes[l])
      std::fprintf(stderr, "fleetplay: warning: %s cannot start at junction %s (SUMO cannot drive from there to the "
                   "rest of the net): starts at %s\n", id.c_str(), g.node(draw.taxi_nodes[l]).id.c_str(),
                   g.node(start).id.c_str());
    taxis_.add(id, start);
    const GraphEdge& e = g.edge(taxis_.parking_edge(start));
    sumo.add_taxi(id, options_.vtype, e.id, parking_position(e));
  }
  requests_ = SumoRequests();
  k_ = 0;
  synced_epoch_ = -1;
  teleports_ = 0;
  screenshot_taken_ = false;
  next_refresh_s_ = options_.refresh_edge_times_s;
  // Every episode starts from the scenario's times, whatever the last one measured.
  if (live_graph_) *live_graph_ = *scenario_->graph;
  state_ = State();
  session_.step_to(now_s());  // the first decision
}

double SumoWorld::now_s() const { return decision_time_s(k_, scenario_->epoch_s); }

void SumoWorld::sync_epoch() {
  if (synced_epoch_ == k_) return;
  synced_epoch_ = k_;
  const double now = now_s();
  if (live_graph_ && now >= next_refresh_s_) {
    follow_sumo_street_times(session_.sumo(), *scenario_->graph, *live_graph_);
    next_refresh_s_ += options_.refresh_edge_times_s;
  }
  // SUMO's reservation list exists only under dispatch-algorithm traci.
  if (!delegated()) {
    for (const ReservationInfo& r : session_.sumo().reservations()) {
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
      if (q.assigned()) dispatched.push_back(q.person);
    if (!dispatched.empty())
      for (const std::string& p : session_.sumo().boarded(dispatched)) {
        LiveRequest& q = requests_.live[requests_.by_person.at(p)];
        q.state |= 8;
        q.boarded_s = now;
      }
  }
  // A person SUMO's dispatcher has sent a taxi to stays: SUMO 1.15's taxi would wait for it
  // for ever.
  if (scenario_->max_wait_min > 0) {
    std::unordered_set<std::string> sumo_dispatched;
    if (delegated()) {
      for (const std::string& id : taxis_in_sumo()) {
        std::istringstream customers(session_.sumo().vehicle_parameter(id, "device.taxi.currentCustomers"));
        for (std::string p; customers >> p;) sumo_dispatched.insert(p);
      }
    }
    requests_.abandon(session_.sumo(), scenario_->max_wait_min * 60, now, sumo_dispatched);
  }
  for (const std::string& v : session_.sumo().teleporting()) {
    ++teleports_;
    if (options_.verbose) std::fprintf(stderr, "sumo: %s teleported at %.0f s\n", v.c_str(), now);
  }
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
    if (q.waiting()) state_.outstanding.push_back(q.request);
  state_.next_request_id = static_cast<int32_t>(requests_.live.size());
  return state_;
}

void SumoWorld::read_taxis() {
  const StreetGraph& g = graph();
  const double now = now_s();
  state_.time = k_;
  // A taxi whose route ran out without a stop (SUMO removes it) is put back where it was
  // last seen: the fleet never shrinks.
  const std::vector<std::string>& ids = taxis_.ids();
  for (const std::string& id : session_.sumo().missing(ids)) {
    const size_t l = static_cast<size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
    const int node = taxis_.junction_to_hold_at(g, taxis_.last_node(l));  // not back into a street SUMO cannot leave
    taxis_.put_back(l, node);
    const GraphEdge& e = g.edge(taxis_.parking_edge(node));
    session_.sumo().add_taxi(id, options_.vtype, e.id, parking_position(e));
    ++teleports_;
    std::fprintf(stderr, "fleetplay: warning: SUMO removed %s at %.0f s (its route ended); put back at junction %s\n",
                 id.c_str(), now, g.node(node).id.c_str());
  }
  taxis_.read(g, scenario_->epoch_s, scenario_->dropoff_s, now, requests_, options_.gui || !options_.connect.empty(),
              state_.agents);
}

void SumoWorld::apply(const Controls& controls) {
  taxis_.apply(planning_model(), state_, controls, requests_, now_s(), options_.verbose);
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
    const RideEdges edges = ride_edges(g, r.pickup, r.dropoff, taxis_.parking_edges());
    const GraphEdge& from = g.edge(edges.pickup_edge);
    const GraphEdge& to = g.edge(edges.dropoff_edge);
    q.dropoff_edge = edges.dropoff_edge;
    const char* why = !session_.sumo().route_exists(from.id, to.id, options_.vtype) ? "has no route in SUMO"
                      : !taxis_.can_reach(from.id) || !taxis_.can_reach(to.id)
                          ? "starts or ends where SUMO cannot take the fleet (turn restrictions, lanes)"
                          : nullptr;
    if (why) {
      q.rejected = true;
      ++requests_.rejected;
      std::fprintf(stderr, "fleetplay: warning: request %s from %s to %s %s: rejected\n", q.person.c_str(),
                   g.node(r.pickup).id.c_str(), g.node(r.dropoff).id.c_str(), why);
    } else {
      session_.sumo().add_request(q.person, from.id, edges.pickup_pos, to.id);
      entered_.push_back(q.request);
    }
    requests_.by_person[q.person] = requests_.live.size();
    requests_.live.push_back(q);
  }
}

const std::vector<Request>& SumoWorld::advance() {
  sync_epoch();
  if (delegated())  // the fleet measures of SUMO's dispatcher's taxis (ours: read_taxis)
    for (const std::string& id : taxis_in_sumo()) meter_.observe(id, session_.sumo().taxi(id));
  ++k_;
  if (!options_.screenshot.empty() && !screenshot_taken_ && now_s() >= options_.screenshot_s) {
    session_.sumo().screenshot(options_.screenshot);  // written at the end of the coming step
    screenshot_taken_ = true;
  }
  // The epoch's requests appear at its end, and the next decision comes a step later
  // (appear_time_s, decision_time_s).
  const double appear_s = appear_time_s(k_ - 1, scenario_->epoch_s);
  if (appear_s > decision_time_s(k_ - 1, scenario_->epoch_s)) session_.step_to(appear_s);
  inject(draw_->arrivals[k_ - 1], appear_s);
  session_.step_to(now_s());
  return entered_;
}

EpisodeResult SumoWorld::finish() {
  session_.close();
  EpisodeResult r;
  // Nothing to measure when SUMO never ran (it failed to start): no warning about its files.
  if (!session_.out_dir().empty() && !requests_.live.empty())
    measure_waits(requests_, session_.out_dir() + "/tripinfo.xml", scenario_->horizon * scenario_->epoch_s, r);
  r.fleet = meter_.measures();
  r.teleports = teleports_;
  r.unhonoured_controls = taxis_.counts().unhonoured;
  r.detoured_moves = taxis_.counts().detoured;
  r.illegal_controls = taxis_.counts().illegal;
  r.state_drift = taxis_.counts().drift;
  r.simulator_s = session_.simulator_s();
  session_.discard_out();
  return r;
}

std::vector<std::string> SumoWorld::taxis_in_sumo() {
  const std::vector<std::string> gone = session_.sumo().missing(taxis_.ids());
  std::vector<std::string> in;
  for (const std::string& id : taxis_.ids())
    if (std::find(gone.begin(), gone.end(), id) == gone.end()) in.push_back(id);
  return in;
}

}  // namespace fleetplay
