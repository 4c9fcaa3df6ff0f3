// The pieces of Sec. III-C without networks: W1, the q-valid radius, the current demand
// estimate, the switching rule, representative demands, demand schedules.
#include <gtest/gtest.h>

#include <cmath>

#include "config/scenario_config.h"
#include "demand/categorical.h"
#include "demand/demand_model.h"
#include "demand/demand_switcher.h"
#include "demand/recent_demand.h"
#include "demand/representative_demands.h"
#include "demand/wasserstein.h"
#include "policy/milp.h"
#include "run/demand_schedule.h"
#include "test_support.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

// The Kantorovich LP of the paper: min sum f_ij |i - j| s.t. rows sum to p, columns to q.
double transport_lp(const std::vector<double>& p, const std::vector<double>& q) {
  Milp lp;
  const int n = static_cast<int>(p.size());
  std::vector<std::vector<int>> f(n, std::vector<int>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) f[i][j] = lp.add_column(0, 1, std::abs(i - j), false);
  for (int i = 0; i < n; ++i) {
    std::vector<int> row, col;
    for (int j = 0; j < n; ++j) row.push_back(f[i][j]), col.push_back(f[j][i]);
    lp.add_row(row, std::vector<double>(n, 1.0), p[i], p[i]);
    lp.add_row(col, std::vector<double>(n, 1.0), q[i], q[i]);
  }
  const Milp::Result r = lp.minimize(10);
  EXPECT_TRUE(r.optimal);
  return r.objective;
}

std::vector<double> random_distribution(Rng& rng, int n) {
  std::vector<double> p(n);
  double total = 0;
  for (double& x : p) total += x = rng.uniform() < 0.3 ? 0.0 : rng.uniform();
  if (total == 0) p[0] = total = 1;
  for (double& x : p) x /= total;
  return p;
}

TEST(Wasserstein, IdenticalIsZeroAndAUnitShiftIsOne) {
  EXPECT_DOUBLE_EQ(wasserstein1({0.2, 0.5, 0.3}, {0.2, 0.5, 0.3}), 0);
  EXPECT_DOUBLE_EQ(wasserstein1({1, 0}, {0, 1}), 1);
  EXPECT_DOUBLE_EQ(wasserstein1({0.5, 0.5, 0}, {0, 0.5, 0.5}), 1);  // the whole mass one step up
  EXPECT_DOUBLE_EQ(wasserstein1({1}, {0, 0, 0, 1}), 3);            // a shorter support is padded
  EXPECT_DOUBLE_EQ(wasserstein1({0.5, 0, 0.5}, {0, 1, 0}), 1);     // symmetric spread: 0.5 + 0.5
  EXPECT_THROW(wasserstein1({0.5}, {1}), std::invalid_argument);
}

TEST(Wasserstein, EqualsTheKantorovichLinearProgramOnRandomPairs) {
  Rng rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + static_cast<int>(rng.below(6));
    const auto p = random_distribution(rng, n), q = random_distribution(rng, n);
    EXPECT_NEAR(wasserstein1(p, q), transport_lp(p, q), 1e-7) << "trial " << trial;
  }
}

TEST(QValidRadius, IsTheBoundOfRanEtAlForEitherLogBase) {
  // (B + 0.75)(-log(1-q)/X + 2 sqrt(-log(1-q)/X)), values computed independently.
  EXPECT_NEAR(q_valid_radius(6, 0.54, 5000, LogBase::kTen), 0.11132672065917841, 1e-12);
  EXPECT_NEAR(q_valid_radius(6, 0.54, 5000, LogBase::kE), 0.16928765045878105, 1e-12);
  EXPECT_NEAR(q_valid_radius(10, 0.9, 1000, LogBase::kTen), 0.6906396969362015, 1e-12);
  EXPECT_NEAR(q_valid_radius(10, 0.9, 1000, LogBase::kE), 1.0564358608701236, 1e-12);
  EXPECT_NEAR(q_valid_radius(0, 0.5, 1, LogBase::kE), 1.7686923021565053, 1e-12);
  // More data, a smaller radius; a surer q, a larger one.
  EXPECT_LT(q_valid_radius(6, 0.54, 50000, LogBase::kTen), q_valid_radius(6, 0.54, 5000, LogBase::kTen));
  EXPECT_GT(q_valid_radius(6, 0.9, 5000, LogBase::kTen), q_valid_radius(6, 0.54, 5000, LogBase::kTen));
  EXPECT_THROW(q_valid_radius(6, 1.0, 5000, LogBase::kTen), std::invalid_argument);
  EXPECT_THROW(q_valid_radius(6, 0.5, 0, LogBase::kTen), std::invalid_argument);
  EXPECT_EQ(parse_log_base("e"), LogBase::kE);
  EXPECT_THROW(parse_log_base("2"), std::invalid_argument);
}

