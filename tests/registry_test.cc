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
  return build_scenario(testing::load_config(testing::source_dir() + "/configs/default.toml"));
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
  EXPECT_NE(e.find("one of stochastic, certainty-equivalent"), std::string::npos) << e;
  e = error_of([&] { r.check_param("rollout", "samples", "0", "--param"); });
  EXPECT_NE(e.find("a number in [1, 10000000]"), std::string::npos) << e;
  e = error_of([&] { r.check_param("rollout", "samples", "many", "--param"); });
  EXPECT_NE(e.find("got 'many'"), std::string::npos) << e;
  EXPECT_NO_THROW(r.check_param("rollout", "deviate_z", "2.5", "--param"));
  e = error_of([&] { r.check_param("rollout", "deviate_z", "often", "--param"); });
  EXPECT_NE(e.find("expected a number in [0, 100], got 'often'"), std::string::npos) << e;
  e = error_of([&] { r.check_param("rollout", "deviate_z", "-1", "--param"); });
  EXPECT_NE(e.find("got '-1'"), std::string::npos) << e;
  e = error_of([&] { r.check_param("rollout", "depth", "3", "--param"); });
  EXPECT_NE(e.find("known: samples, lookahead, lookahead_s, threads, terminal, deviate_z, stops, boardings, agents, base, futures"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("--param: ", 0), 0u) << e;
}

TEST(Registry, ConfigAndCommandLineTakeTextParameters) {
  ScenarioConfig c = testing::load_config(testing::source_dir() + "/configs/default.toml");
  apply_param_override(c, "rollout.base=auction", core_policies());
  EXPECT_EQ(c.params.text("rollout.base"), "auction");
  EXPECT_THROW(apply_param_override(c, "rollout.base=oracle", core_policies()), InputError);
  const std::string dir = testing::temp_dir("registry_config");
  const std::string net = "net = \"" + testing::source_dir() + "/nets/downtown.net.xml\"\n";
  testing::write_file(dir + "/ok.toml", "[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n"
                      "[policies.rollout]\nbase = \"auction\"\nsamples = 300\nterminal = \"queue\"\n"
                      "[policies.rollout-ce]\ndeviate_z = 1.5\n");
  const ScenarioConfig ok = testing::load_config(dir + "/ok.toml");
  EXPECT_EQ(ok.params.text("rollout.base"), "auction");
  EXPECT_EQ(ok.params.number("rollout.samples"), 300);
  EXPECT_EQ(ok.params.text("rollout.terminal"), "queue");
  EXPECT_EQ(ok.params.number("rollout-ce.deviate_z"), 1.5);
  testing::write_file(dir + "/word.toml", "[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n"
                      "[policies.rollout]\ndeviate_z = \"often\"\n");
  const std::string w = error_of([&] { testing::load_config(dir + "/word.toml"); });
  EXPECT_NE(w.find("word.toml:6"), std::string::npos) << w;
  EXPECT_NE(w.find("expected a number"), std::string::npos) << w;
  testing::write_file(dir + "/bad.toml", "[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n"
                      "[policies.rollout]\nbase = \"tss\"\n");
  const std::string e = error_of([&] { testing::load_config(dir + "/bad.toml"); });
  EXPECT_NE(e.find("bad.toml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot serve as a base policy"), std::string::npos) << e;
}

