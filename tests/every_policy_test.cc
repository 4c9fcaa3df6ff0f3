// Every registered policy (the whole registry, as the program assembles it) and every world's
// own dispatcher, in every registered world it runs in, on a small uncongested scenario: every request is served, the reported waits
// agree with the world's own account (the model's stage costs; SUMO's tripinfo), and the
// same seed gives the same result.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <cmath>
#include <filesystem>
#include <map>

#include "app/registries.h"
#include "config/scenario_config.h"
#include "run/model_world.h"
#include "run/run_episode.h"
#include "test_support.h"

namespace fleetplay {
namespace {

struct Case {
  std::string policy, world;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.policy << " in world " << c.world; }

std::vector<Case> every_policy_in_every_world() {
  std::vector<Case> cases;
  for (const WorldInfo& w : fleetplay_worlds().worlds()) {
    // A world with its own taxis and persons (a user's SUMO scenario) draws none: its every-
    // policy test runs SUMO's taxi scenarios (sumo_scenario_test.cc).
    if (w.own_demand) continue;
    for (const PolicyInfo& p : fleetplay_policies().policies()) cases.push_back({p.name, w.name});
    for (const WorldDispatcher& d : w.dispatchers) cases.push_back({d.name, w.name});
  }
  return cases;
}

// The default grid for 30 minutes, requests only in the first 10: time enough to serve all.
// (Or congested: see the constructor.)
struct Uncongested {
  ScenarioConfig config;
  Scenario scenario;
  EpisodeDraw draw;
  // max_wait_min > 0: requests through all 30 minutes, impatient ones.
  explicit Uncongested(const std::string& world, double max_wait_min = 0) {
    config = load_scenario_config(testing::source_dir() + "/configs/default.toml", fleetplay_vocabulary());
    config.horizon = 30;
    config.max_wait_min = max_wait_min;
    config.params.set("rollout.samples", 200);
    config.params.set("rollout-ce.samples", 100);
    config.params.set("tss.samples", 30);
    config.params.set("online-play.samples", 20);  // a GNN step costs ~100 greedy steps
    config.params.set("online-play.lookahead", 4);
    config.params.set("online-play.lookahead_s", 0);  // 4 steps in world sumo too (speed)
    config = for_world(config, fleetplay_worlds().get(world), fleetplay_policies());
    scenario = build_scenario(config);
    draw = draw_episode(scenario, scenario.demand("high"), 77);
    const int last = max_wait_min > 0 ? scenario.horizon : scenario.horizon / 3;
    for (int k = last; k < scenario.horizon; ++k) draw.arrivals[k].clear();
  }
  int requests() const {
    int n = 0;
    for (const auto& a : draw.arrivals) n += static_cast<int>(a.size());
    return n;
  }
};

// Boarding minus injection per person of SUMO's tripinfo, in minutes.
std::map<std::string, double> tripinfo_waits(const std::string& path, double epoch_s) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(path.c_str())) << path;
  std::map<std::string, double> waits;
  for (const pugi::xml_node p : doc.child("tripinfos").children("personinfo")) {
    const double depart = p.child("ride").attribute("depart").as_double(-1);
    const double injected = p.attribute("depart").as_double(-1);
    if (depart >= 0) waits[p.attribute("id").value()] = (depart - std::floor(injected / epoch_s) * epoch_s) / 60.0;
  }
  return waits;
}

// The case's episode twice with the same seed, SUMO's files in a fresh folder `dir`;
// model_epochs: world model's own count of the waits, in epochs.
struct TwoRuns {
  std::string dir;
  std::vector<EpisodeResult> runs;
  int64_t model_epochs = 0;
};
TwoRuns run_twice(const Case& c, const Uncongested& u, const std::string& folder) {
  TwoRuns out;
  std::string name = c.policy + "_" + c.world;
  for (char& ch : name)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  out.dir = testing::temp_dir(folder + "_" + name);
  WorldSettings settings;
  settings.out_dir = out.dir;
  for (int run = 0; run < 2; ++run) {
    const DemandModel& d = u.scenario.demand("high");
    const Controller controller =
        make_controller(fleetplay_worlds().get(c.world), fleetplay_policies(), c.policy, u.scenario, u.config, settings,
                        [&](const World& w) { return policy_env(u.scenario, w, d, 1); });
    EpisodeOptions options;
    options.seed = 77;
    out.runs.push_back(run_episode(*controller.world, *controller.policy, u.draw, options));
    if (auto* model = dynamic_cast<ModelWorld*>(controller.world.get())) out.model_epochs = model->total_wait_epochs();
  }
  return out;
}

class EveryPolicy : public ::testing::TestWithParam<Case> {};

