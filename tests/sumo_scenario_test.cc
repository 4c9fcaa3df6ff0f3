// World sumo-scenario: SUMO users' own scenarios (their fleet, their persons) dispatched by
// fleetplay, on SUMO's own taxi test scenarios of ../shared and on small scenarios written
// here for one hazard each.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "app/registries.h"
#include "config/sumocfg_scenario.h"
#include "run/run_episode.h"
#include "run/sumo_scenario_world.h"
#include "sumo/sumo_bridge.h"
#include "test_support.h"
#include "util/input_error.h"
#include "util/subprocess.h"

namespace fleetplay {
namespace {

std::string taxi_tests() { return testing::shared_dir() + "/data/scenarios/sumo-taxi-tests"; }

struct ScenarioRun {
  EpisodeResult result;
  std::string out;  // SUMO's outputs (tripinfo.xml)
};

// The scenario `run --sumocfg` builds for the configuration, its lookaheads smaller for tests.
ScenarioConfig user_scenario_config(const std::string& sumocfg, double max_wait_min = 0) {
  ScenarioConfig base = load_scenario_config(testing::source_dir() + "/configs/default.toml", fleetplay_vocabulary());
  base.max_wait_min = max_wait_min;
  base.params.set("rollout.samples", 100);
  base.params.set("rollout-ce.samples", 100);
  base.params.set("tss.samples", 20);
  return sumocfg_scenario_config(sumocfg, base, "");
}

// One episode of `policy` (or SUMO's own dispatcher) on the configuration, as `run --sumocfg`.
ScenarioRun run_scenario(const std::string& sumocfg, const std::string& policy, const std::string& out,
                         const std::string& bridge = "", double max_wait_min = 0,
                         const std::map<std::string, std::string>& params = {}) {
  const ScenarioConfig c = user_scenario_config(sumocfg, max_wait_min);
  const Scenario s = build_scenario(c);
  WorldSettings settings;
  settings.out_dir = out;
  settings.bridge = bridge;
  settings.seed_simulator = false;
  const WorldInfo& world = fleetplay_worlds().get("sumo-scenario");
  const DemandSchedule demand = parse_demand_schedule(s.demands.front().name, s);
  Controller controller = make_controller(world, fleetplay_policies(), policy, s, c, settings,
                                          [&](const World& w) {
                                            PolicyEnv env = policy_env(s, w, demand.first(), 1);
                                            for (const auto& [key, value] : params) env.params.set(key, value);
                                            return env;
                                          });
  EpisodeOptions options;
  ScenarioRun r;
  r.result = run_episode(*controller.world, *controller.policy, draw_for(world, s, demand, 1), options);
  r.out = out;
  return r;
}

// World sumo-scenario on `s`, reset to its first episode, for a test to step by hand.
std::unique_ptr<World> started_world(const Scenario& s, const ScenarioConfig& c) {
  const WorldInfo& info = fleetplay_worlds().get("sumo-scenario");
  WorldSettings settings;
  settings.seed_simulator = false;
  std::unique_ptr<World> world = info.make(s, c, settings);
  world->reset(draw_for(info, s, parse_demand_schedule(s.demands.front().name, s), 1), 1);
  return world;
}

// SUMO's tripinfo, read independently: each taxi person's (waitingTime, vehicle, boarded).
struct Ride {
  double wait_s = 0;
  double duration_s = 0;  // boarding to alighting, the dropoff's stop included
  std::string vehicle;
  bool boarded = false;
};
std::map<std::string, Ride> tripinfo_rides(const std::string& path) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(path.c_str())) << path;
  std::map<std::string, Ride> rides;
  for (const pugi::xml_node p : doc.child("tripinfos").children("personinfo"))
    for (const pugi::xml_node ride : p.children("ride")) {
      Ride r;
      r.wait_s = ride.attribute("waitingTime").as_double();
      r.duration_s = ride.attribute("duration").as_double();
      r.vehicle = ride.attribute("vehicle").value();
      r.boarded = ride.attribute("arrival").as_double(-1) >= 0 || ride.attribute("depart").as_double(-1) >= 0;
      rides[p.attribute("id").value()] = r;
    }
  return rides;
}

class SumoTaxiTests : public ::testing::TestWithParam<std::string> {};

