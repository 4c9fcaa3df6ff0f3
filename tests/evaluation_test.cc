#include <gtest/gtest.h>

#include "config/scenario_config.h"
#include <filesystem>

#include "run/chart.h"
#include "run/episode.h"
#include "run/evaluation.h"
#include "run/results_writer.h"
#include "run/fleet_writer.h"
#include "run/model_world.h"
#include "run/run_episode.h"
#include "policy/core_policies.h"
#include "test_support.h"

namespace fleetplay {
namespace {

Scenario default_scenario() {
  return build_scenario(testing::load_config(testing::source_dir() + "/configs/default.toml"));
}

// The chart goes through gnuplot without a shell: quotes in the folder or the title are text.
TEST(Chart, AFolderAndTitleWithQuotesStillGetTheirChart) {
  const std::string dir = testing::temp_dir("chart") + "/it's \"quoted\"";
  std::filesystem::create_directories(dir);
  std::vector<ResultRow> rows;
  for (const char* policy : {"greedy", "rollout"})
    for (int e = 0; e < 2; ++e) {
      ResultRow r;
      r.scenario = "s";
      r.world = "model";
      r.demand = "low";
      r.policy = policy;
      r.episode = e;
      r.total_wait_min = policy[0] == 'g' ? 10 + e : 5 + e;
      rows.push_back(r);
    }
  std::string message;
  const bool ok = write_chart(rows, dir, "a \"title\" with 'quotes' and a \\", &message);
  if (message.find("gnuplot not found") != std::string::npos) GTEST_SKIP() << message;
  EXPECT_TRUE(ok) << message;
  EXPECT_TRUE(std::filesystem::exists(dir + "/chart.png")) << message;
}

TEST(Episode, WaitsAddUpToTheTotalCost) {
  const Scenario s = default_scenario();
  int64_t epochs = 0;
  const EpisodeResult r = testing::model_episode(s, s.demand("high"), "greedy", 123, &epochs);
  EXPECT_GT(r.requests, 0);
  EXPECT_EQ(static_cast<int>(r.waits_min.size()), r.requests);
  double sum = 0;
  for (double w : r.waits_min) sum += w;  // one-minute epochs: whole minutes, exact
  EXPECT_EQ(sum, static_cast<double>(epochs));
  EXPECT_EQ(r.total_wait_min, static_cast<double>(epochs));
  EXPECT_LE(r.served, r.requests);
}

TEST(Episode, SameSeedSameResultDifferentSeedDifferentDraw) {
  const Scenario s = default_scenario();
  const EpisodeResult a = testing::model_episode(s, s.demand("high"), "greedy", 5);
  const EpisodeResult b = testing::model_episode(s, s.demand("high"), "greedy", 5);
  EXPECT_EQ(a.total_wait_min, b.total_wait_min);
  EXPECT_EQ(a.waits_min, b.waits_min);
  const EpisodeDraw d5 = draw_episode(s, s.demand("high"), 5), d6 = draw_episode(s, s.demand("high"), 6);
  bool same_arrivals = true;
  for (int k = 0; k < s.horizon; ++k) same_arrivals = same_arrivals && d5.arrivals[k].size() == d6.arrivals[k].size();
  EXPECT_FALSE(d5.taxi_nodes == d6.taxi_nodes && same_arrivals);
  // The draw does not depend on the policy: it is made before any decision.
  EXPECT_EQ(draw_episode(s, s.demand("high"), 5).taxi_nodes, d5.taxi_nodes);
}

TEST(Evaluation, IdenticalResultsForAnyNumberOfJobs) {
  const Scenario s = default_scenario();
  EvalSpec spec;
  spec.policies = {"greedy"};
  spec.demands = {"low", "high"};
  spec.episodes = 12;
  spec.seed = 9;
  spec.jobs = 1;
  const auto one = run_model_evaluation(s, spec);
  spec.jobs = 3;
  const auto three = run_model_evaluation(s, spec);
  ASSERT_EQ(one.size(), 24u);
  ASSERT_EQ(one.size(), three.size());
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].demand, three[i].demand);
    EXPECT_EQ(one[i].episode, three[i].episode);
    EXPECT_EQ(one[i].seed, three[i].seed);
    EXPECT_EQ(one[i].requests, three[i].requests);
    EXPECT_EQ(one[i].served, three[i].served);
    EXPECT_EQ(one[i].total_wait_min, three[i].total_wait_min);
    EXPECT_EQ(one[i].p90_wait_min, three[i].p90_wait_min);
  }
}

