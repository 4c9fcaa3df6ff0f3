#include "run/sumo_world.h"

#include <pugixml.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unordered_map>

#include "policy/registry.h"
#include "run/ride_edges.h"
#include "sumo/sumo_bridge.h"
#include "util/input_error.h"

namespace fleetplay {
namespace fs = std::filesystem;
namespace {

const char* kSumoDispatchers[] = {"greedy", "greedyClosest", "greedyShared", "routeExtension"};

// One injected request and what SUMO made of it.
struct LiveRequest {
  Request request;
  std::string person;
  double injected_s = 0;
  bool rejected = false;
  std::string reservation;  // SUMO's reservation id once seen
  int state = 0;            // last reservation state seen
  double boarded_s = -1;    // from polling (epoch resolution) or tripinfo (exact)
};

// Boarding times from SUMO's tripinfo: personinfo/ride@depart (-1 while never boarded).
void read_boardings(const std::string& path, std::unordered_map<std::string, double>& boarded) {
  pugi::xml_document doc;
  if (!doc.load_file(path.c_str())) return;
  for (const pugi::xml_node p : doc.child("tripinfos").children("personinfo"))
    for (const pugi::xml_node ride : p.children("ride")) {
      const double depart = ride.attribute("depart").as_double(-1);
      if (depart >= 0) boarded[p.attribute("id").value()] = depart;
      break;
    }
}

}  // namespace

SumoWorldOptions sumo_world_options(const ScenarioConfig& config) {
  SumoWorldOptions o;
  o.bridge = config.sumo.bridge;
  o.sumocfg = config.sumo.sumocfg;
  o.vtype_file = config.sumo.vtype_file;
  o.vtype = config.sumo.vtype;
  o.refresh_edge_times_s = config.sumo.refresh_edge_times_s;
  return o;
}

bool is_sumo_dispatcher(const std::string& policy) {
  if (policy.rfind("sumo:", 0) != 0) return false;
  for (const char* d : kSumoDispatchers)
    if (policy.substr(5) == d) return true;
  return false;
}

EpisodeResult run_sumo_episode(const Scenario& scenario, const DemandModel& demand, const std::string& policy_name,
                               uint64_t seed, const SumoWorldOptions& options, int policy_threads,
                               EpisodeResult* partial) {
  return run_sumo_episode(scenario, demand, draw_episode(scenario, demand, seed), policy_name, seed, options,
                          policy_threads, partial);
}

EpisodeResult run_sumo_episode(const Scenario& scenario, const DemandModel& demand, const EpisodeDraw& draw,
                               const std::string& policy_name, uint64_t seed, const SumoWorldOptions& options,
                               int policy_threads, EpisodeResult* partial) {
  ensure_sumo_home();
  // The planning model the policy plans on: the scenario's, or a private copy whose edge
  // times follow SUMO's current travel times.
  std::unique_ptr<StreetGraph> live_graph;
  std::unique_ptr<PlanningModel> live_model;
  if (options.refresh_edge_times_s > 0) {
    live_graph = std::make_unique<StreetGraph>(*scenario.graph);
    live_model = std::make_unique<PlanningModel>(*live_graph);
  }
  const StreetGraph& g = live_graph ? *live_graph : *scenario.graph;
  const bool sumo_dispatch = is_sumo_dispatcher(policy_name);
  if (!sumo_dispatch) check_policy_names({policy_name});
  if (!options.sumocfg.empty() && !fs::exists(options.sumocfg)) throw InputError(options.sumocfg, 0, "cannot open the SUMO configuration");
  if (options.sumocfg.empty() && !fs::exists(scenario.net_path)) throw InputError(scenario.net_path, 0, "cannot open the SUMO network");
  if (options.sumocfg.empty() && !fs::exists(options.vtype_file)) throw InputError(options.vtype_file, 0, "cannot open the taxi type file");

  std::string out_dir = options.out_dir;
  const bool temporary = out_dir.empty();
  if (temporary) {
    char tmpl[] = "/tmp/fleetplay-sumo-XXXXXX";
    if (!mkdtemp(tmpl)) throw InputError("cannot create a temporary folder for SUMO's outputs");
    out_dir = tmpl;
  }
  fs::create_directories(out_dir);
  const std::string tripinfo = out_dir + "/tripinfo.xml";
  const double epoch = scenario.epoch_s, horizon_s = scenario.horizon * epoch;

  SumoLaunch launch;
  launch.gui = options.gui;
  launch.connect = options.connect;
  if (!options.sumocfg.empty()) launch.args = {"-c", options.sumocfg};
  else launch.args = {"-n", scenario.net_path, "-a", options.vtype_file};
  const std::vector<std::string> common = {
      "--device.taxi.dispatch-algorithm", sumo_dispatch ? policy_name.substr(5) : "traci",
      "--device.taxi.dispatch-period", std::to_string(epoch),
      "--device.taxi.idle-algorithm", "stop",
      "--seed", std::to_string(seed % 2147483647),
      "--begin", "0", "--step-length", "1",
      "--tripinfo-output", tripinfo, "--tripinfo-output.write-unfinished", "true",
      "--no-step-log", "true", "--duration-log.disable", "true", "--no-warnings", options.verbose ? "false" : "true"};
  launch.args.insert(launch.args.end(), common.begin(), common.end());
  launch.args.insert(launch.args.end(), options.extra_args.begin(), options.extra_args.end());

  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  double simulator_s = 0;
  auto timed = [&simulator_s](auto&& f) {
    const auto t0 = Clock::now();
    f();
    simulator_s += std::chrono::duration<double>(Clock::now() - t0).count();
  };
  std::unique_ptr<SumoBridge> sumo = make_sumo_bridge(options.bridge);
  try {
    timed([&] { sumo->start(launch); });
  } catch (const SumoError& e) {
    throw InputError(std::string("SUMO failed to start: ") + e.what());
  }

  const std::vector<int> in_edge = parking_edges(g);
  std::unordered_map<std::string, int> edge_index;
  for (int e = 0; e < g.num_edges(); ++e) edge_index.emplace(g.edge(e).id, e);
  double mean_speed = 0;
  for (const auto& e : g.edges()) mean_speed += e.speed_ms / g.num_edges();
  double dropoff_s = 0;
  try {
    dropoff_s = std::atof(sumo->vtype_parameter(options.vtype, "device.taxi.dropOffDuration").c_str());
  } catch (const SumoError&) {
  }

  const int m = scenario.taxis;
  std::vector<std::string> taxi_id(m);
  for (int l = 0; l < m; ++l) {
    taxi_id[l] = "taxi" + std::to_string(l);
    const GraphEdge& e = g.edge(in_edge[draw.taxi_nodes[l]]);
    sumo->add_taxi(taxi_id[l], options.vtype, e.id, parking_position(e));
  }

  PolicyEnv env;
  env.model = live_model ? live_model.get() : scenario.model.get();
  env.demand = &demand;
  env.horizon = scenario.horizon;
  env.epoch_s = epoch;
  env.params = scenario.params;
  env.threads = policy_threads;
  std::unique_ptr<Policy> policy = sumo_dispatch ? nullptr : make_policy(policy_name, env);
  if (policy) {
    policy->begin_episode(initial_state(draw.taxi_nodes));
    if (policy->wants_foresight()) policy->set_foresight({draw.arrivals});
  }
  Rng policy_rng(mix_seed(seed, 0x706f6c696379ull));

  std::vector<LiveRequest> live;
  std::unordered_map<std::string, size_t> by_person;
  std::vector<int> last_node(draw.taxi_nodes.begin(), draw.taxi_nodes.end());
  std::vector<int> carrying(m, -1);  // request index dispatched to each taxi
  EpisodeResult result;
  double decision_ms_total = 0;
  int decisions = 0;
  State state;
  Controls controls;

  auto finish = [&](EpisodeResult& r) {
    std::unordered_map<std::string, double> boarded;
    read_boardings(tripinfo, boarded);
    r.requests = 0, r.served = 0, r.total_wait_min = 0;
    r.waits_min.clear();
    for (const LiveRequest& q : live) {
      if (q.rejected) continue;
      ++r.requests;
      double b = q.boarded_s;
      const auto it = boarded.find(q.person);
      if (it != boarded.end()) b = it->second;
      const bool served = b >= 0 && b <= horizon_s;
      r.served += served;
      const double wait = ((served ? b : horizon_s) - q.injected_s) / 60.0;
      r.waits_min.push_back(wait);
      r.total_wait_min += wait;
    }
    r.decision_ms_mean = decisions ? decision_ms_total / decisions : 0;
    r.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    r.simulator_s = simulator_s;
  };

  double next_refresh = options.refresh_edge_times_s;
  std::vector<int32_t> sumo_epochs(g.num_edges());
  try {
    for (int k = 0; k < scenario.horizon; ++k) {
      const double now = k * epoch;
      if (live_graph && now >= next_refresh) {
        for (int e = 0; e < g.num_edges(); ++e)
          sumo_epochs[e] = static_cast<int32_t>(std::lround(sumo->edge_travel_time(g.edge(e).id) / epoch));
        live_graph->set_edge_epochs(sumo_epochs);
        next_refresh += options.refresh_edge_times_s;
      }
      // (a) what SUMO did: reservations and taxis.
      // (SUMO's reservation list exists only under dispatch-algorithm traci.)
      for (const ReservationInfo& r : sumo_dispatch ? std::vector<ReservationInfo>() : sumo->reservations()) {
        const auto it = by_person.find(r.person);
        if (it == by_person.end()) continue;
        LiveRequest& q = live[it->second];
        q.reservation = r.id;
        q.state = r.state;
        if ((r.state & 8) && q.boarded_s < 0) q.boarded_s = now;
      }
      for (const std::string& v : sumo->teleporting()) {
        ++result.teleports;
        if (options.verbose) std::fprintf(stderr, "sumo: %s teleported at %.0f s\n", v.c_str(), now);
      }
      if (!sumo_dispatch) {
        state.time = k;
        state.agents.assign(m, Agent());
        for (int l = 0; l < m; ++l) {
          const TaxiSnapshot s = sumo->taxi(taxi_id[l]);
          Agent& a = state.agents[l];
          // The node at the end of its route: where a moving taxi arrives, and where an
          // occupied one becomes free again (the planning model lets it wait there for tau).
          const auto e = edge_index.find(s.target_edge.empty() ? s.edge : s.target_edge);
          int node = e != edge_index.end() ? g.edge(e->second).to : last_node[l];
          const double seconds_left = s.remaining_route_m / (0.8 * mean_speed);
          const int epochs_left = static_cast<int>(std::lround(seconds_left / epoch));
          if (s.taxi_state != 0 && carrying[l] >= 0) {
            const Request& r = live[carrying[l]].request;
            a.node = node;
            a.dropoff = r.dropoff;
            a.tau = std::max({1, epochs_left + static_cast<int>(std::ceil(dropoff_s / epoch)), g.distance(node, r.dropoff)});
          } else if (s.taxi_state != 0 || (!s.stopped && seconds_left > epoch)) {
            // Driving to a move target it will not reach this epoch (or finishing a ride
            // we lost track of).
            a.node = node;
            a.transit = std::max(1, epochs_left);
          } else {
            // Parked, or reaching its target within this epoch: free to decide now, so a
            // taxi going on passes the junction without stopping.
            a.node = node;
            carrying[l] = -1;
          }
          last_node[l] = a.node;
        }
        state.outstanding.clear();
        for (const LiveRequest& q : live)
          if (!q.rejected && !(q.state & (4 | 8))) state.outstanding.push_back(q.request);
        state.next_request_id = static_cast<int32_t>(live.size());
        // (b) the policy decides.
        const auto t0 = std::chrono::steady_clock::now();
        policy->decide(state, policy_rng, controls);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        decision_ms_total += ms;
        ++decisions;
        result.decision_ms_max = std::max(result.decision_ms_max, ms);
        // (c) apply the controls of available taxis.
        for (int l = 0; l < m; ++l) {
          const Agent& a = state.agents[l];
          if (!a.available() || l >= static_cast<int>(controls.size())) continue;
          const Control& c = controls[l];
          if (c.type == ControlType::kPickup) {
            const int i = PlanningModel::pickup_index(state, a.node, c.target);
            if (i < 0) continue;
            const int32_t id = state.outstanding[i].id;
            LiveRequest& q = live[id];
            if (q.reservation.empty()) continue;  // SUMO has not registered it yet
            sumo->dispatch(taxi_id[l], q.reservation);
            q.state |= 4;
            // Later agents must not board the same request this epoch.
            state.outstanding.erase(state.outstanding.begin() + i);
            carrying[l] = id;
          } else if (c.type == ControlType::kMove) {
            const int e = g.edge_between(a.node, c.target);
            if (e < 0) continue;
            sumo->move_and_hold(taxi_id[l], g.edge(e).id, parking_position(g.edge(e)));
          }
        }
      }
      // (d) this epoch's new requests.
      for (const Request& r : draw.arrivals[k]) {
        LiveRequest q;
        q.request = r;
        q.request.id = static_cast<int32_t>(live.size());
        q.person = "req" + std::to_string(q.request.id);
        q.injected_s = now;
        const RideEdges edges = ride_edges(g, r.pickup, r.dropoff, in_edge);
        const GraphEdge& from = g.edge(edges.pickup_edge);
        const GraphEdge& to = g.edge(edges.dropoff_edge);
        if (!sumo->route_exists(from.id, to.id, options.vtype)) {
          q.rejected = true;
          ++result.rejected;
          std::fprintf(stderr, "fleetplay: warning: request %s from %s to %s has no route in SUMO: rejected\n",
                       q.person.c_str(), g.node(r.pickup).id.c_str(), g.node(r.dropoff).id.c_str());
        } else {
          sumo->add_request(q.person, from.id, pickup_position(from), to.id);
        }
        by_person[q.person] = live.size();
        live.push_back(q);
      }
      timed([&] { sumo->step_to(now + epoch); });
    }
    timed([&] { sumo->close(); });
  } catch (const SumoError&) {
    sumo->close();
    if (partial) {
      *partial = result;
      finish(*partial);
    }
    if (temporary) fs::remove_all(out_dir);
    throw;
  }
  finish(result);
  if (temporary) fs::remove_all(out_dir);
  return result;
}

}  // namespace fleetplay
