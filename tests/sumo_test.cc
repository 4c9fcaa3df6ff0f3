// The co-simulation against real SUMO (no mocks): a single request on a 3x3 net is boarded when it should be, TraCI against a separately started
// sumo, both bridges agree, and SUMO's failures become clear errors.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "config/scenario_config.h"
#include "app/registries.h"
#include "policy/greedy.h"
#include "run/run_episode.h"
#include "run/sumo_launch.h"
#include "run/sumo_world.h"
#include "sumo/sumo_bridge.h"
#include "test_support.h"
#include "util/input_error.h"
#include "util/subprocess.h"

namespace fleetplay {
namespace {

ScenarioConfig default_sumo_config(int minutes) {
  ScenarioConfig c = testing::load_config(testing::source_dir() + "/configs/default.toml");
  c.horizon = minutes;  // in the config's one-minute epochs; for_world keeps the duration
  c.params.set("rollout.samples", 200);
  c.params.set("rollout-ce.samples", 100);
  c.params.set("tss.samples", 30);
  return apply_sumo_table(c);
}

SumoWorldOptions options_for(const ScenarioConfig& c, const std::string& bridge = "libsumo") {
  SumoWorldOptions o = sumo_world_options(c);
  o.bridge = bridge;
  return o;
}

// One co-simulated episode of `policy` on the draw of `seed` (or on `draw`).
EpisodeResult sumo_episode(const Scenario& s, const DemandModel& d, const std::string& policy, uint64_t seed,
                           const SumoWorldOptions& o, const EpisodeDraw* draw = nullptr, EpisodeResult* partial = nullptr) {
  // SUMO's own dispatchers ("sumo:greedyClosest") run inside the world.
  const WorldDispatcher* own = fleetplay_worlds().get("sumo").dispatcher(policy);
  SumoWorldOptions with = o;
  if (own) with.dispatcher = own->algorithm;
  SumoWorld world(s, with);
  const std::unique_ptr<Policy> p = own ? world_dispatches() : fleetplay_policies().make(policy, policy_env(s, world, d, 1));
  EpisodeOptions options;
  options.seed = seed;
  return run_episode(world, *p, draw ? *draw : draw_episode(s, d, seed), options, partial);
}

// One taxi, ten one-minute epochs, one epoch per street on `net` (the paper's setting).
Scenario one_taxi_scenario(const std::string& net) {
  Scenario s;
  s.name = "one-taxi";
  s.net_path = net;
  s.graph = std::make_shared<StreetGraph>(load_street_graph(net));
  s.model = std::make_shared<PlanningModel>(*s.graph);
  s.taxis = 1;
  s.horizon = 10;
  s.epoch_s = 60;
  s.demands.push_back(synthetic_demand(*s.graph, 1, 60, 6, "any"));
  return s;
}

// A 3x3 netgenerate grid in `dir` (junctions A0..C2, 100-m streets): its path.
std::string three_by_three_net(const std::string& dir) {
  const auto gen = testing::run_command("netgenerate --grid --grid.number=3 --grid.length=100 -o " + dir + "/grid.net.xml");
  EXPECT_EQ(gen.exit_code, 0) << gen.output;
  return dir + "/grid.net.xml";
}

// A 3x3 netgenerate grid: one taxi at a corner, one request at the opposite corner in
// epoch 0. With the paper's one-minute epochs and one epoch per edge, greedy learns of it
// in epoch 1 (it appears in SUMO at 60 s, a step before that decision), drives four edges
// (epochs 1-4) and SUMO boards it at the start of minute 5, exactly as in the planning
// model.
TEST(SumoWorld, SingleRequestOnThreeByThreeIsBoardedInMinuteFive) {
  const std::string dir = testing::temp_dir("sumo_3x3");
  Scenario s = one_taxi_scenario(three_by_three_net(dir));
  const StreetGraph& g = *s.graph;
  ASSERT_EQ(g.num_nodes(), 9);
  const int a = g.find_node("A0"), c = g.find_node("C2");
  ASSERT_GE(a, 0);
  ASSERT_GE(c, 0);
  ASSERT_EQ(g.distance(a, c), 4);
  EpisodeDraw draw;
  draw.taxi_nodes = {a};
  draw.arrivals.resize(10);
  Request r;
  r.id = 0, r.pickup = c, r.dropoff = a, r.arrival = 0;
  draw.arrivals[0].push_back(r);
  SumoWorldOptions o;
  o.vtype_file = testing::source_dir() + "/sumo_scenarios/taxi.vtype.xml";
  o.out_dir = dir + "/out";
  const EpisodeResult res = sumo_episode(s, s.demands[0], "greedy", 1, o, &draw);
  ASSERT_EQ(res.requests, 1);
  ASSERT_EQ(res.served, 1);
  // Boarded in minute 5: the taxi parks at C2 within epoch 4 and is dispatched at the start
  // of epoch 5 to the person standing on the first street towards A0.
  ASSERT_EQ(res.request_log.size(), 1u);
  EXPECT_EQ(res.request_log[0].arrival_s, 60.0);
  EXPECT_GE(res.request_log[0].boarded_s, 300.0);
  EXPECT_LT(res.request_log[0].boarded_s, 360.0);
  EXPECT_NEAR(res.waits_min[0], (res.request_log[0].boarded_s - 60.0) / 60.0, 1e-9);
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/tripinfo.xml"));
}

// A taxi on no lane: greedy's herds on the whole SF extract at 250 and 500 taxis jammed
// streets, SUMO teleported taxis out of the jams, and dispatchTaxi on one in teleport
// aborted SUMO 1.15 (an assertion in MSVehicle::updateBestLanes) and the day with it; a taxi
// put back on a street still full waits on no lane too. Here the second of two taxis added
// on the same street at once waits for the first to leave the street's start: the bridges
// leave it alone until then (no new route, no dispatch), and dispatch it once it is on the road.
TEST(SumoBridges, ATaxiNotYetOnTheRoadIsLeftAloneUntilSumoInsertsIt) {
  const std::string dir = testing::temp_dir("sumo_pending_taxi");
  Scenario s = one_taxi_scenario(three_by_three_net(dir));
  const StreetGraph& g = *s.graph;
  SumoWorldOptions o;
  o.vtype_file = testing::source_dir() + "/sumo_scenarios/taxi.vtype.xml";
  const std::string street = g.edge(g.edge_between(g.find_node("A0"), g.find_node("A1"))).id;
  const std::string pickup = g.edge(g.edge_between(g.find_node("C1"), g.find_node("C2"))).id;
  const std::string dropoff = g.edge(g.edge_between(g.find_node("B2"), g.find_node("B1"))).id;
  for (const std::string kind : {"libsumo", "traci"}) {
    std::filesystem::create_directories(dir + "/" + kind);
    std::unique_ptr<SumoBridge> b = make_sumo_bridge(kind);
    b->start(sumo_launch(s, o, "traci", 1, dir + "/" + kind));
    b->add_taxi("first", o.vtype, street, 90);
    b->add_taxi("second", o.vtype, street, 90);
    b->add_request("p", pickup, 50, dropoff);
    b->step_to(1);
    const std::vector<ReservationInfo> r = b->reservations();
    ASSERT_EQ(r.size(), 1u) << kind;
    EXPECT_FALSE(b->move_and_hold("second", pickup, 50, {})) << kind;
    EXPECT_FALSE(b->dispatch("second", r[0].id)) << kind;
    bool dispatched = false;
    for (double t = 2; t <= 30 && !dispatched; ++t) {
      b->step_to(t);
      dispatched = b->dispatch("second", r[0].id);
    }
    EXPECT_TRUE(dispatched) << kind << ": inserted once the first taxi is off the street's start";
    b->close();
  }
}

// SUMO's 8-s epochs: a taxi parked at the junction where a request appears. The controller
// learns of the request when SUMO's own dispatcher does and its taxi leaves in the same
// step, so fleetplay's auction and SUMO's greedyClosest board it at the same second (the
// same taxi drives the same way). Requests added at the epoch's start, with the controller
// deciding on the epochs, waited a whole epoch longer under fleetplay than under SUMO's
// dispatcher, which runs at the end of the step they appeared in.
TEST(SumoWorld, TheControllerSeesARequestWhenSumosDispatcherDoes) {
  const std::string dir = testing::temp_dir("sumo_parity");
  Scenario s = one_taxi_scenario(three_by_three_net(dir));
  s.taxis = 2;
  s.epoch_s = 8;
  s.horizon = 30;
  const StreetGraph& g = *s.graph;
  const int a = g.find_node("A0"), b = g.find_node("B1"), c = g.find_node("C2");
  EpisodeDraw draw;
  draw.taxi_nodes = {a, b};
  draw.arrivals.resize(s.horizon);
  Request r;
  r.id = 0, r.pickup = a, r.dropoff = c, r.arrival = 0;
  draw.arrivals[0].push_back(r);
  r.id = 1, r.pickup = b, r.dropoff = a, r.arrival = 3;
  draw.arrivals[3].push_back(r);
  SumoWorldOptions o;
  o.vtype_file = testing::source_dir() + "/sumo_scenarios/taxi.vtype.xml";
  std::vector<double> boarded;
  for (const std::string policy : {"auction", "sumo:greedyClosest"}) {
    const EpisodeResult res = sumo_episode(s, s.demands[0], policy, 1, o, &draw);
    ASSERT_EQ(res.served, 2) << policy;
    EXPECT_EQ(res.request_log[1].arrival_s, 4 * 8.0) << policy;
    EXPECT_EQ(res.request_log[1].taxi, "taxi1") << policy;
    boarded.push_back(res.request_log[1].boarded_s);
  }
  EXPECT_GT(boarded[0], 32.0);
  EXPECT_LT(boarded[0], 60.0);
  EXPECT_EQ(boarded[0], boarded[1]) << "fleetplay's auction boarded at " << boarded[0] << " s, SUMO's dispatcher at "
                                     << boarded[1] << " s";
}

// SUMO's lane connections can forbid what the street graph allows: with every turn out of
// A0->A1 deleted, a ride whose first street is A0->A1 has no route in SUMO. It is rejected
// with a warning and counted, and the episode goes on.
TEST(SumoWorld, UnroutableRequestIsRejectedAndCounted) {
  ensure_sumo_home();
  const std::string dir = testing::temp_dir("sumo_unroutable");
  three_by_three_net(dir);
  testing::write_file(dir + "/del.con.xml",
                      "<connections>\n  <delete from=\"A0A1\" to=\"A1A0\"/>\n  <delete from=\"A0A1\" to=\"A1A2\"/>\n"
                      "  <delete from=\"A0A1\" to=\"A1B1\"/>\n</connections>\n");
  const auto conv = testing::run_command("netconvert -s " + dir + "/grid.net.xml --connection-files " + dir +
                                         "/del.con.xml --no-warnings -o " + dir + "/cut.net.xml");
  ASSERT_EQ(conv.exit_code, 0) << conv.output;
  Scenario s = one_taxi_scenario(dir + "/cut.net.xml");
  const StreetGraph& g = *s.graph;
  EpisodeDraw draw;
  draw.taxi_nodes = {g.find_node("C2")};
  draw.arrivals.resize(10);
  Request bad, good;
  bad.id = 0, bad.pickup = g.find_node("A0"), bad.dropoff = g.find_node("A2"), bad.arrival = 0;
  good.id = 1, good.pickup = g.find_node("C1"), good.dropoff = g.find_node("C0"), good.arrival = 0;
  ASSERT_EQ(g.next_hop(bad.pickup, bad.dropoff), g.find_node("A1"));  // the ride starts on A0->A1
  draw.arrivals[0] = {bad, good};
  SumoWorldOptions o;
  o.vtype_file = testing::source_dir() + "/sumo_scenarios/taxi.vtype.xml";
  const EpisodeResult r = sumo_episode(s, s.demands[0], "greedy", 1, o, &draw);
  EXPECT_EQ(r.rejected, 1);
  EXPECT_EQ(r.requests, 1);
  EXPECT_EQ(r.served, 1);
}

TEST(SumoWorld, BothBridgesGiveTheSameResult) {
  const ScenarioConfig c = default_sumo_config(20);
  const Scenario s = build_scenario(c);
  const EpisodeResult lib = sumo_episode(s, s.demand("high"), "greedy", 5, options_for(c, "libsumo"));
  const EpisodeResult traci = sumo_episode(s, s.demand("high"), "greedy", 5, options_for(c, "traci"));
  EXPECT_GT(lib.served, 0);
  EXPECT_EQ(lib.requests, traci.requests);
  EXPECT_EQ(lib.served, traci.served);
  EXPECT_EQ(lib.waits_min, traci.waits_min);
  EXPECT_DOUBLE_EQ(lib.total_wait_min, traci.total_wait_min);
}

TEST(SumoWorld, EdgeTimesRefreshedFromSumo) {
  ScenarioConfig c = default_sumo_config(15);
  const Scenario s = build_scenario(c);
  SumoWorldOptions o = options_for(c);
  o.refresh_edge_times_s = 60;
  const EpisodeResult r = sumo_episode(s, s.demand("high"), "rollout", 11, o);
  EXPECT_GT(r.served, 0);
  // A control SUMO cannot carry out as asked is held at the nearest place ahead (counted,
  // never fatal). Two races cause them: a move decided while the taxi crosses its junction at
  // speed can come too late to brake for the hold on the next street, and a taxi slowing for
  // a u-turn is taken to reach its target within the epoch (at 0.8x the mean speed) and is
  // sent back along the street it is still on, past the hold's place (seen twice in this
  // episode after the drop-off stop changed rollout's plans). More than 1% of the taxi-epochs
  // would be a street the taxis systematically cannot stop on.
  EXPECT_LE(r.unhonoured_controls, s.taxis * s.horizon / 100);
  EXPECT_EQ(r.detoured_moves, 0);  // every move a permitted turn from the street the taxi came by
  // A world that ran an episode starts the next from the scenario's times, not from what the
  // last one measured: the same episode twice on one world is the same.
  SumoWorld world(s, o);
  const std::unique_ptr<Policy> p = fleetplay_policies().make("greedy", policy_env(s, world, s.demand("high"), 1));
  EpisodeOptions options;
  options.seed = 11;
  const EpisodeDraw draw = draw_episode(s, s.demand("high"), 11);
  const EpisodeResult first = run_episode(world, *p, draw, options);
  const EpisodeResult again = run_episode(world, *p, draw, options);
  EXPECT_EQ(first.waits_min, again.waits_min);
  EXPECT_GT(first.served, 0);
}

// SUMO's taxis stop at each dropoff ([sumo] dropoff_s, set as the taxi type's
// device.taxi.dropOffDuration): the planning state keeps the taxi busy for that stop,
// counting it down while the taxi stands there, and its trip as first planned ends within a
// few epochs of SUMO's.
TEST(SumoWorld, TheDropoffStopKeepsTheTaxiBusyAsLongAsSumoDoes) {
  ScenarioConfig c = default_sumo_config(12);
  c.taxis = 1;
  c.dropoff_s = 40;  // 5 epochs of 8 s
  const Scenario s = build_scenario(c);
  ASSERT_EQ(s.model->dropoff_epochs(), 5);
  const StreetGraph& g = *s.graph;
  // The taxi at the grid's corner, one request from there to the far corner.
  int far = 0;
  for (int v = 0; v < g.num_nodes(); ++v)
    if (g.distance(0, v) != StreetGraph::kUnreachable && g.distance(0, v) > g.distance(0, far)) far = v;
  EpisodeDraw draw;
  draw.taxi_nodes = {0};
  draw.arrivals.resize(s.horizon);
  Request r;
  r.id = 0, r.pickup = 0, r.dropoff = far, r.arrival = 0;
  draw.arrivals[0].push_back(r);
  SumoWorld world(s, options_for(c));
  world.reset(draw, 1);
  GreedyPolicy greedy(*s.model);
  Rng rng(1);
  Controls u;
  std::vector<int> tau;  // the taxi's tau per epoch, -1 while free
  for (int k = 0; k < s.horizon; ++k) {
    const State& x = world.observe();
    tau.push_back(x.agents[0].available() ? -1 : x.agents[0].tau);
    greedy.decide(x, rng, u);
    world.apply(u);
    world.advance();
  }
  world.finish();
  const auto first_busy = std::find_if(tau.begin(), tau.end(), [](int t) { return t > 0; });
  std::string trace;
  for (int t : tau) trace += std::to_string(t) + " ";
  SCOPED_TRACE("tau per epoch: " + trace);
  ASSERT_NE(first_busy, tau.end()) << "never boarded";
  const auto free_again = std::find(first_busy, tau.end(), -1);
  ASSERT_NE(free_again, tau.end()) << "still busy at the horizon";
  // Its last 5 busy epochs are the stop, counted down 5, 4, .. 1 (give or take the epoch
  // in which SUMO's stop began).
  const std::vector<int> last(free_again - 5, free_again);
  EXPECT_LE(last.front(), 6);
  EXPECT_GE(last.front(), 4);
  EXPECT_EQ(last.back(), 1);
  for (size_t i = 1; i < last.size(); ++i) EXPECT_LE(last[i], last[i - 1]);
  // The trip as first planned (drive + stop) ends within three epochs of SUMO's: boarding,
  // braking and the epoch the stop began in are not in the planned drive (at 0.8x the mean
  // free-flow speed).
  const int planned_free = static_cast<int>(first_busy - tau.begin()) + *first_busy;
  EXPECT_NEAR(static_cast<int>(free_again - tau.begin()), planned_free, 3);
}

TEST(SumoWorld, StreetTimesFollowSumoByDefaultOnlyWithBackgroundTraffic) {
  // The default scenario's configuration loads no routes: free flow throughout.
  ScenarioConfig c = default_sumo_config(15);
  c.sumo.refresh_edge_times_s = -1;  // unset
  EXPECT_FALSE(sumocfg_loads_routes(c.sumo.sumocfg));
  EXPECT_EQ(sumo_world_options(c).refresh_edge_times_s, 0);
  // A user's configuration with vehicles of its own: SUMO's times every kBackgroundRefresh_s.
  const std::string dir = testing::temp_dir("sumocfg_routes");
  testing::write_file(dir + "/city.sumocfg",
                      "<configuration><input><net-file value=\"city.net.xml\"/>"
                      "<route-files value=\"cars.rou.xml\"/></input></configuration>\n");
  c.sumo.sumocfg = dir + "/city.sumocfg";
  EXPECT_TRUE(sumocfg_loads_routes(c.sumo.sumocfg));
  EXPECT_EQ(sumo_world_options(c).refresh_edge_times_s, kBackgroundRefresh_s);
  // Set in the scenario, it is what the scenario says.
  c.sumo.refresh_edge_times_s = 0;
  EXPECT_EQ(sumo_world_options(c).refresh_edge_times_s, 0);
}

// A sumo server started on its own, as a user would, with the controller connecting to it.
int start_server(const std::string& dir, int port, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv = {"sumo", "-c", testing::source_dir() + "/sumo_scenarios/downtown.sumocfg",
                                   "--remote-port", std::to_string(port), "--device.taxi.dispatch-algorithm", "traci",
                                   "--tripinfo-output", dir + "/tripinfo.xml", "--tripinfo-output.write-unfinished",
                                   "true", "--no-step-log", "true"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return spawn_subprocess(argv);
}

bool wait_for_server(int port) {
  for (int i = 0; i < 1000 && !port_listening(port); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return port_listening(port);
}

TEST(SumoWorld, TraciAgainstASeparatelyStartedServer) {
  ensure_sumo_home();
  const std::string dir = testing::temp_dir("sumo_remote");
  const int port = 20000 + static_cast<int>(getpid() % 20000);
  const int pid = start_server(dir, port);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_server(port));
  const ScenarioConfig c = default_sumo_config(15);
  const Scenario s = build_scenario(c);
  SumoWorldOptions o = options_for(c, "traci");
  o.connect = "127.0.0.1:" + std::to_string(port);
  o.out_dir = dir;
  const EpisodeResult r = sumo_episode(s, s.demand("high"), "greedy", 11, o);
  EXPECT_EQ(wait_subprocess(pid), 0);
  EXPECT_GT(r.requests, 0);
  EXPECT_GT(r.served, 0);
}

// Without --out, SUMO's outputs go to a temporary folder that is removed when the episode
// ends, also when SUMO failed to start (a folder per failed episode piled up in /tmp).
TEST(SumoFaults, TemporaryOutputsAreRemovedHoweverTheEpisodeEnds) {
  const std::string tmp = testing::temp_dir("sumo_tmpdir");
  ASSERT_EQ(setenv("TMPDIR", tmp.c_str(), 1), 0);
  ScenarioConfig c = default_sumo_config(10);
  const Scenario s = build_scenario(c);
  SumoWorldOptions o = options_for(c);
  EXPECT_GT(sumo_episode(s, s.demand("high"), "greedy", 1, o).requests, 0);
  o = options_for(c, "traci");
  o.extra_args = {"--no-such-option", "1"};
  EXPECT_THROW(sumo_episode(s, s.demand("high"), "greedy", 1, o), InputError);
  unsetenv("TMPDIR");
  EXPECT_TRUE(std::filesystem::is_empty(tmp)) << "left in " << tmp << ": "
                                               << std::filesystem::directory_iterator(tmp)->path();
}

TEST(SumoFaults, MissingNetAndBadOptionAreInputErrors) {
  ScenarioConfig c = default_sumo_config(5);
  const Scenario s = build_scenario(c);
  SumoWorldOptions o = options_for(c);
  o.sumocfg = "/nonexistent/city.sumocfg";
  try {
    sumo_episode(s, s.demand("low"), "greedy", 1, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/city.sumocfg"), std::string::npos) << e.what();
  }
  o = options_for(c, "traci");
  o.extra_args = {"--no-such-option", "1"};
  try {
    sumo_episode(s, s.demand("low"), "greedy", 1, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("SUMO failed to start"), std::string::npos) << e.what();
  }
}

TEST(SumoFaults, SumoDyingMidRunIsReportedWithTheResultsSoFar) {
  ensure_sumo_home();
  const std::string dir = testing::temp_dir("sumo_dies");
  const int port = 40000 + static_cast<int>(getpid() % 20000);
  const int pid = start_server(dir, port);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_server(port));
  ScenarioConfig c = default_sumo_config(60);
  c.params.set("rollout.samples", 50000);  // ~10 s of decisions: killed long before the end
  const Scenario s = build_scenario(c);
  SumoWorldOptions o = options_for(c, "traci");
  o.connect = "127.0.0.1:" + std::to_string(port);
  o.out_dir = dir;
  std::thread killer([pid] {
    // Late enough for the first requests even on a loaded machine (the episode's decisions
    // take ~10 s), early enough to be mid-run.
    std::this_thread::sleep_for(std::chrono::milliseconds(3000));
    kill(pid, SIGKILL);
  });
  // A request in the very first epoch: however slowly a loaded machine decides, something was
  // injected before the kill.
  EpisodeDraw draw = draw_episode(s, s.demand("high"), 11);
  for (size_t k = 1; k < draw.arrivals.size() && draw.arrivals[0].empty(); ++k)
    if (!draw.arrivals[k].empty()) draw.arrivals[0].push_back(draw.arrivals[k].front());
  ASSERT_FALSE(draw.arrivals[0].empty());
  draw.arrivals[0].front().arrival = 0;
  EpisodeResult partial;
  bool failed = false;
  try {
    sumo_episode(s, s.demand("high"), "rollout", 11, o, &draw, &partial);
    ADD_FAILURE() << "the episode should not complete";
  } catch (const SumoError& e) {
    failed = true;
    EXPECT_NE(std::string(e.what()).find("connection to SUMO was lost"), std::string::npos) << e.what();
  }
  killer.join();
  wait_subprocess(pid);
  EXPECT_TRUE(failed);
  EXPECT_GT(partial.requests, 0);  // what was injected before SUMO went away is reported
  EXPECT_EQ(static_cast<int>(partial.waits_min.size()), partial.requests);
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// The fleet's distances as fleetplay reports them are SUMO's own: the taxis' routeLength and
// occupiedDistance in its tripinfo, for fleetplay's dispatcher and SUMO's alike.
TEST(SumoFleet, DistancesAreTripinfosOwn) {
  const ScenarioConfig c = default_sumo_config(30);
  const Scenario s = build_scenario(c);
  for (const std::string policy : {"greedy", "sumo:greedyClosest"}) {
    SumoWorldOptions o = options_for(c);
    o.out_dir = testing::temp_dir("sumo_fleet_" + std::string(policy == "greedy" ? "greedy" : "closest"));
    const EpisodeResult r = sumo_episode(s, s.demand("high"), policy, 5, o);
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file((o.out_dir + "/tripinfo.xml").c_str()));
    double route_km = 0, occupied_km = 0;
    for (const pugi::xml_node t : doc.child("tripinfos").children("tripinfo")) {
      route_km += t.attribute("routeLength").as_double() / 1000.0;
      occupied_km += t.child("taxi").attribute("occupiedDistance").as_double() / 1000.0;
    }
    ASSERT_GT(occupied_km, 0.5) << policy;
    // Read every 8 s: what a taxi drove in its last few seconds may be missing.
    EXPECT_NEAR(r.fleet.occupied_km, occupied_km, 0.05 * s.taxis) << policy;
    EXPECT_NEAR(r.fleet.empty_km + r.fleet.pickup_km + r.fleet.occupied_km, route_km, 0.15 * s.taxis) << policy;
    EXPECT_GE(r.fleet.pickup_km, 0) << policy;
    EXPECT_NEAR(r.fleet.idle_share + r.fleet.empty_share + r.fleet.pickup_share + r.fleet.occupied_share, 1, 1e-9);
  }
}

}  // namespace
}  // namespace fleetplay