// Every scenario of SUMO's own taxi tests, with every registered policy that fits a scenario
// of its own (not the oracle, which needs the requests in advance; not a learned policy
// without a model trained for the map): whoever arrives under greedyClosest arrives, and
// fleetplay's totals are tripinfo's.
TEST_P(SumoTaxiTests, EveryPolicyServesWhomSumosDispatcherServes) {
  const std::string cfg = taxi_tests() + "/" + GetParam() + "/run.sumocfg";
  if (!std::filesystem::exists(cfg)) GTEST_SKIP() << "SUMO's taxi tests are not at " << cfg;
  const std::string dir = testing::temp_dir("sumo_scenario_" + GetParam());
  const ScenarioRun sumo = run_scenario(cfg, "sumo:greedyClosest", dir + "/greedyClosest");
  std::set<std::string> arrived;
  for (const auto& [person, ride] : tripinfo_rides(sumo.out + "/tripinfo.xml"))
    if (ride.boarded) arrived.insert(person);
  ASSERT_FALSE(arrived.empty());
  int ran = 0;
  for (const PolicyInfo& info : fleetplay_policies().policies()) {
    const std::string& policy = info.name;
    if (info.clairvoyant) continue;
    ScenarioRun r;
    try {
      r = run_scenario(cfg, policy, dir + "/" + policy);
    } catch (const InputError& e) {
      const std::string why = e.what();
      ASSERT_TRUE(why.find("no trained model") != std::string::npos || why.find("no model library") != std::string::npos)
          << policy << ": " << why;
      continue;
    }
    ++ran;
    const std::map<std::string, Ride> rides = tripinfo_rides(r.out + "/tripinfo.xml");
    double total_s = 0;
    for (const auto& [person, ride] : rides) total_s += ride.wait_s;
    for (const std::string& person : arrived) {
      ASSERT_TRUE(rides.count(person)) << policy << ": " << person;
      EXPECT_TRUE(rides.at(person).boarded) << policy << " left " << person << " waiting";
    }
    EXPECT_EQ(r.result.requests, static_cast<int>(rides.size())) << policy;
    EXPECT_EQ(r.result.served, static_cast<int>(arrived.size())) << policy;
    EXPECT_NEAR(r.result.total_wait_min, total_s / 60.0, 1e-9) << policy << ": the wait is SUMO's own";
    EXPECT_EQ(r.result.illegal_controls, 0) << policy;
    EXPECT_EQ(r.result.state_drift, 0) << policy;
  }
  EXPECT_GE(ran, 6);
}