TEST(RecentDemand, CountsWholeMinutesSmoothedAndStartsFromThePrior) {
  RecentDemand r(60, 2, 3);  // B = 2, W = 3 minutes
  r.reset({0, 1, 0});        // believed: one request every minute
  // Nothing observed yet: three prior minutes of one request each.
  auto p = r.estimate(0);
  EXPECT_NEAR(p[0], (0 + 1.0 / 3) / 4, 1e-12);
  EXPECT_NEAR(p[1], (3 + 1.0 / 3) / 4, 1e-12);
  r.add(10, 2);   // minute 0: two requests
  r.add(70, 0);   // minute 1: none
  r.add(130, 5);  // minute 2: five, clipped to B
  // At 179 s only minutes 0 and 1 are whole: the window is (prior minute, 2, 0).
  p = r.estimate(179);
  EXPECT_NEAR(p[0], (1 + 1.0 / 3) / 4, 1e-12);
  EXPECT_NEAR(p[1], (1 + 1.0 / 3) / 4, 1e-12);
  EXPECT_NEAR(p[2], (1 + 1.0 / 3) / 4, 1e-12);
  p = r.estimate(180);  // minutes 0, 1, 2: counts 2, 0, 2 (clipped)
  EXPECT_NEAR(p[0], (1 + 1.0 / 3) / 4, 1e-12);
  EXPECT_NEAR(p[1], (0 + 1.0 / 3) / 4, 1e-12);
  EXPECT_NEAR(p[2], (2 + 1.0 / 3) / 4, 1e-12);
  // A distribution smoothed the same way: W p + the pseudo-count.
  const auto s = r.smoothed({0, 1, 0});
  EXPECT_NEAR(s[1], (3 + 1.0 / 3) / 4, 1e-12);
  EXPECT_THROW(r.add(100, 1), std::invalid_argument);  // back in time
}

TEST(RecentDemand, ConvergesToAStationaryDemand) {
  const std::vector<double> truth = truncated_poisson_with_mean(25 / 60.0, 6);
  const Categorical eta(truth);
  for (int window : {100, 1000, 10000}) {
    RecentDemand r(60, 6, window);
    r.reset({1});
    Rng rng(3);
    for (int k = 0; k < window; ++k) r.add(k * 60.0, eta.sample(rng));
    const double d = wasserstein1(r.estimate(window * 60.0), r.smoothed(truth));
    EXPECT_LT(d, 1.2 / std::sqrt(window)) << "W = " << window;  // the sampling error, ~0.65/sqrt(W)
  }
}

struct Levels {
  std::vector<double> low = truncated_poisson_with_mean(3 / 60.0, 6), high = truncated_poisson_with_mean(25 / 60.0, 6);
};

// Minutes of arrivals through the switcher, one decision at the start of every minute.
std::vector<ModelSwitch> drive(DemandSwitcher& s, const std::vector<const std::vector<double>*>& minutes, uint64_t seed) {
  Rng rng(seed);
  std::vector<ModelSwitch> out;
  for (int k = 0; k < static_cast<int>(minutes.size()); ++k) {
    if (auto sw = s.update(k, k * 60.0)) out.push_back(*sw);
    s.observe(k * 60.0, Categorical(*minutes[k]).sample(rng));
  }
  return out;
}

TEST(DemandSwitcher, SwitchesOnceToTheNearerModelWhenDemandRisesAndNeverOnStationaryDemand) {
  const Levels l;
  DemandSwitcher s({l.low, l.high}, {"low", "high"}, 60, {30, 2, q_valid_radius(6, 0.54, 5000, LogBase::kTen)});
  std::vector<const std::vector<double>*> change(30, &l.low);
  change.resize(90, &l.high);
  s.reset(0);
  const auto switches = drive(s, change, 1);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_EQ(switches[0].from, "low");
  EXPECT_EQ(switches[0].to, "high");
  EXPECT_GT(switches[0].epoch, 30);  // after the change, the rule cannot know before
  EXPECT_GE(switches[0].distance_from, switches[0].radius);
  EXPECT_LT(switches[0].distance_to, switches[0].distance_from);
  EXPECT_EQ(s.active(), 1);
  // Ten hours of low demand on low, one of high on high: no switch.
  s.reset(0);
  EXPECT_TRUE(drive(s, std::vector<const std::vector<double>*>(600, &l.low), 2).empty());
  s.reset(1);
  EXPECT_TRUE(drive(s, std::vector<const std::vector<double>*>(60, &l.high), 2).empty());
}

