// World sumo on the geometry of real maps (issue: no aborted episodes). A small net made
// for the hazards met on OSM imports and third-party scenarios: a 0.2 m street on the only
// way between two parts, a street whose lane 0 is a bus lane, a dead end, edge ids with
// [ ] + #. Every policy runs each seeded episode to the horizon and serves requests.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/registries.h"
#include "config/scenario_config.h"
#include "run/evaluation.h"
#include "run/ride_edges.h"
#include "run/run_episode.h"
#include "run/sumo_world.h"
#include "sumo/sumo_bridge.h"
#include "test_support.h"

namespace fleetplay {
namespace {

//   f ---- e ---- g (dead end)
//   |      |
//   a -- b-c ---- d      b-c: 0.2 m; c-d: lane 0 bus only; a->b is "ab[1][0]+2#0"
std::string hazard_net() {
  // A folder per test: ctest runs them in parallel.
  std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  for (char& ch : name)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  const std::string dir = testing::temp_dir("sumo_hazards_" + name);
  testing::write_file(dir + "/h.nod.xml", R"(<nodes>
  <node id="a" x="0" y="0"/> <node id="b" x="100" y="0"/> <node id="c" x="100.2" y="0"/>
  <node id="d" x="200" y="0"/> <node id="e" x="200" y="100"/> <node id="f" x="0" y="100"/>
  <node id="g" x="300" y="100"/>
</nodes>
)");
  std::string edges = "<edges>\n";
  const char* pairs[][3] = {{"ab[1][0]+2#0", "a", "b"}, {"ba", "b", "a"}, {"bc", "b", "c"}, {"cb", "c", "b"},
                            {"de", "d", "e"},           {"ed", "e", "d"}, {"ef", "e", "f"}, {"fe", "f", "e"},
                            {"fa", "f", "a"},           {"af", "a", "f"}, {"eg", "e", "g"}, {"ge", "g", "e"}};
  for (const auto& p : pairs)
    edges += std::string("  <edge id=\"") + p[0] + "\" from=\"" + p[1] + "\" to=\"" + p[2] + "\" numLanes=\"1\" speed=\"13.9\"/>\n";
  for (const auto& p : {std::make_pair("c", "d"), std::make_pair("d", "c")})
    edges += std::string("  <edge id=\"") + p.first + p.second + "\" from=\"" + p.first + "\" to=\"" + p.second +
             "\" numLanes=\"2\" speed=\"13.9\"><lane index=\"0\" allow=\"bus\"/></edge>\n";
  testing::write_file(dir + "/h.edg.xml", edges + "</edges>\n");
  const auto r = testing::run_command("netconvert -n " + dir + "/h.nod.xml -e " + dir + "/h.edg.xml -o " + dir +
                                      "/h.net.xml --no-warnings");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir + "/h.net.xml";
}

ScenarioConfig hazard_config(const std::string& net) {
  const std::string dir = std::filesystem::path(net).parent_path().string();
  testing::write_file(dir + "/h.toml", "[scenario]\nname = \"hazards\"\nnet = \"h.net.xml\"\ntaxis = 3\nhorizon = 20\n"
                                       "[demand.requests_per_hour]\nhigh = 40\n");
  ScenarioConfig c = load_scenario_config(dir + "/h.toml", fleetplay_vocabulary());
  c.params.set("rollout.samples", 200);
  c.params.set("tss.samples", 30);
  return apply_sumo_table(c);
}

TEST(SumoHazards, TheNetHasTheHazards) {
  const Scenario s = build_scenario(hazard_config(hazard_net()));
  const StreetGraph& g = *s.graph;
  ASSERT_EQ(g.num_nodes(), 7);
  const int b = g.find_node("b"), c = g.find_node("c");
  EXPECT_LT(g.edge(g.edge_between(b, c)).length_m, 1.0);
  // Taxis park, and persons wait, only on streets long enough to stop on.
  const std::vector<int> parking = parking_edges(g);
  for (int v = 0; v < g.num_nodes(); ++v) EXPECT_GE(g.edge(parking[v]).length_m, kMinHoldLength_m) << g.node(v).id;
  for (int p = 0; p < g.num_nodes(); ++p)
    for (int d = 0; d < g.num_nodes(); ++d) {
      const RideEdges r = ride_edges(g, p, d, parking);
      EXPECT_GE(g.edge(r.pickup_edge).length_m, kMinHoldLength_m) << p << "->" << d;
      EXPECT_GE(g.edge(r.dropoff_edge).length_m, kMinHoldLength_m) << p << "->" << d;
      // A ride along one street goes some way (one that starts at its end leaves the taxi
      // with no route left, and SUMO removes it).
      if (r.pickup_edge == r.dropoff_edge) {
        EXPECT_LT(r.pickup_pos + 5.0, g.edge(r.pickup_edge).length_m) << p << "->" << d;
      }
    }
}

class HazardEpisodes : public ::testing::TestWithParam<std::string> {};

TEST_P(HazardEpisodes, RunToTheHorizonAndServe) {
  const ScenarioConfig c = hazard_config(hazard_net());
  const Scenario s = build_scenario(c);
  const DemandModel& d = s.demand("high");
  int served = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const Controller run = make_controller(fleetplay_worlds().get("sumo"), fleetplay_policies(), GetParam(), s, c,
                                           WorldSettings(), [&](const World& w) { return policy_env(s, w, d, 1); });
    World& world = *run.world;
    Policy* policy = run.policy.get();
    EpisodeOptions options;
    options.seed = seed;
    EpisodeResult r;
    ASSERT_NO_THROW(r = run_episode(world, *policy, draw_episode(s, d, seed), options)) << "seed " << seed;
    EXPECT_EQ(r.rejected, 0) << "seed " << seed;
    served += r.served;
  }
  EXPECT_GT(served, 30);
}

INSTANTIATE_TEST_SUITE_P(Policies, HazardEpisodes,
                         ::testing::Values("greedy", "rollout", "auction", "sumo:greedyClosest"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& ch : n)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// Third-party scenarios with their own background traffic, loaded through [sumo] sumocfg:
// fleetplay's taxis share Bologna's streets with its 8,600-11,000 vehicles and buses for 15
// simulated minutes, serve requests, and write nothing into the scenario's folder.
class SumoScenarios : public ::testing::TestWithParam<std::string> {};

TEST_P(SumoScenarios, BolognaWithBackgroundTraffic) {
  const std::string scenario_dir = testing::shared_dir() + "/data/scenarios/" + GetParam();
  if (!std::filesystem::exists(scenario_dir + "/run.sumocfg"))
    GTEST_SKIP() << "the Bologna scenario is not at " << scenario_dir;
  size_t files_before = 0;
  for (const auto& f : std::filesystem::directory_iterator(scenario_dir)) files_before += f.is_regular_file();
  ScenarioConfig c = load_scenario_config(testing::source_dir() + "/configs/" + GetParam() + ".toml", fleetplay_vocabulary());
  c.horizon = 15;
  c = apply_sumo_table(c);
  const Scenario s = build_scenario(c);
  // Its lights run the "utopia" programs of its additional file, and so does the plan.
  EXPECT_EQ(s.graph->report().replaced_programs, GetParam() == "bologna-joined" ? 13 : 7);
  ScenarioConfig net_programs = c;
  net_programs.sumo.light_programs = "net";
  EXPECT_EQ(build_scenario(net_programs).graph->report().replaced_programs, 0);
  WorldSettings settings;
  settings.out_dir = testing::temp_dir("sumo_" + GetParam());
  const DemandModel& d = s.demand("high");
  // SUMO's own dispatcher too: it once sent a taxi to a person it could not reach (SUMO
  // stopped with "no valid route"); such requests and taxi starts are now kept out.
  for (const std::string name : {"sumo:greedyClosest", "greedy"}) {
    const Controller run = make_controller(fleetplay_worlds().get("sumo"), fleetplay_policies(), name, s, c, settings,
                                           [&](const World& w) { return policy_env(s, w, d, 1); });
    World& world = *run.world;
    Policy* policy = run.policy.get();
    EpisodeOptions options;
    options.seed = episode_seed(1, 0);  // `run --config configs/<scenario>.toml`'s episode
    EpisodeResult r;
    ASSERT_NO_THROW(r = run_episode(world, *policy, draw_episode(s, d, options.seed), options)) << name;
    EXPECT_GT(r.requests, 3) << name;
    EXPECT_GT(r.served, r.requests / 2) << name;
    // The synthetic demand places requests only where a taxi can serve them (fringe
    // junctions of Andrea Costa had 13% of them rejected).
    EXPECT_EQ(r.rejected, 0) << name;
  }
  // The background traffic ran: far more vehicles than taxis in SUMO's tripinfo.
  const std::string tripinfo = testing::read_file(settings.out_dir + "/tripinfo.xml");
  size_t vehicles = 0;
  for (size_t at = tripinfo.find("<tripinfo id="); at != std::string::npos; at = tripinfo.find("<tripinfo id=", at + 1))
    ++vehicles;
  EXPECT_GT(vehicles, 500u);
  // The detectors' outputs went to the episode's folder, not into the scenario's.
  EXPECT_TRUE(std::filesystem::exists(settings.out_dir + "/sumo-additional/e1_output.xml"));
  size_t files_after = 0;
  for (const auto& f : std::filesystem::directory_iterator(scenario_dir)) files_after += f.is_regular_file();
  EXPECT_EQ(files_after, files_before);
}

INSTANTIATE_TEST_SUITE_P(Bologna, SumoScenarios, ::testing::Values("bologna-joined", "bologna-acosta"),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace fleetplay