// The auction sending its taxis to their persons at once (SUMO drives each on one route),
// all of them or only those within 24 s (`commit_within_s`: the others move and are sent
// later): whoever arrives under greedyClosest arrives, late taxis and ended shifts as above,
// and no taxi is lost (a dispatch SUMO plans no stop for, from the person's own street, drove
// one off its route's end).
TEST_P(SumoTaxiTests, ACommittedAuctionServesWhomSumosDispatcherServes) {
  const std::string cfg = taxi_tests() + "/" + GetParam() + "/run.sumocfg";
  if (!std::filesystem::exists(cfg)) GTEST_SKIP() << "SUMO's taxi tests are not at " << cfg;
  const std::string dir = testing::temp_dir("sumo_committed_" + GetParam());
  const ScenarioRun sumo = run_scenario(cfg, "sumo:greedyClosest", dir + "/greedyClosest");
  int arrived = 0;
  for (const auto& [person, ride] : tripinfo_rides(sumo.out + "/tripinfo.xml")) arrived += ride.boarded;
  const std::map<std::string, std::string> all = {{"auction.dispatch", "committed"}, {"rollout-ce.base", "auction"}};
  std::map<std::string, std::string> near = all;
  near["auction.commit_within_s"] = "24";
  struct Run {
    std::string policy, label;
    std::map<std::string, std::string> params;
  };
  for (const Run& run : {Run{"auction", "auction", all}, Run{"rollout-ce", "rollout-ce", all},
                         Run{"auction", "auction within 24 s", near}}) {
    const std::string& label = run.label;
    const ScenarioRun r = run_scenario(cfg, run.policy, dir + "/" + label, "", 0, run.params);
    const std::map<std::string, Ride> rides = tripinfo_rides(r.out + "/tripinfo.xml");
    int boarded = 0;
    double total_s = 0;
    for (const auto& [person, ride] : rides) boarded += ride.boarded, total_s += ride.wait_s;
    EXPECT_EQ(boarded, arrived) << label;
    EXPECT_EQ(r.result.served, arrived) << label;
    EXPECT_NEAR(r.result.total_wait_min, total_s / 60.0, 1e-9) << label;
    EXPECT_EQ(r.result.illegal_controls, 0) << label;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, SumoTaxiTests,
                         ::testing::Values("1persontrip", "2taxis_10persons", "late_taxi", "end_of_work",
                                           "4taxis_120persons"));

// A scenario written here on the taxi tests' grid: `taxis` and `persons` as route XML; the
// road lanes of `closed_streets` are closed to taxis.
std::string write_scenario(const std::string& name, const std::string& taxis, const std::string& persons,
                           const std::string& time = "", const std::vector<std::string>& closed_streets = {}) {
  const std::string dir = testing::temp_dir("sumo_scenario_" + name);
  std::string net = testing::read_file(taxi_tests() + "/net.net.xml");
  for (const std::string& street : closed_streets) {
    const std::string lane = "<lane id=\"" + street + "_1\" index=\"1\" disallow=\"pedestrian\"";
    const size_t at = net.find(lane);
    EXPECT_NE(at, std::string::npos) << street;
    if (at != std::string::npos) net.replace(at, lane.size(), "<lane id=\"" + street + "_1\" index=\"1\" disallow=\"pedestrian taxi\"");
  }
  testing::write_file(dir + "/net.net.xml", net);
  testing::write_file(dir + "/routes.rou.xml", "<routes>\n" + taxis + persons + "</routes>\n");
  testing::write_file(dir + "/run.sumocfg", "<configuration><input><net-file value=\"net.net.xml\"/><route-files "
                                            "value=\"routes.rou.xml\"/></input>" + time + "</configuration>\n");
  return dir + "/run.sumocfg";
}

const char kTaxiType[] =
    "  <vType id=\"taxi\" vClass=\"taxi\"><param key=\"has.taxi.device\" value=\"true\"/></vType>\n";

std::string taxi(const std::string& id, const std::string& edge, double depart, const std::string& extra = "") {
  return "  <trip id=\"" + id + "\" type=\"taxi\" depart=\"" + std::to_string(depart) + "\" from=\"" + edge +
         "\" to=\"" + edge + "\"><stop lane=\"" + edge + "_1\" triggered=\"person\"/>" + extra + "</trip>\n";
}

// A taxi that departs after the first requests joins the fleet and serves: the person asks
// at 60 s next to where it departs at 100 s, far from the other taxi.
TEST(SumoScenario, ATaxiThatDepartsLateIsUsed) {
  if (!std::filesystem::exists(taxi_tests())) GTEST_SKIP();
  const std::string cfg = write_scenario(
      "late", std::string(kTaxiType) + taxi("early", "A0B0", 0) + taxi("late", "E2F2", 100),
      "  <person id=\"p\" depart=\"60\"><ride from=\"F2F1\" to=\"A0A1\" lines=\"taxi\"/></person>\n");
  const ScenarioRun r = run_scenario(cfg, "greedy", std::filesystem::path(cfg).parent_path().string() + "/out");
  ASSERT_EQ(r.result.served, 1);
  EXPECT_EQ(r.result.request_log[0].taxi, "late");
}

// A scenario's taxi drives its own route to its first stop (here the whole street it departs
// on, 286 m, its trip going on beyond it as in SUMO's taxi tests) until fleetplay sends it: it is free to decide at the junction that street leads
// to as soon as it is within an epoch of it, before it parks at the stop (SUMO's dispatchers
// send it at once; waiting for it to park had cost the scenario's fleet its first half
// minute). Then greedy sends it from there to the person waiting beyond that junction.
TEST(SumoScenario, ATaxiOnItsScenariosRouteIsFreeBeforeItParks) {
  if (!std::filesystem::exists(taxi_tests())) GTEST_SKIP();
  const std::string cfg = write_scenario(
      "own_route",
      std::string(kTaxiType) +
          "  <trip id=\"t\" type=\"taxi\" depart=\"0\" from=\"A0B0\" to=\"B0B1\"><stop lane=\"A0B0_1\" "
          "triggered=\"person\"/></trip>\n",
      "  <person id=\"p\" depart=\"0\"><ride from=\"B0C0\" to=\"C0C1\" lines=\"taxi\"/></person>\n");
  const ScenarioConfig c = user_scenario_config(cfg);
  const Scenario s = build_scenario(c);
  std::unique_ptr<World> world = started_world(s, c);
  int free_at = -1;
  for (int k = 0; k < 8 && free_at < 0; ++k) {
    const State& x = world->observe();
    ASSERT_EQ(x.agents.size(), 1u);
    if (x.agents[0].available()) {
      free_at = k;
      EXPECT_EQ(x.agents[0].node, s.graph->find_node("B0"));
    }
    world->apply(Controls(x.agents.size()));  // stay: it drives on to its stop
    world->advance();
  }
  world->finish();
  // 286 m at 13.9 m/s: within an epoch of B0 from about 12 s, parked there at 33 s.
  EXPECT_GE(free_at, 1);
  EXPECT_LE(free_at, 3);
  const ScenarioRun run = run_scenario(cfg, "greedy", std::filesystem::path(cfg).parent_path().string() + "/out");
  ASSERT_EQ(run.result.served, 1);
  EXPECT_LT(tripinfo_rides(run.out + "/tripinfo.xml").at("p").wait_s, 33.0);
}

// A taxi whose shift has ended is no longer dispatched: the person asks next to it after its
// end (device.taxi.end), and the other taxi serves.
TEST(SumoScenario, ATaxiWhoseShiftEndedIsNotSent) {
  if (!std::filesystem::exists(taxi_tests())) GTEST_SKIP();
  const std::string cfg = write_scenario(
      "shift",
      std::string(kTaxiType) + taxi("ending", "E2F2", 0, "<param key=\"device.taxi.end\" value=\"60\"/>") +
          taxi("working", "A0B0", 0),
      "  <person id=\"p\" depart=\"100\"><ride from=\"F2F1\" to=\"A0A1\" lines=\"taxi\"/></person>\n");
  const ScenarioRun r = run_scenario(cfg, "greedy", std::filesystem::path(cfg).parent_path().string() + "/out");
  ASSERT_EQ(r.result.served, 1);
  EXPECT_EQ(r.result.request_log[0].taxi, "working");
}

// Persons of one group share one reservation and ride in one taxi; a person whose ride
// starts and ends on one street is served; a scenario without any taxi is refused with the
// reason, and so is one whose containers ride taxis.
TEST(SumoScenario, GroupsSameStreetRidesAndWhatIsRefused) {
  if (!std::filesystem::exists(taxi_tests())) GTEST_SKIP();
  const std::string cfg = write_scenario(
      "group", std::string(kTaxiType) + taxi("t0", "A0B0", 0) + taxi("t1", "C2D2", 0),
      "  <person id=\"a\" depart=\"0\"><ride from=\"B1C1\" to=\"E0F0\" lines=\"taxi\" group=\"g\"/></person>\n"
      "  <person id=\"b\" depart=\"0\"><ride from=\"B1C1\" to=\"E0F0\" lines=\"taxi\" group=\"g\"/></person>\n"
      "  <person id=\"c\" depart=\"20\"><ride from=\"D1D2\" to=\"D1D2\" lines=\"taxi\"/></person>\n");
  const ScenarioRun r = run_scenario(cfg, "greedy", std::filesystem::path(cfg).parent_path().string() + "/out");
  EXPECT_EQ(r.result.requests, 3);
  EXPECT_EQ(r.result.served, 3);
  const std::map<std::string, Ride> rides = tripinfo_rides(r.out + "/tripinfo.xml");
  EXPECT_EQ(rides.at("a").vehicle, rides.at("b").vehicle);
  const std::string none = write_scenario(
      "no_taxi", "", "  <person id=\"p\" depart=\"0\"><ride from=\"B1C1\" to=\"E0F0\" lines=\"taxi\"/></person>\n");
  try {
    run_scenario(none, "greedy", "");
    ADD_FAILURE() << "a scenario without taxis ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no taxi"), std::string::npos) << e.what();
  }
  const std::string containers = write_scenario(
      "containers", std::string(kTaxiType) + taxi("t0", "A0B0", 0),
      "  <container id=\"k\" depart=\"0\"><transport from=\"B1C1\" to=\"E0F0\" lines=\"taxi\"/></container>\n");
  try {
    run_scenario(containers, "greedy", "");
    ADD_FAILURE() << "containers riding taxis were passed over";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dispatches persons only"), std::string::npos) << e.what();
  }
}

