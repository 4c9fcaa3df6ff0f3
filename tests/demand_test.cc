#include <gtest/gtest.h>

#include "demand/demand_model.h"
#include "test_support.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

TEST(Smoothing, IsThePapersFormulaExactly) {
  // p(y) = (s_y + 1/|V|) / (1 + sum s), |V| = 4, sum s = 4.
  const auto p = smoothed_node_distribution({2, 0, 1, 1});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[0], 2.25 / 5);
  EXPECT_DOUBLE_EQ(p[1], 0.25 / 5);
  EXPECT_DOUBLE_EQ(p[2], 1.25 / 5);
  EXPECT_DOUBLE_EQ(p[3], 1.25 / 5);
  EXPECT_DOUBLE_EQ(p[0] + p[1] + p[2] + p[3], 1.0);
  // No observation: uniform.
  for (double x : smoothed_node_distribution({0, 0, 0})) EXPECT_DOUBLE_EQ(x, 1.0 / 3);
}

TEST(EtaEstimate, CountsRequestsPerEpochIncludingEmptyOnes) {
  // Window [0, 300) in 60 s epochs: counts 2, 0, 1, 0, 0 (the request at 300 is outside).
  int clipped = -1;
  const auto h = estimate_eta({10, 50, 130, 300, -5}, {{0, 300}}, 60, -1, &clipped);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0], 3);
  EXPECT_EQ(h[1], 1);
  EXPECT_EQ(h[2], 1);
  EXPECT_EQ(clipped, 0);
  // B = 1 clips the epoch with two requests.
  const auto c = estimate_eta({10, 50, 130}, {{0, 300}}, 60, 1, &clipped);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[1], 2);
  EXPECT_EQ(clipped, 1);
  // Two windows (the same hour on two days) pool their epochs.
  const auto two = estimate_eta({10, 3610}, {{0, 120}, {3600, 3720}}, 60, -1);
  EXPECT_EQ(two[0], 2);
  EXPECT_EQ(two[1], 2);
}

TEST(DemandEstimate, PickupsAndDropoffsSeparately) {
  std::vector<Trip> trips(4);
  trips[0].request_time_s = 10, trips[0].pickup_node = 0, trips[0].dropoff_node = 1;
  trips[1].request_time_s = 20, trips[1].pickup_node = 0, trips[1].dropoff_node = -1;  // leaves the map
  trips[2].request_time_s = 70, trips[2].pickup_node = -1, trips[2].dropoff_node = 2;  // enters the map
  trips[3].request_time_s = 900, trips[3].pickup_node = 1, trips[3].dropoff_node = 1;  // outside window
  const DemandModel m = estimate_demand(trips, 3, {{0, 120}}, 60, -1, "test");
  // p_eta from in-map pickups: epochs [0,60) has 2, [60,120) has 0.
  EXPECT_DOUBLE_EQ(m.eta.probability(0), 0.5);
  EXPECT_DOUBLE_EQ(m.eta.probability(2), 0.5);
  EXPECT_DOUBLE_EQ(m.pickup.probability(0), (2 + 1.0 / 3) / 3);
  EXPECT_DOUBLE_EQ(m.pickup.probability(1), (1.0 / 3) / 3);
  EXPECT_DOUBLE_EQ(m.dropoff.probability(1), (1 + 1.0 / 3) / 3);
  EXPECT_DOUBLE_EQ(m.dropoff.probability(2), (1 + 1.0 / 3) / 3);
  EXPECT_DOUBLE_EQ(m.dropoff.probability(0), (1.0 / 3) / 3);
}

TEST(Categorical, SamplingFrequenciesMatchWithFixedSeed) {
  const Categorical c({0.5, 0.3, 0.15, 0.05, 0.0});
  Rng rng(42);
  std::vector<int> hits(5, 0);
  const int n = 400000;
  for (int i = 0; i < n; ++i) ++hits[c.sample(rng)];
  EXPECT_NEAR(hits[0] / double(n), 0.5, 0.004);
  EXPECT_NEAR(hits[1] / double(n), 0.3, 0.004);
  EXPECT_NEAR(hits[2] / double(n), 0.15, 0.003);
  EXPECT_NEAR(hits[3] / double(n), 0.05, 0.002);
  EXPECT_EQ(hits[4], 0);
  // Same seed, same sequence.
  Rng a(7), b(7);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(c.sample(a), c.sample(b));
}