TEST(Evaluation, DemandLevelsHaveTheirRates) {
  const Scenario s = default_scenario();
  EvalSpec spec;
  spec.policies = {"greedy"};
  spec.demands = {"low", "medium", "high"};
  spec.episodes = 200;
  spec.jobs = 2;
  const auto rows = run_model_evaluation(s, spec);
  const auto sums = summarise(rows);
  ASSERT_EQ(sums.size(), 3u);
  EXPECT_NEAR(sums[0].mean_requests, 3, 0.6);
  EXPECT_NEAR(sums[1].mean_requests, 9, 1.0);
  EXPECT_NEAR(sums[2].mean_requests, 25, 1.5);
}

TEST(ResultsWriter, CsvRoundTripAndTableForm) {
  std::vector<ResultRow> rows;
  auto row = [&](const std::string& demand, const std::string& policy, double wait) {
    ResultRow r;
    r.scenario = "s", r.world = "model", r.demand = demand, r.policy = policy, r.total_wait_min = wait;
    rows.push_back(r);
  };
  row("low", "a", 10), row("low", "a", 14), row("low", "b", 2), row("low", "c", 7);
  const std::string dir = testing::temp_dir("results_writer");
  write_results_csv(dir + "/results.csv", rows);
  const auto back = read_results_csv(dir + "/results.csv");
  ASSERT_EQ(back.size(), rows.size());
  EXPECT_EQ(back[3].total_wait_min, 7);
  const auto sums = summarise(rows);
  // a: mean 12 (the max) -> 1, b: 2 (the min) -> 0, c: 7 -> 0.5.
  EXPECT_DOUBLE_EQ(sums[0].normalised, 1.0);
  EXPECT_DOUBLE_EQ(sums[1].normalised, 0.0);
  EXPECT_DOUBLE_EQ(sums[2].normalised, 0.5);
  const std::string md = format_table_md(rows, "t");
  EXPECT_NE(md.find("| a | 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| c | 0.50 |"), std::string::npos) << md;
  EXPECT_NE(md.find("2.0 / 12.0"), std::string::npos) << md;
}

TEST(WaitStats, MeanAndNearestRankP90) {
  ResultRow r;
  fill_wait_stats({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, r);
  EXPECT_DOUBLE_EQ(r.mean_wait_min, 5.5);
  EXPECT_DOUBLE_EQ(r.p90_wait_min, 9);
  fill_wait_stats({1.5}, r);
  EXPECT_DOUBLE_EQ(r.p90_wait_min, 1.5);
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// The model world's fleet measures on the 3 x 3 grid (100 m streets): one taxi at 0 drives
// two streets to the request at 2 (empty), boards it and rides two streets to 8 (occupied),
// then stands (idle).
TEST(FleetMeasures, TheModelWorldCountsItsStreets) {
  Scenario s;
  s.name = "grid";
  s.graph = std::make_shared<StreetGraph>(testing::grid_graph(3, 3));
  s.model = std::make_shared<PlanningModel>(*s.graph);
  s.taxis = 1;
  s.horizon = 12;
  s.demands.push_back(synthetic_demand(*s.graph, 1, 60, 6, "any"));
  EpisodeDraw draw;
  draw.taxi_nodes = {0};
  draw.arrivals.resize(s.horizon);
  draw.arrivals[0].push_back(Request{-1, 2, 8, 0});
  ModelWorld world(s);
  const std::unique_ptr<Policy> greedy = core_policies().make("greedy", policy_env(s, world, s.demands[0], 1));
  EpisodeOptions options;
  const EpisodeResult r = run_episode(world, *greedy, draw, options);
  ASSERT_EQ(r.served, 1);
  EXPECT_NEAR(r.fleet.empty_km, 0.2, 1e-9);
  EXPECT_NEAR(r.fleet.occupied_km, 0.2, 1e-9);
  EXPECT_EQ(r.fleet.pickup_km, -1);  // the planning model has no drive to a pickup
  EXPECT_NEAR(r.fleet.idle_share + r.fleet.empty_share + r.fleet.occupied_share, 1, 1e-12);
  EXPECT_GT(r.fleet.idle_share, 0.5);
  const std::string row = format_fleet_row("any", "greedy", 0, "model", r);
  EXPECT_EQ(row.rfind("any,greedy,0,graph,0.200,,0.200,", 0), 0u) << row;
}

}  // namespace
}  // namespace fleetplay