TEST(Registry, MakeFillsDeclaredDefaultsAndChecksGivenValues) {
  PolicyRegistry r;
  register_core_policies(r);
  PolicyParams seen;
  r.add({"probe", "records its parameters", {PolicyParamInfo::number("alpha", 0.25, 0, 1, "a weight"),
                                             PolicyParamInfo::text("model", "models/x", "a folder")},
         false},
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
  EXPECT_THROW(r.add({"probe", "again", {}, false}, nullptr), std::logic_error);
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
  o.lookahead_s = 0;  // t steps, whatever the epoch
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

// A world that dispatches its own taxis shows the controller none: no decision is asked.
class SelfDispatchingWorld : public ModelWorld {
 public:
  using ModelWorld::ModelWorld;
  const State& observe() override {
    shown_ = State();
    shown_.time = ModelWorld::observe().time;
    return shown_;
  }
  void apply(const Controls& controls) override { ADD_FAILURE() << "controls for a world that dispatches itself"; }

 private:
  State shown_;
};

class NeverAsked : public Policy {
 public:
  void decide(const State&, Rng&, Controls&) override { ADD_FAILURE() << "asked to decide"; }
};

TEST(Episode, AWorldThatShowsNoTaxiAsksNoDecision) {
  const Scenario s = default_scenario();
  SelfDispatchingWorld world(s);
  NeverAsked policy;
  EpisodeOptions options;
  const EpisodeResult r = run_episode(world, policy, draw_episode(s, s.demand("high"), 4), options);
  EXPECT_EQ(r.decision_ms_max, 0);
  EXPECT_GT(r.requests, 0);
}

// A world's own dispatchers are named like policies, in that world only.
TEST(Worlds, ADispatcherOfAnotherWorldIsRefusedByName) {
  WorldRegistry worlds;
  register_model_world(worlds);
  WorldInfo sim;
  sim.name = "sim";
  sim.dispatchers.push_back({"sim:closest", "closest", "the simulator's own"});
  worlds.add(sim);
  EXPECT_NO_THROW(check_controllers({"greedy", "sim:closest"}, core_policies(), worlds, *worlds.find("sim")));
  std::string e = error_of([&] { check_controllers({"sim:closest"}, core_policies(), worlds, worlds.get("model")); });
  EXPECT_NE(e.find("a dispatcher of world sim, not of world model"), std::string::npos) << e;
  e = error_of([&] { check_controllers({"telepathy"}, core_policies(), worlds, *worlds.find("sim")); });
  EXPECT_NE(e.find("unknown policy 'telepathy'"), std::string::npos) << e;
  EXPECT_NE(e.find("sim:closest"), std::string::npos) << e;
  e = error_of([&] { worlds.get("moon"); });
  EXPECT_NE(e.find("known: model, sim"), std::string::npos) << e;
  EXPECT_THROW(worlds.add(sim), std::logic_error);
}

// One declaration per option: the registry's list and the struct a factory reads agree,
// hidden options are accepted but not in --help, and a number may stand for a word.
struct Probe {
  int count = 3;
  double weight = 0.5;
  bool fast = true;
  int steps = -1;
  std::string path = "here";
};

TEST(OptionTable, DeclaresOnceForTheRegistryAndTheStruct) {
  OptionTable<Probe> t{Probe{}};
  t.integer("count", &Probe::count, 1, 10, "how many");
  t.number("weight", &Probe::weight, 0, 1, "how much").hidden();
  t.choice("fast", &Probe::fast, {{"yes", true}, {"no", false}}, "how quick");
  t.integer_or("steps", &Probe::steps, "all", -1, 0, 100, "how far");
  t.text("path", &Probe::path, "where");
  EXPECT_THROW(t.text("path", &Probe::path, "again"), std::logic_error);
  const std::vector<PolicyParamInfo> p = t.params();
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0].default_value, "3");
  EXPECT_EQ(p[1].default_value, "0.5");
  EXPECT_TRUE(p[1].hidden);
  EXPECT_EQ(p[2].default_value, "yes");
  EXPECT_EQ(p[3].default_value, "all");
  const Probe d = t.read(PolicyParams(), "probe");  // nothing set: the defaults
  EXPECT_EQ(d.count, 3);
  EXPECT_EQ(d.steps, -1);
  PolicyParams set;
  set.set("probe.count", 7.0);
  set.set("probe.fast", "no");
  set.set("probe.steps", 12.0);
  set.set("probe.path", "there");
  const Probe o = t.read(set, "probe");
  EXPECT_EQ(o.count, 7);
  EXPECT_FALSE(o.fast);
  EXPECT_EQ(o.steps, 12);
  EXPECT_EQ(o.path, "there");
  PolicyRegistry r;
  r.add({"probe", "a probe", p, false}, nullptr);
  EXPECT_NO_THROW(r.check_param("probe", "steps", "all", "--param"));
  EXPECT_NO_THROW(r.check_param("probe", "weight", "0.25", "--param"));
  EXPECT_EQ(r.help().find("probe.weight"), std::string::npos) << r.help();
  EXPECT_NE(r.help().find("probe.steps (a number in [0, 100] or all, default all): how far"), std::string::npos) << r.help();
}

// Every core policy's declared defaults read back as the preset its table was made with.
TEST(OptionTable, RolloutPresetsReadBackFromTheirDeclarations) {
  const PolicyParams rollout = core_policies().with_defaults("rollout", PolicyParams());
  const RolloutOptions o = rollout_table().read(rollout, "rollout");
  const RolloutOptions preset;
  EXPECT_EQ(o.samples, preset.samples);
  EXPECT_EQ(o.lookahead_s, preset.lookahead_s);
  EXPECT_EQ(o.base, "greedy");
  const RolloutOptions ce = rollout_ce_table().read(core_policies().with_defaults("rollout-ce", PolicyParams()), "rollout-ce");
  EXPECT_EQ(ce.samples, 2000);
  EXPECT_EQ(ce.base, "auction");
  EXPECT_EQ(ce.futures, Futures::kCertaintyEquivalent);
}

}  // namespace
}  // namespace fleetplay
