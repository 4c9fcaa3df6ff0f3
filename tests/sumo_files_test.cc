// What fleetplay reads of a SUMO user's scenario without SUMO: the configuration's options
// and files, the route files' taxi persons, taxis, shift ends and containers.
#include <gtest/gtest.h>

#include <cmath>

#include "config/sumocfg_scenario.h"
#include "demand/online_demand.h"
#include "sumo_files/sumocfg.h"
#include "sumo_files/taxi_rides.h"
#include "test_support.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

const char kRoutes[] = R"(<routes>
  <vType id="taxi" vClass="taxi"><param key="has.taxi.device" value="true"/><param key="device.taxi.end" value="3600"/>
    <param key="device.taxi.dropOffDuration" value="30"/></vType>
  <vType id="car"/>
  <trip id="t0" type="taxi" depart="0" from="a" to="a"/>
  <trip id="t1" type="taxi" depart="100" from="a" to="a"><param key="device.taxi.end" value="500"/></trip>
  <vehicle id="own" depart="0"><param key="has.taxi.device" value="true"/></vehicle>
  <trip id="bg" type="car" depart="0" from="a" to="b"/>
  <person id="p0" depart="30"><walk from="w" to="x"/><ride to="y" lines="bus taxi"/></person>
  <person id="p1" depart="10"><personTrip from="c" to="d" modes="taxi"/></person>
  <person id="walker" depart="5"><walk from="c" to="d"/></person>
  <person id="g1" depart="40"><ride from="e" to="f" lines="taxi" group="g"/></person>
  <person id="late" depart="triggered"><ride from="e" to="f" lines="taxi"/></person>
  <personFlow id="pf" begin="100" end="400" period="100"><ride from="m" to="n" lines="taxi"/></personFlow>
  <container id="k" depart="0"><transport from="e" to="f" lines="taxi"/></container>
</routes>
)";

TEST(TaxiRides, PersonsTaxisShiftsAndContainersOfTheRouteFiles) {
  const std::string dir = testing::temp_dir("taxi_rides");
  testing::write_file(dir + "/r.rou.xml", kRoutes);
  const TaxiScenarioFiles f = read_taxi_scenario_files({dir + "/r.rou.xml"});
  ASSERT_EQ(f.rides.size(), 7u);  // p1, p0, g1, and the flow's four, by departure
  EXPECT_EQ(f.rides[0].person, "p1");
  EXPECT_EQ(f.rides[0].from_edge, "c");
  EXPECT_EQ(f.rides[1].person, "p0");
  EXPECT_EQ(f.rides[1].from_edge, "x");  // the ride goes on from where the walk ended
  EXPECT_EQ(f.rides[1].to_edge, "y");
  EXPECT_EQ(f.rides[1].line, 9);
  EXPECT_EQ(f.rides[2].group, "g");
  EXPECT_EQ(f.rides[3].person, "pf.0");
  EXPECT_EQ(f.rides[3].depart_s, 100);
  EXPECT_EQ(f.rides[6].person, "pf.3");
  EXPECT_EQ(f.rides[6].depart_s, 400);
  EXPECT_EQ(f.skipped_departures, 1);  // "triggered"
  EXPECT_EQ(f.taxi_vehicles, 3);       // t0, t1 by type, own by its parameter
  EXPECT_EQ(f.dropoff_s, 30);
  EXPECT_EQ(f.taxi_containers, 1);
  EXPECT_EQ(shift_end_s(f, "t0", "taxi"), 3600);
  EXPECT_EQ(shift_end_s(f, "t1", "taxi"), 500);
  EXPECT_TRUE(std::isinf(shift_end_s(f, "own", "DEFAULT_VEHTYPE")));
  testing::write_file(dir + "/bad.rou.xml", "<routes>\n<person id=\"x\">\n</routes>\n");
  try {
    read_taxi_scenario_files({dir + "/bad.rou.xml"});
    ADD_FAILURE() << "a broken route file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.rou.xml:"), std::string::npos) << e.what();
  }
}

TEST(Sumocfg, OptionsTimesAndTheScenarioOfAConfiguration) {
  const std::string dir = testing::temp_dir("sumocfg_scenario");
  testing::write_file(dir + "/r.rou.xml", "<routes><vType id=\"taxi\"><param key=\"has.taxi.device\" value=\"true\"/>"
                                          "</vType><trip id=\"t\" type=\"taxi\" depart=\"0\" from=\"a\" to=\"a\"/>"
                                          "<person id=\"p\" depart=\"50\"><ride from=\"a\" to=\"b\" lines=\"taxi\"/>"
                                          "</person></routes>");
  testing::write_file(dir + "/run.sumocfg", "<configuration><input><net-file value=\"" + testing::source_dir() +
                                                "/nets/downtown.net.xml\"/><route-files value=\"r.rou.xml\"/></input>"
                                                "<time><begin value=\"100\"/><end value=\"900\"/></time>"
                                                "<taxi_device><device.taxi.dispatch-period value=\"30\"/></taxi_device>"
                                                "</configuration>");
  EXPECT_EQ(sumocfg_seconds(dir + "/run.sumocfg", "begin", 0), 100);
  EXPECT_EQ(sumocfg_seconds(dir + "/run.sumocfg", "step-length", 1), 1);
  EXPECT_EQ(sumocfg_option(dir + "/run.sumocfg", "device.taxi.dispatch-period"), "30");
  const ScenarioConfig base = testing::load_config(testing::source_dir() + "/configs/default.toml");
  const ScenarioConfig c = sumocfg_scenario_config(dir + "/run.sumocfg", base, "");
  EXPECT_EQ(c.world, "sumo-scenario");
  EXPECT_EQ(c.epoch_s, 8);
  EXPECT_EQ(c.horizon, 100);  // (900 - 100) / 8
  EXPECT_EQ(c.dropoff_s, 60);  // SUMO's default: the scenario's types say nothing
  EXPECT_TRUE(c.online_demand);
  const Scenario s = build_scenario(c);
  ASSERT_EQ(s.demands.size(), 1u);
  EXPECT_EQ(s.demands[0].name, "online");
}

// Learnt online: nothing expected before an epoch has passed, then the epochs' counts and
// the nodes seen, with the paper's smoothing.
TEST(OnlineDemand, LearnsFromTheRequestsSeenSoFar) {
  OnlineDemand d(4, 8, 3);
  EXPECT_EQ(d.model().name, "online");
  EXPECT_EQ(d.model().eta.mean(), 0);
  d.observe_epoch({{2, 1}, {2, 3}});
  d.observe_epoch({});
  // Two epochs: one with 2 requests, one with none. p(y) = (s_y + 1/4) / (1 + 2).
  EXPECT_NEAR(d.model().eta.probability(0), (1 + 0.25) / 3, 1e-12);
  EXPECT_NEAR(d.model().eta.probability(2), (1 + 0.25) / 3, 1e-12);
  EXPECT_NEAR(d.model().eta.probability(1), 0.25 / 3, 1e-12);
  EXPECT_NEAR(d.model().pickup.probability(2), (2 + 0.25) / 3, 1e-12);
  EXPECT_NEAR(d.model().dropoff.probability(3), (1 + 0.25) / 3, 1e-12);
  EXPECT_EQ(d.requests(), 2);
  EXPECT_EQ(d.epochs(), 2);
}

}  // namespace
}  // namespace fleetplay