// A person on a street taxis may drive into but not out of (the corner A0 with both streets
// out of it closed) is counted as rejected and left to wait until the end; the run goes on
// and serves the other. A person on a street closed to taxis SUMO refuses outright: said
// before SUMO starts, with the file and line.
TEST(SumoScenario, APersonNoTaxiCanReachIsCountedAndTheRunGoesOn) {
  if (!std::filesystem::exists(taxi_tests())) GTEST_SKIP();
  const std::string closed = write_scenario(
      "closed", std::string(kTaxiType) + taxi("t0", "B1C1", 0),
      "  <person id=\"p\" depart=\"0\"><ride from=\"C0B0\" to=\"E0F0\" lines=\"taxi\"/></person>\n", "", {"C0B0"});
  try {
    run_scenario(closed, "greedy", "");
    ADD_FAILURE() << "a ride on a street closed to taxis was not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("routes.rou.xml:4: person p"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("permits taxis"), std::string::npos) << e.what();
  }
  const std::string cfg = write_scenario(
      "unreachable", std::string(kTaxiType) + taxi("t0", "B1C1", 0),
      "  <person id=\"ok\" depart=\"0\"><ride from=\"B1C1\" to=\"E0F0\" lines=\"taxi\"/></person>\n"
      "  <person id=\"stuck\" depart=\"0\"><ride from=\"B0A0\" to=\"E0F0\" lines=\"taxi\"/></person>\n",
      "<time><end value=\"900\"/></time>", {"A0B0", "A0A1"});
  const ScenarioRun r = run_scenario(cfg, "greedy", std::filesystem::path(cfg).parent_path().string() + "/out");
  EXPECT_EQ(r.result.requests, 2);
  EXPECT_EQ(r.result.served, 1);
  EXPECT_EQ(r.result.rejected, 1);
  int rejected = 0;
  for (const RequestRecord& q : r.result.request_log) rejected += q.rejected;
  EXPECT_EQ(rejected, 1);
  EXPECT_EQ(r.result.illegal_controls, 0);
}