TEST(DemandSwitcher, InsideTheRadiusKeepsTheModelEvenWhenAnotherIsNearer) {
  // Centres 0.1 apart with theta 0.5: an estimate at the other centre is still inside.
  DemandSwitcher s({{0.9, 0.1}, {0.8, 0.2}}, {"a", "b"}, 60, {5, 0, 0.5});
  s.reset(0);
  std::vector<const std::vector<double>*> minutes;
  const std::vector<double> b = {0.8, 0.2};
  for (int k = 0; k < 60; ++k) minutes.push_back(&b);
  EXPECT_TRUE(drive(s, minutes, 4).empty());
  EXPECT_EQ(s.active(), 0);
}

TEST(DemandSwitcher, ConfirmationDelaysTheSwitchByThatManyMinutes) {
  const Levels l;
  std::vector<const std::vector<double>*> change(30, &l.low);
  change.resize(120, &l.high);
  const double theta = q_valid_radius(6, 0.54, 5000, LogBase::kTen);
  DemandSwitcher at_once({l.low, l.high}, {"low", "high"}, 60, {30, 0, theta});
  DemandSwitcher confirmed({l.low, l.high}, {"low", "high"}, 60, {30, 4, theta});
  at_once.reset(0);
  confirmed.reset(0);
  const auto a = drive(at_once, change, 5), c = drive(confirmed, change, 5);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(c.empty());
  EXPECT_GE(c[0].epoch, a[0].epoch + 4);
}

TEST(DemandSwitcher, HoldKeepsANewModelForThatLongWhateverTheEstimateDoes) {
  const Levels l;
  // A short window: a burst of high demand, then low again, switches there and back...
  std::vector<const std::vector<double>*> burst(30, &l.low);
  burst.resize(45, &l.high);
  burst.resize(120, &l.low);
  const double theta = q_valid_radius(6, 0.54, 5000, LogBase::kTen);
  DemandSwitcher free_to_flap({l.low, l.high}, {"low", "high"}, 60, {10, 0, theta, 0});
  DemandSwitcher holding({l.low, l.high}, {"low", "high"}, 60, {10, 0, theta, 120});
  free_to_flap.reset(0);
  holding.reset(0);
  const auto a = drive(free_to_flap, burst, 9), b = drive(holding, burst, 9);
  ASSERT_GE(a.size(), 2u);
  EXPECT_EQ(a[1].to, "low");
  // ... unless the model is held: the first switch is the same, the way back waits.
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].epoch, a[0].epoch);
}

TEST(RecentDemand, AForecastFillsTheLastLeadEpochsOfTheWindow) {
  RecentDemand r(60, 2, 4);
  r.reset({1, 0, 0});
  // The coming minutes are forecast at two requests each from minute 3 on, none before.
  r.set_forecast([](double t) { return t >= 180 ? std::vector<double>{0, 0, 1} : std::vector<double>{1, 0, 0}; }, 2);
  r.add(0, 1);
  r.add(60, 1);
  // At 120 s: seen minutes 0, 1 (one request each), forecast minutes 2 (none) and 3 (two).
  const auto p = r.estimate(120);
  EXPECT_NEAR(p[0], (1 + 1.0 / 3) / 5, 1e-12);
  EXPECT_NEAR(p[1], (2 + 1.0 / 3) / 5, 1e-12);
  EXPECT_NEAR(p[2], (1 + 1.0 / 3) / 5, 1e-12);
  EXPECT_THROW(r.set_forecast(nullptr, 1), std::invalid_argument);
  EXPECT_THROW(r.set_forecast([](double) { return std::vector<double>{1}; }, 4), std::invalid_argument);
}

