// The open policy registry (declared parameters as text and numbers, defaults, base policies
// by name, policies registered from outside the core), the episode loop's observers, and
// the lock-step lookahead with a batching base policy.
#include <gtest/gtest.h>

#include "config/scenario_config.h"
#include "policy/base_policy.h"
#include "policy/core_policies.h"
#include "policy/greedy.h"
#include "policy/rollout.h"
#include "run/model_world.h"
#include "run/run_episode.h"
#include "test_support.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

Scenario default_scenario() {
  return build_scenario(load_scenario_config(testing::source_dir() + "/configs/default.toml"));
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Registry, ChecksParametersAgainstTheirDeclaration) {
  const PolicyRegistry& r = core_policies();
  EXPECT_NO_THROW(r.check_param("rollout", "base", "auction", "--param"));
  EXPECT_NO_THROW(r.check_param("rollout", "futures", "certainty-equivalent", "--param"));
  EXPECT_NO_THROW(r.check_param("rollout", "samples", "250", "--param"));
  std::string e = error_of([&] { r.check_param("rollout", "base", "tss", "--param"); });
  EXPECT_NE(e.find("cannot serve as a base policy"), std::string::npos) << e;
  EXPECT_NE(e.find("greedy, auction"), std::string::npos) << e;  // what would do
  e = error_of([&] { r.check_param("rollout", "base", "telepathy", "--param"); });
  EXPECT_NE(e.find("not a registered policy"), std::string::npos) << e;
  e = error_of([&] { r.check_param("rollout", "futures", "psychic", "--param"); });
  EXPECT_NE(e.find("one of auto, stochastic, certainty-equivalent"), std::string::npos) << e;
  e = error_of([&] { r.check_param("rollout", "samples", "0", "--param"); });
  EXPECT_NE(e.find("a number in [1, 10000000]"), std::string::npos) << e;
  e = error_of([&] { r.check_param("rollout", "samples", "many", "--param"); });
  EXPECT_NE(e.find("got 'many'"), std::string::npos) << e;
  // A number that also takes a word: deviate_z = auto.
  EXPECT_NO_THROW(r.check_param("rollout", "deviate_z", "auto", "--param"));
  EXPECT_NO_THROW(r.check_param("rollout", "deviate_z", "2.5", "--param"));
  e = error_of([&] { r.check_param("rollout", "deviate_z", "often", "--param"); });
  EXPECT_NE(e.find("expected a number in [0, 100] or auto, got 'often'"), std::string::npos) << e;
  e = error_of([&] { r.check_param("rollout", "deviate_z", "-1", "--param"); });
  EXPECT_NE(e.find("or auto"), std::string::npos) << e;
  e = error_of([&] { r.check_param("rollout", "depth", "3", "--param"); });
  EXPECT_NE(e.find("known: samples, lookahead, lookahead_s, threads, terminal, greedy_samples, deviate_z, stops, base, futures"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("--param: ", 0), 0u) << e;
}

TEST(Registry, ConfigAndCommandLineTakeTextParameters) {
  ScenarioConfig c = load_scenario_config(testing::source_dir() + "/configs/default.toml");
  apply_param_override(c, "rollout.base=auction");
  EXPECT_EQ(c.params.text("rollout.base"), "auction");
  EXPECT_THROW(apply_param_override(c, "rollout.base=oracle"), InputError);
  const std::string dir = testing::temp_dir("registry_config");
  const std::string net = "net = \"" + testing::source_dir() + "/nets/downtown.net.xml\"\n";
  testing::write_file(dir + "/ok.toml", "[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n"
                      "[policies.rollout]\nbase = \"auction\"\nsamples = 300\ndeviate_z = \"auto\"\n"
                      "[policies.rollout-ce]\ndeviate_z = 1.5\n");
  const ScenarioConfig ok = load_scenario_config(dir + "/ok.toml");
  EXPECT_EQ(ok.params.text("rollout.base"), "auction");
  EXPECT_EQ(ok.params.number("rollout.samples"), 300);
  EXPECT_EQ(ok.params.text("rollout.deviate_z"), "auto");  // a number's word, as text
  EXPECT_EQ(ok.params.number("rollout-ce.deviate_z"), 1.5);
  testing::write_file(dir + "/word.toml", "[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n"
                      "[policies.rollout]\ndeviate_z = \"often\"\n");
  const std::string w = error_of([&] { load_scenario_config(dir + "/word.toml"); });
  EXPECT_NE(w.find("word.toml:6"), std::string::npos) << w;
  EXPECT_NE(w.find("or auto"), std::string::npos) << w;
  testing::write_file(dir + "/bad.toml", "[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n"
                      "[policies.rollout]\nbase = \"tss\"\n");
  const std::string e = error_of([&] { load_scenario_config(dir + "/bad.toml"); });
  EXPECT_NE(e.find("bad.toml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot serve as a base policy"), std::string::npos) << e;
}

TEST(Registry, MakeFillsDeclaredDefaultsAndChecksGivenValues) {
  PolicyRegistry r;
  register_core_policies(r);
  PolicyParams seen;
  r.add({"probe", "records its parameters", {PolicyParamInfo::number("alpha", 0.25, 0, 1, "a weight"),
                                             PolicyParamInfo::text("model", "models/x", "a folder")},
         false, ""},
        [&seen](const PolicyEnv& env) {
          seen = env.params;
          return std::make_unique<GreedyPolicy>(*env.model);
        });
  const Scenario s = default_scenario();
  ModelWorld world(s);
  PolicyEnv env = policy_env(s, world, s.demand("low"), 1);
  r.make("probe", env);
  EXPECT_EQ(seen.number("probe.alpha"), 0.25);
  EXPECT_EQ(seen.text("probe.model"), "models/x");
  env.params.set("probe.alpha", 2.0);
  EXPECT_THROW(r.make("probe", env), InputError);
  EXPECT_THROW(r.add({"probe", "again", {}, false, ""}, nullptr), std::logic_error);
  EXPECT_NE(r.help().find("probe.alpha (a number in [0, 1], default 0.25): a weight"), std::string::npos) << r.help();
}

TEST(Registry, OnlyDeterministicClonablePoliciesAreBasePolicies) {
  const Scenario s = default_scenario();
  ModelWorld world(s);
  const PolicyEnv env = policy_env(s, world, s.demand("low"), 1);
  for (const PolicyInfo& p : core_policies().policies()) {
    auto make_base = [&] { BasePolicy(core_policies().make(p.name, env), p.name); };
    if (p.base_capable) EXPECT_NO_THROW(make_base()) << p.name;
    else EXPECT_THROW(make_base(), InputError) << p.name;
  }
}

TEST(Registry, RolloutCeIsRolloutWithAuctionBaseAndCertaintyEquivalentFutures) {
  const Scenario s = default_scenario();
  ModelWorld world(s);
  PolicyEnv env = policy_env(s, world, s.demand("high"), 1);
  env.params.set("rollout.base", "auction");
  env.params.set("rollout.futures", "certainty-equivalent");
  env.params.set("rollout.samples", 2000);
  const auto preset = core_policies().make("rollout-ce", env);
  const auto spelled = core_policies().make("rollout", env);
  const EpisodeDraw draw = draw_episode(s, s.demand("high"), 9);
  State x = initial_state(draw.taxi_nodes);
  Rng a(4), b(4);
  Controls ua, ub, greedy(s.taxis);
  for (int k = 0; k < 20; ++k) {
    preset->decide(x, a, ua);
    spelled->decide(x, b, ub);
    ASSERT_EQ(ua, ub) << "epoch " << k;
    s.model->step(x, ua, draw.arrivals[k]);
  }
}

// Greedy through the default batch path, asking for large batches and counting them.
class BatchedGreedy : public Policy {
 public:
  explicit BatchedGreedy(const PlanningModel& m, int* largest) : greedy_(m), largest_(largest) {}
  void decide(const State& s, Rng& rng, Controls& out) override { greedy_.decide(s, rng, out); }
  std::unique_ptr<Policy> clone() const override { return std::make_unique<BatchedGreedy>(*this); }
  void decide_batch(const State* const* states, int n, Rng& rng, Control* out) override {
    *largest_ = std::max(*largest_, n);
    Policy::decide_batch(states, n, rng, out);  // one by one through decide()
  }
  int preferred_batch() const override { return 64; }

 private:
  GreedyPolicy greedy_;
  int* largest_;
};

TEST(Rollout, LockStepBatchesGiveExactlyTheSameQFactors) {
  const Scenario s = default_scenario();
  ModelWorld world(s);
  const PolicyEnv env = policy_env(s, world, s.demand("high"), 1);
  RolloutOptions o;
  o.samples = 500;
  int largest = 0;
  RolloutPolicy plain(env, o, BasePolicy(std::make_unique<GreedyPolicy>(*s.model), "greedy"));
  RolloutPolicy batched(env, o, BasePolicy(std::make_unique<BatchedGreedy>(*s.model, &largest), "batched"));
  const EpisodeDraw draw = draw_episode(s, s.demand("high"), 3);
  State x = initial_state(draw.taxi_nodes);
  Rng a(8), b(8);
  Controls ua, ub;
  for (int k = 0; k < 15; ++k) {
    plain.decide(x, a, ua);
    batched.decide(x, b, ub);
    ASSERT_EQ(ua, ub) << "epoch " << k;
    ASSERT_EQ(plain.last_q(), batched.last_q()) << "epoch " << k;
    s.model->step(x, ua, draw.arrivals[k]);
  }
  // The batched base decides a whole level of the futures' tree at once, and the tree's
  // shared prefixes spare steps (one sample's trajectory each in the plain lookahead).
  EXPECT_GT(largest, 64);
  EXPECT_LE(largest, o.samples);
  EXPECT_LT(batched.stats().steps, plain.stats().steps);
}

struct Recorder : EpisodeObserver {
  std::vector<int> decision_times;
  std::vector<int32_t> ids;
  int epochs = 0;
  void on_decision(const State& s, const Controls& u, double ms) override {
    decision_times.push_back(s.time);
    EXPECT_EQ(u.size(), s.agents.size());
    EXPECT_GE(ms, 0);
  }
  void on_arrivals(int epoch, const std::vector<Request>& entered) override {
    EXPECT_EQ(epoch, epochs++);
    for (const Request& r : entered) {
      EXPECT_EQ(r.arrival, epoch);
      ids.push_back(r.id);
    }
  }
};

TEST(Episode, ObserversSeeEveryDecisionAndEveryArrival) {
  const Scenario s = default_scenario();
  ModelWorld world(s);
  const DemandModel& d = s.demand("high");
  const auto policy = core_policies().make("greedy", policy_env(s, world, d, 1));
  const EpisodeDraw draw = draw_episode(s, d, 21);
  Recorder rec;
  EpisodeOptions options;
  options.seed = 21;
  options.observers = {&rec};
  const EpisodeResult r = run_episode(world, *policy, draw, options);
  ASSERT_EQ(static_cast<int>(rec.decision_times.size()), s.horizon);
  for (int k = 0; k < s.horizon; ++k) EXPECT_EQ(rec.decision_times[k], k);
  EXPECT_EQ(static_cast<int>(rec.ids.size()), r.requests);
  for (size_t i = 0; i < rec.ids.size(); ++i) EXPECT_EQ(rec.ids[i], static_cast<int32_t>(i));
  // The loop is the same one the helpers use: same seed, same result.
  EXPECT_EQ(testing::model_episode(s, d, "greedy", 21).waits_min, r.waits_min);
}

TEST(Episode, ModelWorldRefusesADelegatedDispatcher) {
  const Scenario s = default_scenario();
  ModelWorld world(s);
  const std::string e = error_of([&] { world.delegate_dispatch("greedyClosest"); });
  EXPECT_NE(e.find("needs world sumo"), std::string::npos) << e;
}

}  // namespace
}  // namespace fleetplay