// With a maximum wait, the persons no taxi boards in time leave SUMO (a group together) and
// are counted, each after that wait; the others ride as they would. SUMO's own dispatcher
// would keep a person it has sent a taxi to: refused, with the reason.
TEST(SumoScenario, PersonsNotBoardedWithinTheMaximumWaitLeave) {
  const std::string cfg = taxi_tests() + "/2taxis_10persons/run.sumocfg";
  if (!std::filesystem::exists(cfg)) GTEST_SKIP();
  const std::string dir = testing::temp_dir("sumo_scenario_max_wait");
  const ScenarioRun patient = run_scenario(cfg, "greedy", dir + "/patient");
  const ScenarioRun r = run_scenario(cfg, "greedy", dir + "/impatient", "", 1.0);
  EXPECT_EQ(patient.result.abandoned, 0);
  EXPECT_EQ(r.result.requests, patient.result.requests);
  EXPECT_GT(r.result.abandoned, 0);
  EXPECT_GT(r.result.served, 0);
  const std::map<std::string, Ride> rides = tripinfo_rides(r.out + "/tripinfo.xml");
  int left = 0, boarded = 0;
  for (const RequestRecord& q : r.result.request_log) {
    if (q.abandoned) {
      ++left;
      EXPECT_GE(q.wait_min, 1.0 - 1e-9);
      EXPECT_LE(q.wait_min, 1.0 + 9.0 / 60);  // at the first decision after it (8-s epochs)
      EXPECT_LT(q.boarded_s, 0);
    }
    boarded += q.boarded_s >= 0;
  }
  EXPECT_EQ(left, r.result.abandoned);
  EXPECT_EQ(boarded, r.result.served);
  // SUMO's tripinfo: those that left have a ride without a vehicle, ended as they left.
  int rode = 0, gone = 0;
  for (const auto& [person, ride] : rides) ride.vehicle == "NULL" ? ++gone : rode += ride.boarded;
  EXPECT_EQ(rode, r.result.served);
  EXPECT_EQ(gone, r.result.abandoned);
  // A group too far for its taxi leaves together.
  const std::string far = write_scenario(
      "group_leaves", std::string(kTaxiType) + taxi("t0", "A0B0", 0),
      "  <person id=\"a\" depart=\"0\"><ride from=\"E1E2\" to=\"A1A2\" lines=\"taxi\" group=\"g\"/></person>\n"
      "  <person id=\"b\" depart=\"0\"><ride from=\"E1E2\" to=\"A1A2\" lines=\"taxi\" group=\"g\"/></person>\n");
  const ScenarioRun g = run_scenario(far, "greedy", std::filesystem::path(far).parent_path().string() + "/out", "", 0.25);
  EXPECT_EQ(g.result.requests, 2);
  EXPECT_EQ(g.result.abandoned, 2);
  EXPECT_EQ(g.result.served, 0);
  try {
    run_scenario(cfg, "sumo:greedyClosest", dir + "/sumo", "", 1.0);
    ADD_FAILURE() << "a maximum wait under SUMO's dispatcher ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_wait_min works with fleetplay's dispatcher"), std::string::npos) << e.what();
  }
}

