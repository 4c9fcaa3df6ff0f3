#include "run/sumo_scenario_world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <unordered_set>

#include "config/sumocfg_scenario.h"
#include "graph/sumo_net.h"
#include "policy/rollout_options.h"
#include "run/ride_edges.h"
#include "run/sumo_launch.h"
#include "sumo/sumo_bridge.h"
#include "sumo_files/sumocfg.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

// Waits up to `seconds` until `path` ends with `closing` (a file another process finishes).
void wait_for_complete_xml(const std::string& path, const std::string& closing, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream in(path, std::ios::ate);
    if (in) {
      const std::streamoff size = in.tellg();
      if (size >= static_cast<std::streamoff>(closing.size() + 1)) {
        in.seekg(size - static_cast<std::streamoff>(closing.size() + 2));
        std::string tail((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (tail.find(closing) != std::string::npos) return;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::fprintf(stderr, "fleetplay: warning: %s was not complete after %.0f s\n", path.c_str(), seconds);
}

}  // namespace

SumoScenarioWorld::SumoScenarioWorld(const Scenario& scenario, const SumoScenarioOptions& options)
    : scenario_(&scenario),
      options_(options),
      online_(scenario.graph->num_nodes(), scenario.epoch_s, scenario.demands.front().max_per_epoch()) {
  ensure_sumo_home();
  const std::string& cfg = options_.sumo.sumocfg;
  if (cfg.empty())
    throw InputError("world sumo-scenario runs a SUMO user's configuration: give --sumocfg FILE.sumocfg");
  if (!std::filesystem::exists(cfg)) throw InputError(cfg, 0, "cannot open the SUMO configuration");
  if (delegated() && scenario.max_wait_min > 0)
    throw InputError("demand.max_wait_min works with fleetplay's dispatcher in world sumo-scenario: SUMO's dispatcher "
                     "(" + options_.sumo.dispatcher + ") keeps the scenario's persons, and the controller cannot see "
                     "which of them it has dispatched");
  files_ = sumocfg_taxi_files(cfg);
  // SUMO refuses a taxi ride from or to a street no lane of which permits taxis (it stops the
  // whole simulation): said before it starts, with the person and where it is written.
  {
    const SumoNet net = read_sumo_net(scenario.net_path, "taxi");
    std::unordered_set<std::string> drivable;
    for (const NetEdge& e : net.edges) drivable.insert(e.id);
    for (const TaxiRide& ride : files_.rides)
      for (const std::string* edge : {&ride.from_edge, &ride.to_edge})
        if (!drivable.count(*edge))
          throw InputError(ride.file, ride.line, "person " + ride.person + " rides a taxi from " + ride.from_edge +
                                                     " to " + ride.to_edge + ", but no lane of " + *edge +
                                                     " permits taxis: SUMO refuses the scenario");
  }
  begin_s_ = sumocfg_seconds(cfg, "begin", 0);
  last_depart_s_ = files_.rides.empty() ? begin_s_ : files_.rides.back().depart_s;
  if (options.sumo.refresh_edge_times_s > 0) live_graph_ = std::make_unique<StreetGraph>(*scenario.graph);
  // Its own model: the scenario's, on the live graph if any, with the rides of its persons.
  model_ = std::make_unique<PlanningModel>(live_graph_ ? *live_graph_ : *scenario.graph,
                                           scenario.model->dropoff_epochs(), scenario.model->abandonment());
  const StreetGraph& g = *scenario.graph;
  for (int e = 0; e < g.num_edges(); ++e) edge_index_.emplace(g.edge(e).id, e);
}

SumoScenarioWorld::~SumoScenarioWorld() = default;

void SumoScenarioWorld::reset(const EpisodeDraw& /*draw: the scenario brings its own*/, uint64_t seed) {
  session_.prepare(options_.sumo.out_dir);
  const long seed_value = static_cast<long>(seed);
  session_.start(options_.sumo.bridge,
                 sumo_scenario_launch(options_.sumo.sumocfg, options_.sumo, scenario_->epoch_s,
                                      options_.seed_simulator ? &seed_value : nullptr, session_.out_dir()));
  if (live_graph_) *live_graph_ = *scenario_->graph;  // every episode from the scenario's times
  model_->clear_ride_deltas();
  taxis_.begin(session_.sumo(), graph(), files_.taxi_vtypes.empty() ? "DEFAULT_VEHTYPE" : files_.taxi_vtypes.front());
  meter_ = SumoFleetMeter();
  taxis_.set_meter(&meter_);
  requests_ = SumoRequests();
  by_reservation_.clear();
  node_of_edge_.clear();
  fleet_seen_.clear();
  online_ = OnlineDemand(graph().num_nodes(), scenario_->epoch_s, scenario_->demands.front().max_per_epoch());
  demand_ = scenario_->demands.front().name == "online" ? online_.model() : scenario_->demands.front();
  k_ = 0;
  teleports_ = 0;
  shift_ends_ = 0;
  finished_ = false;
  next_refresh_s_ = begin_s_ + options_.sumo.refresh_edge_times_s;
  state_ = State();
  session_.step_to(now_s() + kSumoStep_s);  // the first decision
  if (!delegated()) poll_reservations();
  update_demand();
}

int SumoScenarioWorld::node_of_edge(const std::string& edge) {
  const auto it = edge_index_.find(edge);
  if (it != edge_index_.end()) return graph().edge(it->second).to;
  // A street the graph lacks (not drivable by taxis, or outside the part SUMO connects): the
  // junction nearest to its end, as SUMO draws it.
  const auto known = node_of_edge_.find(edge);
  if (known != node_of_edge_.end()) return known->second;
  double x = 0, y = 0;
  int node = 0;
  if (session_.sumo().edge_end(edge, x, y)) node = std::max(0, graph().nearest_node(x, y));
  return node_of_edge_[edge] = node;
}

int SumoScenarioWorld::pickup_node(const std::string& edge, double pos) {
  // A person waiting near a street's start is met by a taxi coming from the junction before
  // it; one near its end, at the junction it leads to (where a taxi "at" that junction parks).
  const auto it = edge_index_.find(edge);
  if (it != edge_index_.end() && pos < graph().edge(it->second).length_m / 2) return graph().edge(it->second).from;
  return node_of_edge(edge);
}

int SumoScenarioWorld::ride_delta_epochs(const ReservationInfo& r, int pickup, int dropoff) const {
  // The taxi drives the rest of the person's street, then to the end of the street asked
  // for: from a street leading away, or to one entered from the far side, that is blocks
  // more than the shortest path between the two junctions; where the junctions' own paths
  // begin with a turn the person's street does not need, less.
  const auto from = edge_index_.find(r.from_edge), to = edge_index_.find(r.to_edge);
  if (from == edge_index_.end() || to == edge_index_.end() || from->second == to->second) return 0;
  const StreetGraph& g = graph();
  const GraphEdge& e = g.edge(from->second);
  const double ride_s = std::max(0.0, e.length_m - r.depart_pos) / e.speed_ms + g.seconds_between_edges(from->second, to->second);
  if (!std::isfinite(ride_s)) return 0;
  const int ride = std::max(pickup == dropoff ? 0 : 1, static_cast<int>(std::lround(ride_s / scenario_->epoch_s)));
  return ride - g.distance(pickup, dropoff);
}

void SumoScenarioWorld::sync_fleet() {
  SumoBridge& sumo = session_.sumo();
  const double now = now_s();
  std::vector<std::string> active;
  for (const std::string& id : sumo.taxi_fleet()) {
    if (std::find(fleet_seen_.begin(), fleet_seen_.end(), id) == fleet_seen_.end()) fleet_seen_.push_back(id);
    if (now < shift_end_s(files_, id, sumo.vehicle_type(id))) active.push_back(id);
  }
  for (size_t l = taxis_.size(); l-- > 0;) {
    const std::string id = taxis_.ids()[l];
    if (std::find(active.begin(), active.end(), id) != active.end()) continue;
    const std::vector<std::string> fleet = sumo.taxi_fleet();
    if (std::find(fleet.begin(), fleet.end(), id) != fleet.end()) {
      ++shift_ends_;
      if (options_.sumo.verbose) std::fprintf(stderr, "sumo: %s ended its shift at %.0f s\n", id.c_str(), now);
    }
    taxis_.remove(l);
  }
  const std::vector<std::string>& ids = taxis_.ids();
  for (const std::string& id : active)
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) taxis_.add(id, node_of_edge(sumo.taxi(id).edge), true);
}

void SumoScenarioWorld::poll_reservations() {
  SumoBridge& sumo = session_.sumo();
  entered_.clear();
  for (const ReservationInfo& r : sumo.reservations()) {
    const auto known = by_reservation_.find(r.id);
    if (known != by_reservation_.end()) {
      // Listed again unassigned (its taxi's shift ended before the pickup): outstanding again.
      requests_.live[known->second].state = r.state;
      continue;
    }
    LiveRequest q;
    q.request.id = static_cast<int32_t>(requests_.live.size());
    q.request.pickup = pickup_node(r.from_edge, r.depart_pos);
    q.request.dropoff = node_of_edge(r.to_edge);
    model_->set_ride_delta(q.request.id, ride_delta_epochs(r, q.request.pickup, q.request.dropoff));
    q.request.arrival = k_;
    q.person = r.person;
    q.reservation = r.id;
    q.state = r.state;
    q.injected_s = r.reservation_s;
    const auto to = edge_index_.find(r.to_edge);
    q.dropoff_edge = to != edge_index_.end() ? to->second : taxis_.parking_edge(q.request.dropoff);
    // A ride SUMO's taxis cannot give: from or to a street the fleet cannot reach and leave
    // (no lane for taxis, a dead end).
    const char* why = !taxis_.can_reach(r.from_edge) || !taxis_.can_reach(r.to_edge)
                          ? "starts or ends where SUMO cannot take the fleet and back (no lane for taxis, a dead end)"
                          : nullptr;
    if (why) {
      q.rejected = true;
      ++requests_.rejected;
      std::fprintf(stderr, "fleetplay: warning: %s's taxi ride from %s to %s %s: left to wait\n", q.person.c_str(),
                   r.from_edge.c_str(), r.to_edge.c_str(), why);
    } else {
      entered_.push_back(q.request);
    }
    for (const std::string& p : r.persons) requests_.by_person[p] = requests_.live.size();
    by_reservation_[r.id] = requests_.live.size();
    requests_.live.push_back(q);
  }
}

void SumoScenarioWorld::update_demand() {
  if (scenario_->demands.front().name == "online") {
    std::vector<std::pair<int, int>> seen;
    for (const Request& r : entered_) seen.emplace_back(r.pickup, r.dropoff);
    if (k_ > 0) online_.observe_epoch(seen);
    demand_ = online_.model();
    return;
  }
  // A demand file of hourly models (h00..h23): the one of the hour the scenario is in.
  char hour[8];
  std::snprintf(hour, sizeof hour, "h%02d", static_cast<int>(std::floor(now_s() / 3600.0)) % 24);
  for (const DemandModel& m : scenario_->demands)
    if (m.name == hour && demand_.name != hour) demand_ = m;
}

const State& SumoScenarioWorld::observe() {
  state_.time = k_;
  if (delegated()) {  // SUMO's dispatcher has the taxis and the requests
    state_.agents.clear();
    state_.outstanding.clear();
    return state_;
  }
  SumoBridge& sumo = session_.sumo();
  const double now = now_s() + kSumoStep_s;
  if (live_graph_ && now >= next_refresh_s_) {
    follow_sumo_street_times(sumo, *scenario_->graph, *live_graph_);
    next_refresh_s_ += options_.sumo.refresh_edge_times_s;
  }
  sync_fleet();
  // Boardings at epoch resolution, for when SUMO's tripinfo is not there to read.
  std::vector<std::string> dispatched;
  for (const LiveRequest& q : requests_.live)
    if (q.assigned()) dispatched.push_back(q.person);
  if (!dispatched.empty())
    for (const std::string& p : sumo.boarded(dispatched)) {
      LiveRequest& q = requests_.live[requests_.by_person.at(p)];
      q.state |= 8;
      q.boarded_s = now;
    }
  if (scenario_->max_wait_min > 0) requests_.abandon(sumo, scenario_->max_wait_min * 60, now);
  taxis_.read(graph(), scenario_->epoch_s, scenario_->dropoff_s, now, requests_,
              options_.sumo.gui || !options_.sumo.connect.empty(), state_.agents);
  state_.outstanding.clear();
  for (const LiveRequest& q : requests_.live)
    if (q.waiting()) state_.outstanding.push_back(q.request);
  state_.next_request_id = static_cast<int32_t>(requests_.live.size());
  return state_;
}

void SumoScenarioWorld::apply(const Controls& controls) {
  taxis_.apply(planning_model(), state_, controls, requests_, now_s() + kSumoStep_s, options_.sumo.verbose);
}

const std::vector<Request>& SumoScenarioWorld::advance() {
  SumoBridge& sumo = session_.sumo();
  for (const std::string& v : sumo.teleporting()) {
    ++teleports_;
    if (options_.sumo.verbose) std::fprintf(stderr, "sumo: %s teleported at %.0f s\n", v.c_str(), now_s());
  }
  ++k_;
  session_.step_to(now_s() + kSumoStep_s);
  entered_.clear();
  if (!delegated()) poll_reservations();
  else
    for (const std::string& id : sumo.taxi_fleet()) {  // whose rides tripinfo's taxi rides are
      if (std::find(fleet_seen_.begin(), fleet_seen_.end(), id) == fleet_seen_.end()) fleet_seen_.push_back(id);
      meter_.observe(id, sumo.taxi(id));  // and what they drove
    }
  update_demand();
  // Over when every taxi person of the route files has departed, none is left in the
  // simulation (waiting persons SUMO's expected number leaves out), and SUMO expects nothing
  // more (idle taxis it does not count).
  finished_ = now_s() >= last_depart_s_ &&
              session_.timed([&] { return sumo.person_count() == 0 && sumo.expected_number() == 0; });
  return entered_;
}

EpisodeResult SumoScenarioWorld::finish() {
  const double end = now_s() + kSumoStep_s;
  session_.close();
  EpisodeResult r;
  if (!session_.out_dir().empty()) {
    std::unordered_map<std::string, ScenarioPerson> persons;
    for (const TaxiRide& ride : files_.rides)
      persons[ride.person] = {pickup_node(ride.from_edge, 0), node_of_edge(ride.to_edge), ride.from_edge, ride.to_edge, false};
    for (const auto& [person, i] : requests_.by_person) {
      const LiveRequest& q = requests_.live[i];
      ScenarioPerson& p = persons[person];
      p.pickup = q.request.pickup, p.dropoff = q.request.dropoff, p.rejected = q.rejected;
    }
    const std::string tripinfo = !options_.sumo.connect.empty() ? options_.tripinfo : session_.out_dir() + "/tripinfo.xml";
    // The user's SUMO writes it as it ends, after this client has gone: give it a moment.
    if (!options_.sumo.connect.empty() && !tripinfo.empty()) wait_for_complete_xml(tripinfo, "</tripinfos>", 20.0);
    if (!measure_scenario_waits(persons, fleet_seen_, requests_, tripinfo, end, r) && options_.sumo.connect.empty())
      std::fprintf(stderr, "fleetplay: warning: cannot read SUMO's %s: the waits are as polled every epoch\n",
                   tripinfo.c_str());
  }
  if (shift_ends_)
    std::fprintf(stderr, "fleetplay: note: %d taxi(s) ended their shift during the run (device.taxi.end)\n", shift_ends_);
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

void register_sumo_scenario_world(WorldRegistry& registry) {
  WorldInfo w;
  w.name = "sumo-scenario";
  w.summary = "a SUMO user's own scenario as it is (run --sumocfg): its taxis, its persons, its traffic; fleetplay "
              "dispatches its taxis, SUMO's tripinfo measures the waits";
  w.simulator = true;
  w.thread_safe = false;
  w.own_demand = true;
  w.dispatchers = sumo_dispatchers();
  w.policy_defaults = user_scenario_lookahead_defaults();
  w.make = [](const Scenario& scenario, const ScenarioConfig& config, const WorldSettings& s) -> std::unique_ptr<World> {
    SumoScenarioOptions o;
    o.sumo = sumo_world_options(config, s);
    o.seed_simulator = s.seed_simulator;
    o.tripinfo = s.tripinfo;
    return std::make_unique<SumoScenarioWorld>(scenario, o);
  };
  registry.add(std::move(w));
}

}  // namespace fleetplay
