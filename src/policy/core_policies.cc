#include "policy/core_policies.h"

#include <climits>

#include "demand/demand_model.h"
#include "policy/auction.h"
#include "policy/cover_targets.h"
#include "policy/greedy.h"
#include "policy/oracle.h"
#include "policy/tss.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

struct TssOptions {
  int samples = 1000;
  double time_limit_s = 30;
};

struct OracleOptions {
  double time_limit_s = 120;
};

struct AuctionOptions {
  bool committed = false;
  double commit_within_s = 0;  // 0: every matched taxi
};

const OptionTable<AuctionOptions>& auction_table() {
  static const OptionTable<AuctionOptions> t = [] {
    OptionTable<AuctionOptions> t{AuctionOptions{}};
    t.choice("dispatch", &AuctionOptions::committed, {{"moves", false}, {"committed", true}},
             "moves (the paper's): a matched taxi moves one junction toward its request a decision and may be "
             "matched anew at the next; committed: it is sent to its request at once and is busy until the "
             "dropoff (in SUMO one route of SUMO's through the traffic, as SUMO's own dispatchers drive)");
    t.number("commit_within_s", &AuctionOptions::commit_within_s, 0, 1e6,
             "with dispatch = committed, only a taxi within this many seconds' drive of its request is sent; a "
             "farther one moves toward it and may be matched anew (0: every matched taxi is sent)");
    return t;
  }();
  return t;
}

// The planned drives are in epochs: commit_within_s counts the whole epochs within it.
void commit_matches(AuctionPolicy& p, const AuctionOptions& o, double epoch_s) {
  p.commit_matches(o.committed, o.commit_within_s > 0 ? static_cast<int32_t>(o.commit_within_s / epoch_s + 1e-9) : INT32_MAX);
}

const OptionTable<TssOptions>& tss_table() {
  static const OptionTable<TssOptions> t = [] {
    OptionTable<TssOptions> t{TssOptions{}};
    t.integer("samples", &TssOptions::samples, 0, 1e6, "sampled next-epoch request sets");
    t.number("time_limit_s", &TssOptions::time_limit_s, 0.01, 1e6,
             "CBC's time per decision; without a solution by then greedy decides (counted)");
    return t;
  }();
  return t;
}

const OptionTable<OracleOptions>& oracle_table() {
  static const OptionTable<OracleOptions> t = [] {
    OptionTable<OracleOptions> t{OracleOptions{}};
    t.number("time_limit_s", &OracleOptions::time_limit_s, 0.1, 1e6,
             "CBC time limit per episode; past it the gap is reported");
    return t;
  }();
  return t;
}

PolicyRegistry::Factory rollout_factory(const std::string& name, const OptionTable<RolloutOptions>& table) {
  return [name, &table](const PolicyEnv& env) -> std::unique_ptr<Policy> {
    const std::string base = table.read(env.params, name).base;
    return make_rollout(env, name, BasePolicy(env.registry->make(base, env), base), table);
  };
}

}  // namespace

const OptionTable<RolloutOptions>& rollout_table() {
  static const OptionTable<RolloutOptions> t = rollout_option_table(RolloutOptions{});
  return t;
}

const OptionTable<RolloutOptions>& rollout_ce_table() {
  static const OptionTable<RolloutOptions> t = [] {
    RolloutOptions preset;
    preset.samples = 2000;
    preset.base = "auction";
    preset.futures = Futures::kCertaintyEquivalent;  // Sec. IV-H
    return rollout_option_table(preset);
  }();
  return t;
}

std::unique_ptr<Policy> make_rollout(const PolicyEnv& env, const std::string& name, const BasePolicy& base,
                                     const OptionTable<RolloutOptions>& table) {
  return std::make_unique<RolloutPolicy>(env, table.read(env.params, name), base);
}

void register_core_policies(PolicyRegistry& r) {
  r.add({"greedy", "each free taxi heads for its nearest request, no coordination (the paper's base policy)", {}, true},
        [](const PolicyEnv& env) { return std::make_unique<GreedyPolicy>(*env.model); });
  r.add({"rollout", "one-agent-at-a-time rollout, Monte-Carlo lookahead over a base policy (Sec. III-A)",
         rollout_table().params(), false},
        rollout_factory("rollout", rollout_table()));
  r.add({"rollout-ce",
         "rollout preset for large maps: auction base, 2000 samples, certainty-equivalent futures (Sec. IV-H; "
         "stochastic in the SUMO worlds)",
         rollout_ce_table().params(), false},
        rollout_factory("rollout-ce", rollout_ce_table()));
  r.add({"auction", "instantaneous assignment of free taxis to requests (Sec. IV-F: the paper's auction; an optimal assignment by shortest augmenting paths)",
         auction_table().params(), true},
        [](const PolicyEnv& env) {
          auto p = std::make_unique<AuctionPolicy>(env.model->graph());
          commit_matches(*p, auction_table().read(env.params, "auction"), env.epoch_s);
          return p;
        });
  r.add({"auction-cover",
         "the auction, and the taxis it leaves without a request head for the greedy k-median spots of the pickup "
         "distribution (the first f spots for f such taxis, each spot in turn taking the nearest of them) instead of "
         "staying",
         auction_table().params(), true},
        [](const PolicyEnv& env) -> std::unique_ptr<Policy> {
          if (!env.demand) throw InputError("auction-cover needs a demand model to place the idle taxis by");
          const StreetGraph& g = env.model->graph();
          // One spot per taxi of the fleet (64 when the fleet size is not known when it is built).
          auto p = std::make_unique<AuctionPolicy>(g, cover_targets(g, env.demand->pickup, env.agents > 0 ? env.agents : 64));
          commit_matches(*p, auction_table().read(env.params, "auction-cover"), env.epoch_s);
          return p;
        });
  r.add({"tss", "two-step stochastic assignment over sampled next-epoch requests (Lowalekar et al. 2018)",
         tss_table().params(), false},
        [](const PolicyEnv& env) {
          const TssOptions o = tss_table().read(env.params, "tss");
          return std::make_unique<TssPolicy>(env, o.samples, o.time_limit_s);
        });
  r.add({"oracle", "the minimum total wait knowing every future request (MILP, a lower bound)", oracle_table().params(),
         false, true},
        [](const PolicyEnv& env) {
          return std::make_unique<OraclePolicy>(env, oracle_table().read(env.params, "oracle").time_limit_s);
        });
}

const PolicyRegistry& core_policies() {
  static const PolicyRegistry registry = [] {
    PolicyRegistry r;
    register_core_policies(r);
    return r;
  }();
  return registry;
}

}  // namespace fleetplay