// The same scenario over libsumo and over TraCI (fleetplay starting sumo) gives the same waits.
// The planning model rides a person's own streets: one whose street leads away from where it
// goes (B0B1 to B0A0: on to B1, back, then B0A0) keeps its taxi busy for the three streets
// SUMO drives, not the one street between the junctions; one whose street leads on (A0A1 to
// A1A2) for its two streets (the junctions' own path from A0 may begin with a u-turn). Both
// within a few epochs of SUMO's own ride (its starts and stops are not planned).
TEST(SumoScenario, ThePlannedRideDrivesThePersonsOwnStreets) {
  if (!std::filesystem::exists(taxi_tests())) GTEST_SKIP();
  const std::string cfg = write_scenario(
      "ride", std::string(kTaxiType) + taxi("t", "C2C1", 0),
      "  <person id=\"away\" depart=\"10\"><ride from=\"B0B1\" to=\"B0A0\" lines=\"taxi\"/></person>\n"
      "  <person id=\"along\" depart=\"10\"><ride from=\"A0A1\" to=\"A1A2\" lines=\"taxi\"/></person>\n");
  const ScenarioConfig c = user_scenario_config(cfg);
  const Scenario s = build_scenario(c);
  std::unique_ptr<World> world = started_world(s, c);
  std::vector<Request> asked;
  for (int k = 0; k < 10 && asked.size() < 2; ++k) {
    const State& x = world->observe();
    asked = x.outstanding;
    world->apply(Controls(x.agents.size()));
    world->advance();
  }
  ASSERT_EQ(asked.size(), 2u);
  const StreetGraph& g = *s.graph;
  std::map<std::string, int> planned;  // epochs from boarding to free again
  for (const Request& r : asked) {
    const std::string who = r.pickup == g.find_node("B0") ? "away" : "along";
    planned[who] = world->planning_model().trip_epochs(r);
    if (who == "away") {
      EXPECT_GE(world->planning_model().ride_delta(r.id), 4);
    }
  }
  world->finish();
  const ScenarioRun run = run_scenario(cfg, "greedy", std::filesystem::path(cfg).parent_path().string() + "/out");
  ASSERT_EQ(run.result.served, 2);
  const std::map<std::string, Ride> rides = tripinfo_rides(run.out + "/tripinfo.xml");
  for (const auto& [who, epochs] : planned) {
    const double sumo_epochs = rides.at(who).duration_s / s.epoch_s;
    EXPECT_NEAR(epochs, sumo_epochs, 3.0) << who;
  }
}

TEST(SumoScenario, BothBridgesGiveTheSameWaits) {
  const std::string cfg = taxi_tests() + "/2taxis_10persons/run.sumocfg";
  if (!std::filesystem::exists(cfg)) GTEST_SKIP();
  const std::string dir = testing::temp_dir("sumo_scenario_bridges");
  const ScenarioRun a = run_scenario(cfg, "greedy", dir + "/libsumo", "libsumo");
  const ScenarioRun b = run_scenario(cfg, "greedy", dir + "/traci", "traci");
  EXPECT_EQ(a.result.waits_min, b.result.waits_min);
  EXPECT_GT(a.result.served, 0);
}

}  // namespace
}  // namespace fleetplay