TEST_P(EveryPolicy, ServesEveryRequestConsistentlyAndReproducibly) {
  const Case c = GetParam();
  const Uncongested u(c.world);
  ASSERT_GT(u.requests(), 1);
  const auto [dir, runs, model_epochs] = run_twice(c, u, "every_policy");
  const EpisodeResult& r = runs[0];
  EXPECT_EQ(r.requests, u.requests());
  EXPECT_EQ(r.served, r.requests) << c.policy << " in world " << c.world;
  EXPECT_EQ(r.illegal_controls, 0) << c.policy << " in world " << c.world << " gave controls the model does not allow";
  EXPECT_EQ(r.detoured_moves, 0) << c.policy << " in world " << c.world << " asked for turns SUMO does not permit";
  EXPECT_EQ(r.policy_fallbacks, 0) << c.policy << " in world " << c.world << " fell back to a simpler rule";
  EXPECT_EQ(r.state_drift, 0) << c.policy << " in world " << c.world << ": the planning state drifted from the world's";
  ASSERT_EQ(static_cast<int>(r.waits_min.size()), r.requests);
  double sum = 0;
  for (double w : r.waits_min) sum += w;
  EXPECT_NEAR(sum, r.total_wait_min, 1e-9);
  if (c.world == "model") {
    EXPECT_EQ(r.total_wait_min, model_epochs * u.scenario.epoch_s / 60.0);  // the stage costs, exactly
  } else {
    const auto waits = tripinfo_waits(dir + "/tripinfo.xml", u.scenario.epoch_s);
    EXPECT_EQ(static_cast<int>(waits.size()), r.served);
    double tripinfo_sum = 0;
    for (const auto& [person, w] : waits) tripinfo_sum += w;
    EXPECT_NEAR(tripinfo_sum, r.total_wait_min, 1e-6);
  }
  // The request log (requests.csv) tells the same: every request, who boarded it, its wait.
  ASSERT_EQ(static_cast<int>(r.request_log.size()), r.requests + r.rejected);
  int boarded = 0;
  double logged_wait = 0;
  for (size_t i = 0; i < r.request_log.size(); ++i) {
    const RequestRecord& q = r.request_log[i];
    EXPECT_EQ(q.id, static_cast<int32_t>(i));
    if (q.rejected) continue;
    logged_wait += q.wait_min;
    if (q.boarded_s >= 0) {
      ++boarded;
      EXPECT_EQ(q.taxi.rfind("taxi", 0), 0u) << q.taxi;
      EXPECT_NEAR(q.wait_min, (q.boarded_s - q.arrival_s) / 60.0, 1e-9);
    }
  }
  EXPECT_EQ(boarded, r.served);
  EXPECT_NEAR(logged_wait, r.total_wait_min, 1e-6);
  EXPECT_EQ(runs[1].waits_min, r.waits_min) << "same seed, different result";
  EXPECT_EQ(runs[1].served, r.served);
}

// With a maximum wait (3 epochs in world model, a minute in SUMO, where taxis are quicker) and
// requests all the time: some leave, each after just that wait (in SUMO: at the first decision
// after it), served + left + waiting are all, the waits agree with the world's own account,
// and the same seed gives the same result.
TEST_P(EveryPolicy, LetsRequestsLeaveAfterTheMaximumWait) {
  const Case c = GetParam();
  const double max_wait_min = c.world == "model" ? 3 : 1;
  const Uncongested u(c.world, max_wait_min);
  const auto [dir, runs, model_epochs] = run_twice(c, u, "every_policy_impatient");
  const EpisodeResult& r = runs[0];
  EXPECT_EQ(r.requests, u.requests());
  EXPECT_GT(r.abandoned, 0) << c.policy << " in world " << c.world << ": every request was served in time";
  EXPECT_GT(r.served, 0);
  EXPECT_EQ(r.illegal_controls, 0);
  EXPECT_EQ(r.state_drift, 0);
  int left = 0, boarded = 0, waiting = 0;
  double logged_wait = 0;
  const double epoch_min = u.scenario.epoch_s / 60.0;
  for (const RequestRecord& q : r.request_log) {
    if (q.rejected) continue;
    logged_wait += q.wait_min;
    if (q.abandoned) {
      ++left;
      EXPECT_LT(q.boarded_s, 0);
      EXPECT_GE(q.wait_min, max_wait_min - 1e-9);
      EXPECT_LT(q.wait_min, max_wait_min + epoch_min + 1e-9);
    } else if (q.boarded_s >= 0) {
      ++boarded;
      // fleetplay boards in time; SUMO's dispatcher keeps whom it has sent a taxi to.
      if (c.world == "model") {
        EXPECT_LE(q.wait_min, max_wait_min + 1e-9);
      }
    } else {
      ++waiting;
    }
  }
  EXPECT_EQ(left, r.abandoned);
  EXPECT_EQ(boarded, r.served);
  EXPECT_EQ(left + boarded + waiting, r.requests);
  EXPECT_NEAR(logged_wait, r.total_wait_min, 1e-6);
  if (c.world == "model") {
    EXPECT_EQ(r.total_wait_min, model_epochs * u.scenario.epoch_s / 60.0);  // without the planning penalty
  } else {
    // Whoever left has no taxi ride in SUMO's tripinfo.
    EXPECT_EQ(static_cast<int>(tripinfo_waits(dir + "/tripinfo.xml", u.scenario.epoch_s).size()), r.served);
  }
  EXPECT_EQ(runs[1].waits_min, r.waits_min) << "same seed, different result";
  EXPECT_EQ(runs[1].abandoned, r.abandoned);
}

INSTANTIATE_TEST_SUITE_P(WholeRegistry, EveryPolicy, ::testing::ValuesIn(every_policy_in_every_world()),
                         [](const auto& info) {
                           std::string n = info.param.policy + "_in_" + info.param.world;
                           for (char& ch : n)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace fleetplay