TEST(TruncatedPoisson, HasTheRequestedMean) {
  for (double mean : {0.05, 0.15, 25.0 / 60, 2.5}) {
    const Categorical c(truncated_poisson_with_mean(mean, 6));
    EXPECT_NEAR(c.mean(), mean, 1e-9);
    EXPECT_EQ(c.size(), 7);
  }
}

TEST(SyntheticDemand, DefaultLevelsHaveThePapersRates) {
  const StreetGraph g = load_street_graph(testing::source_dir() + "/nets/downtown.net.xml");
  for (double rate : {3.0, 9.0, 25.0}) {
    const DemandModel m = synthetic_demand(g, rate, 60, 6, "x");
    EXPECT_NEAR(m.eta.mean() * 60, rate, 1e-9);
    EXPECT_NEAR(m.requests_per_hour(), rate, 1e-9);
    EXPECT_EQ(m.pickup.size(), 42);
    for (int i = 0; i < 42; ++i) EXPECT_GT(m.pickup.probability(i), 0);  // smoothing: every node possible
  }
  // Per epoch: 15 s epochs carry a quarter of the per-minute mean.
  EXPECT_NEAR(synthetic_demand(g, 25, 15, 6, "x").eta.mean(), 25.0 / 240, 1e-9);
}

TEST(RescaleEpoch, ThinningAndConvolutionKeepTheRate) {
  const StreetGraph g = testing::grid_graph(3, 3);
  const DemandModel per_minute = synthetic_demand(g, 120, 60, 6, "x");  // 2 per minute
  const DemandModel quarter = rescale_epoch(per_minute, 15);
  EXPECT_NEAR(quarter.eta.mean(), per_minute.eta.mean() / 4, 1e-9);
  EXPECT_NEAR(quarter.requests_per_hour(), per_minute.requests_per_hour(), 1e-9);
  const DemandModel back = rescale_epoch(quarter, 60);
  EXPECT_NEAR(back.eta.mean(), per_minute.eta.mean(), 1e-9);
  EXPECT_THROW(rescale_epoch(per_minute, 90), std::invalid_argument);
}

TEST(DemandFile, RoundTripsAndChecksNodes) {
  const StreetGraph g = testing::grid_graph(3, 3);
  const std::string dir = testing::temp_dir("demand_file");
  std::vector<DemandModel> models = {synthetic_demand(g, 3, 60, 6, "low"), synthetic_demand(g, 25, 60, 6, "high")};
  write_demand_file(dir + "/d.txt", g, models, "written by a test");
  const auto back = read_demand_file(dir + "/d.txt", g);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].name, "high");
  for (int i = 0; i < g.num_nodes(); ++i) EXPECT_DOUBLE_EQ(back[1].pickup.probability(i), models[1].pickup.probability(i));
  EXPECT_DOUBLE_EQ(back[0].eta.mean(), models[0].eta.mean());
  // A graph with other junctions rejects the file, naming it and the line.
  const StreetGraph other = testing::grid_graph(2, 2);
  try {
    read_demand_file(dir + "/d.txt", other);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("d.txt:3"), std::string::npos) << e.what();
  }
}

TEST(DemandFile, MalformedLinesAreNamed) {
  const StreetGraph g = testing::grid_graph(1, 2);
  const std::string dir = testing::temp_dir("demand_bad");
  testing::write_file(dir + "/bad.txt", "fleetplay-demand 1\nnodes 2 0_0 0_1\nmodel a\nepoch_s 60\neta 0.5 x\n");
  try {
    read_demand_file(dir + "/bad.txt", g);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:5"), std::string::npos) << e.what();
  }
  testing::write_file(dir + "/sum.txt", "fleetplay-demand 1\nnodes 2 0_0 0_1\nmodel a\neta 0.5 0.4\n");
  EXPECT_THROW(read_demand_file(dir + "/sum.txt", g), InputError);
  testing::write_file(dir + "/open.txt", "fleetplay-demand 1\nnodes 2 0_0 0_1\nmodel a\neta 1\npickup 0.5 0.5\n");
  EXPECT_THROW(read_demand_file(dir + "/open.txt", g), InputError);
}

}  // namespace
}  // namespace fleetplay
