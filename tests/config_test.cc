#include <gtest/gtest.h>

#include <filesystem>

#include "config/scenario_config.h"
#include "policy/core_policies.h"
#include "sumo_files/sumocfg.h"
#include "test_support.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

std::string error_of(const std::string& toml) {
  const std::string dir = testing::temp_dir("config_errors");
  testing::write_file(dir + "/c.toml", toml);
  try {
    testing::load_config(dir + "/c.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioConfig, DefaultScenarioLoads) {
  const ScenarioConfig c = testing::load_config(testing::source_dir() + "/configs/default.toml");
  EXPECT_EQ(c.taxis, 3);
  EXPECT_EQ(c.horizon, 60);
  EXPECT_EQ(c.synthetic_order, (std::vector<std::string>{"low", "medium", "high"}));
  const Scenario s = build_scenario(c);
  EXPECT_EQ(s.graph->num_nodes(), 42);
  EXPECT_EQ(s.demands.size(), 3u);
  EXPECT_NEAR(s.demand("high").requests_per_hour(), 25, 1e-9);
  EXPECT_THROW(s.demand("extreme"), InputError);
  // The paper's model drops passengers off at once; world sumo plans with SUMO's stop.
  EXPECT_EQ(s.model->dropoff_epochs(), 0);
  const ScenarioConfig sumo = apply_sumo_table(c);
  EXPECT_EQ(sumo.dropoff_s, 60);
  EXPECT_EQ(build_scenario(sumo).model->dropoff_epochs(), 8);  // 60 s in epochs of 8 s
}

// [sumo] signal_delays (default true) reaches the graph of world sumo only (the default grid
// has no lights: the flag is carried, the distances stay).
TEST(ScenarioConfig, SignalDelaysAreASumoSetting) {
  const std::string dir = testing::temp_dir("config_signals");
  testing::write_file(dir + "/c.toml", "[scenario]\nnet = \"" + testing::source_dir() +
                                           "/nets/downtown.net.xml\"\n[demand.requests_per_hour]\nlow = 3\n"
                                           "[sumo]\nsignal_delays = false\n");
  const ScenarioConfig c = testing::load_config(dir + "/c.toml");
  EXPECT_FALSE(c.sumo.signal_delays);
  EXPECT_FALSE(apply_sumo_table(c).signal_delays);
  const ScenarioConfig d = testing::load_config(testing::source_dir() + "/configs/default.toml");
  EXPECT_TRUE(d.sumo.signal_delays);
  EXPECT_FALSE(d.signal_delays);  // world model: the paper's planning
  EXPECT_TRUE(apply_sumo_table(d).signal_delays);
  testing::write_file(dir + "/c.toml", "[scenario]\nnet = \"x.net.xml\"\n[demand.requests_per_hour]\nlow = 3\n"
                                       "[sumo]\nsignal_delays = 2\n");
  EXPECT_THROW(testing::load_config(dir + "/c.toml"), InputError);
}

// The files a SUMO configuration loads, resolved against its folder in SUMO's order.
TEST(ScenarioConfig, SumoConfigurationFilesResolveAgainstItsFolder) {
  const std::string dir = testing::temp_dir("config_sumocfg");
  testing::write_file(dir + "/run.sumocfg",
                      "<configuration>\n  <input>\n    <net-file value=\"n.net.xml\"/>\n"
                      "    <additional-files value=\"a.add.xml, sub/b.add.xml ../c.add.xml\"/>\n  </input>\n"
                      "</configuration>\n");
  const std::vector<std::string> files = sumocfg_files(dir + "/run.sumocfg", "additional-files");
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0], (std::filesystem::absolute(dir) / "a.add.xml").lexically_normal().string());
  EXPECT_EQ(files[1], (std::filesystem::absolute(dir) / "sub" / "b.add.xml").lexically_normal().string());
  EXPECT_EQ(files[2], (std::filesystem::absolute(dir) / ".." / "c.add.xml").lexically_normal().string());
  EXPECT_TRUE(sumocfg_files(dir + "/run.sumocfg", "route-files").empty());
  testing::write_file(dir + "/bad.sumocfg", "<configuration>\n  <input>\n");
  EXPECT_THROW(sumocfg_files(dir + "/bad.sumocfg", "route-files"), InputError);
}

TEST(ScenarioConfig, ErrorsNameFileLineKeyAndExpectation) {
  const std::string net = "net = \"" + testing::source_dir() + "/nets/downtown.net.xml\"\n";
  std::string e = error_of("[scenario]\n" + net + "taxis = \"three\"\n[demand.requests_per_hour]\nlow = 3\n");
  EXPECT_NE(e.find("c.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("scenario.taxis"), std::string::npos) << e;
  EXPECT_NE(e.find("integer"), std::string::npos) << e;

  e = error_of("[scenario]\n" + net + "taxi = 3\n[demand.requests_per_hour]\nlow = 3\n");
  EXPECT_NE(e.find("c.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'scenario.taxi'"), std::string::npos) << e;

  e = error_of("[scenario]\n" + net + "horizon = 0\n[demand.requests_per_hour]\nlow = 3\n");
  EXPECT_NE(e.find("[1, 100000]"), std::string::npos) << e;

  e = error_of("[scenario\nnet = 1\n");
  EXPECT_NE(e.find("c.toml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("TOML"), std::string::npos) << e;

  e = error_of("[scenario]\n" + net + "edge_time = \"warp\"\n[demand.requests_per_hour]\nlow = 3\n");
  EXPECT_NE(e.find("one-epoch"), std::string::npos) << e;

  e = error_of("[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n[sumo]\nlight_programs = \"first\"\n");
  EXPECT_NE(e.find("c.toml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("loaded-last"), std::string::npos) << e;

  e = error_of("[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n[eval]\npolicies = [\"greedy\", \"magic\"]\n");
  EXPECT_NE(e.find("magic"), std::string::npos) << e;

  e = error_of("[scenario]\n" + net);
  EXPECT_NE(e.find("needs demand"), std::string::npos) << e;

  e = error_of("[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n[sumo]\ndropoff_s = -5\n");
  EXPECT_NE(e.find("sumo.dropoff_s"), std::string::npos) << e;

  // SUMO steps whole seconds.
  e = error_of("[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n[sumo]\nepoch_s = 7.5\n");
  EXPECT_NE(e.find("c.toml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("whole number in [1, 3600] (SUMO steps 1 s), got 7.5"), std::string::npos) << e;
  EXPECT_EQ(error_of("[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n[sumo]\nepoch_s = 8.0\n"), "");
}

TEST(ScenarioConfig, ParamOverridesAreChecked) {
  ScenarioConfig c = testing::load_config(testing::source_dir() + "/configs/default.toml");
  EXPECT_THROW(apply_param_override(c, "greedy.speed=3", core_policies()), InputError);
  EXPECT_THROW(apply_param_override(c, "nonsense", core_policies()), InputError);
  EXPECT_THROW(apply_param_override(c, "nobody.x=1", core_policies()), InputError);
}

}  // namespace
}  // namespace fleetplay