TEST(DemandSwitcher, AForecastOfTheComingHourSwitchesBeforeTheEstimateCouldSeeIt) {
  const Levels l;
  const double theta = q_valid_radius(6, 0.54, 5000, LogBase::kTen);
  std::vector<const std::vector<double>*> day(60, &l.low);
  day.resize(120, &l.high);  // the historical model says the same: high from minute 60
  DemandSwitcher reactive({l.low, l.high}, {"low", "high"}, 60, {30, 2, theta});
  DemandSwitcher proactive({l.low, l.high}, {"low", "high"}, 60, {30, 2, theta});
  proactive.set_forecast([&](double t) { return t >= 3600 ? l.high : l.low; }, 20);
  reactive.reset(0);
  proactive.reset(0);
  const auto a = drive(reactive, day, 8), b = drive(proactive, day, 8);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_GT(a[0].epoch, 60);
  EXPECT_LE(b[0].epoch, 60);  // switched on the forecast, before the first high minute
  EXPECT_GT(b[0].epoch, 40);  // but not before the coming hour came within reach
}

TEST(Representatives, AreTheWassersteinMedoids) {
  // Point masses at 0, 1, 2, 10, 11 requests: two groups; their medoids are 1 and 10
  // (10 and 11 tie: the smaller index wins).
  auto at = [](int k) {
    std::vector<double> p(12, 0.0);
    p[k] = 1;
    return p;
  };
  EXPECT_EQ(choose_representatives({at(0), at(1), at(2), at(10), at(11)}, 2), (std::vector<int>{1, 3}));
  EXPECT_EQ(choose_representatives({at(0), at(1), at(2), at(10), at(11)}, 1), (std::vector<int>{2}));
  // A heavy weight pulls the single representative to its model.
  EXPECT_EQ(choose_representatives({at(0), at(1), at(2), at(10), at(11)}, 1, {1, 1, 1, 1, 100}), (std::vector<int>{4}));
  EXPECT_THROW(choose_representatives({at(0)}, 2), std::invalid_argument);
}

Scenario default_scenario() {
  return build_scenario(testing::load_config(testing::source_dir() + "/configs/default.toml"));
}

TEST(DemandSchedule, ParsesPiecesAndRefusesBadOnesByName) {
  const Scenario sc = default_scenario();
  const DemandSchedule s = parse_demand_schedule("0:low,30:high", sc);
  EXPECT_EQ(s.label, "0:low 30:high");
  ASSERT_EQ(s.pieces.size(), 2u);
  EXPECT_EQ(s.at(29.9).name, "low");
  EXPECT_EQ(s.at(30).name, "high");
  EXPECT_EQ(s.first().name, "low");
  EXPECT_EQ(parse_demand_schedule(s.label, sc).label, s.label);  // the label reads back
  EXPECT_EQ(parse_demand_schedule("medium", sc).pieces.size(), 1u);
  auto message = [&](const std::string& text) {
    try {
      parse_demand_schedule(text, sc);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("5:low,30:high").find("must start at minute 0"), std::string::npos);
  EXPECT_NE(message("0:low,30:huge").find("unknown demand level 'huge'"), std::string::npos);
  EXPECT_NE(message("0:low,30:huge").find("piece '30:huge'"), std::string::npos);
  EXPECT_NE(message("0:low,x:high").find("minute"), std::string::npos);
  EXPECT_NE(message("0:low,30:high,20:low").find("increasing"), std::string::npos);
  EXPECT_NE(message("0:low,high").find("MINUTE:LEVEL"), std::string::npos);
}

TEST(DemandSchedule, DrawsEachEpochFromItsPieceAndOnePieceIsThePlainDraw) {
  const Scenario sc = default_scenario();
  const DemandSchedule one = parse_demand_schedule("high", sc);
  const EpisodeDraw a = draw_episode(sc, one, 11), b = draw_episode(sc, sc.demand("high"), 11);
  ASSERT_EQ(a.arrivals.size(), b.arrivals.size());
  for (size_t k = 0; k < a.arrivals.size(); ++k) EXPECT_EQ(a.arrivals[k].size(), b.arrivals[k].size());
  // 0:low,30:high: the first half as low's draw (same stream), the second at high's rate.
  const DemandSchedule change = parse_demand_schedule("0:low,30:high", sc);
  double first = 0, second = 0;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    const EpisodeDraw d = draw_episode(sc, change, seed), low = draw_episode(sc, sc.demand("low"), seed);
    for (int k = 0; k < 30; ++k) {
      ASSERT_EQ(d.arrivals[k].size(), low.arrivals[k].size());
      first += d.arrivals[k].size();
    }
    for (int k = 30; k < 60; ++k) second += d.arrivals[k].size();
  }
  EXPECT_NEAR(first / 200, 1.5, 0.3);    // 3 an hour for half an hour
  EXPECT_NEAR(second / 200, 12.5, 1.0);  // 25 an hour
}

}  // namespace
}  // namespace fleetplay
