#include "policy/core_policies.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "policy/auction.h"
#include "policy/cover_targets.h"
#include "policy/greedy.h"
#include "policy/oracle.h"
#include "policy/rollout.h"
#include "policy/tss.h"
#include "demand/demand_model.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

// Rollout's parameters; `rollout-ce` is the same policy with other defaults.
std::vector<PolicyParamInfo> rollout_params(double samples, const std::string& base, const std::string& futures) {
  std::vector<PolicyParamInfo> p = lookahead_params(samples, 10);
  p.push_back(PolicyParamInfo::base_policy("base", base, "the base policy of the lookahead and of the agents not yet decided"));
  p.push_back(PolicyParamInfo::choice("futures", futures, {"auto", "stochastic", "certainty-equivalent"},
                                      "sampled futures: independent demand draws, or certainty-equivalent (Sec. IV-H), "
                                      "auto: certainty-equivalent when the lookahead covers 10 minutes or more, else "
                                      "stochastic"));
  return p;
}

PolicyRegistry::Factory rollout_factory(const std::string& name) {
  return [name](const PolicyEnv& env) -> std::unique_ptr<Policy> {
    const std::string& base = env.params.text(name + ".base");
    return make_rollout(env, name, BasePolicy(env.registry->make(base, env), base));
  };
}

}  // namespace

std::unique_ptr<Policy> make_rollout(const PolicyEnv& env, const std::string& name, const BasePolicy& base,
                                     double auto_z_long) {
  const RolloutOptions o = rollout_options(env, name, auto_z_long);
  if (o.second_samples == 0) return std::make_unique<RolloutPolicy>(env, o, base);
  const BasePolicy greedy(std::make_unique<GreedyPolicy>(*env.model), "greedy");
  return std::make_unique<RolloutPolicy>(env, o, base, &greedy);
}

std::vector<PolicyParamInfo> lookahead_params(double samples, double lookahead, double auto_z_long) {
  char long_z[16];
  std::snprintf(long_z, sizeof long_z, "%g", auto_z_long);
  return {PolicyParamInfo::number("samples", samples, 1, 1e7, "Monte-Carlo trajectories per candidate control"),
          PolicyParamInfo::number("lookahead", lookahead, 0, 1000, "base-policy steps t before truncation"),
          PolicyParamInfo::number("lookahead_s", kMinLookaheadSeconds, 0, 1e6,
                                  "at least this many seconds ahead: t = max(lookahead, lookahead_s / epoch) "
                                  "(SUMO's 8-s epochs: 30 steps; 0: lookahead alone)"),
          PolicyParamInfo::number("threads", 0, 0, 256, "threads per decision (0 = the evaluation's share of the cores)"),
          PolicyParamInfo::choice("terminal", "auto", {"auto", "count", "nearest", "queue", "soonest"},
                                  "cost at truncation: count (the paper's |r|), nearest (each request also waits for its "
                                  "nearest taxi to reach it), queue (oldest first, each by the taxi free to reach it "
                                  "first, which is then busy with its trip), soonest (as queue, but each time the request and taxi "
                                  "that can meet soonest, whatever the request's age), auto: queue when the lookahead covers "
                                  "under 10 minutes, else count"),
          PolicyParamInfo::number("greedy_samples", 0, 0, 1e7,
                                  "also score each candidate over greedy with this many trajectories (the first of the "
                                  "same futures) and rank it by the lower of the two bases' mean Q-factors: rollout "
                                  "with two base heuristics (0: the base alone)"),
          PolicyParamInfo::number_or("deviate_z", "auto", "auto", 0, 100,
                                     "leave the base policy's control only for a candidate whose mean Q-factor is "
                                     "lower by more than this many standard errors of the paired difference over the "
                                     "same futures (0: the plain argmin), auto: 2 when the lookahead covers under 10 "
                                     "minutes (SUMO's 8-s epochs, where most candidates' true differences are within "
                                     "the noise), else " + std::string(long_z)),
          PolicyParamInfo::choice("stops", "auto", {"auto", "any", "base"},
                                  "which free taxis rollout may stop: any (every control, the paper's), base (only "
                                  "those the base policy stops; one it sends on may be sent elsewhere), auto: base "
                                  "when the lookahead covers under 10 minutes (SUMO's 8-s epochs, where a stop costs "
                                  "a parking manoeuvre and a merge into traffic that the plan does not charge), else "
                                  "any")};
}

const char* terminal_cost_name(TerminalCost c) {
  switch (c) {
    case TerminalCost::kCount: return "count";
    case TerminalCost::kNearest: return "nearest";
    case TerminalCost::kQueue: return "queue";
    case TerminalCost::kSoonest: return "soonest";
  }
  return "?";
}

RolloutOptions rollout_options(const PolicyEnv& env, const std::string& name, double auto_z_long) {
  RolloutOptions o;
  o.samples = env.params.integer(name + ".samples");
  o.lookahead = env.params.integer(name + ".lookahead");
  // Short epochs (world sumo) keep the lookahead's reach in time: 10 steps of 8 s saw too
  // little of the future to beat greedy (BENCHMARKS.md, "Rollout with short epochs").
  if (env.params.has(name + ".lookahead_s") && env.epoch_s > 0)
    o.lookahead = std::max(o.lookahead, static_cast<int>(std::ceil(env.params.number(name + ".lookahead_s") / env.epoch_s - 1e-9)));
  const int threads = env.params.integer(name + ".threads");
  o.threads = threads > 0 ? threads : env.threads;
  o.second_samples = env.params.has(name + ".greedy_samples") ? env.params.integer(name + ".greedy_samples") : 0;
  const bool short_lookahead = (o.lookahead + 1) * env.epoch_s < kTerminalCountSeconds;
  // auto: the gate over SUMO's short epochs, where the plain argmin redirected idle taxis by
  // Q-factor differences within the noise (BENCHMARKS.md, "A significance gate for rollout").
  // A policy that does not declare the key (a hand-made env) decides by the plain argmin.
  const std::string z_key = name + ".deviate_z";
  if (env.params.has(z_key))
    o.deviate_z = env.params.text(z_key) == "auto" ? (short_lookahead ? kAutoDeviateZ : auto_z_long)
                                                   : env.params.number(z_key);
  // auto: certainty equivalence where the paper used it (t = 10 one-minute epochs). A shorter
  // lookahead holds a few requests (SF large, high demand, 8-s epochs: 5 in 4 minutes), and
  // certainty equivalence puts those few at the same junctions in every sample and every
  // decision of the hour, so rollout steered idle taxis towards them (BENCHMARKS.md,
  // "Certainty-equivalent futures in a short lookahead").
  const std::string futures = env.params.has(name + ".futures") ? env.params.text(name + ".futures") : "stochastic";
  o.certainty_equivalent = futures == "certainty-equivalent" || (futures == "auto" && !short_lookahead);
  const std::string terminal = env.params.has(name + ".terminal") ? env.params.text(name + ".terminal") : "count";
  // auto: the paper's |r| where its lookahead reaches (t = 10 one-minute epochs), else a cost
  // that sees the requests beyond it (RolloutOptions::terminal).
  o.terminal = terminal == "auto" && short_lookahead ? TerminalCost::kQueue : TerminalCost::kCount;
  for (TerminalCost c : {TerminalCost::kNearest, TerminalCost::kQueue, TerminalCost::kSoonest})
    if (terminal == terminal_cost_name(c)) o.terminal = c;
  // Online play's: how many lookahead steps the GNN decides before greedy (all: every one).
  const std::string gnn_steps = name + ".gnn_steps";
  if (env.params.has(gnn_steps) && env.params.text(gnn_steps) != "all") o.base_steps = env.params.integer(gnn_steps);
  const std::string stops = env.params.has(name + ".stops") ? env.params.text(name + ".stops") : "any";
  o.stop_any = stops == "any" || (stops == "auto" && !short_lookahead);
  return o;
}

void register_core_policies(PolicyRegistry& r) {
  r.add({"greedy", "each free taxi heads for its nearest request, no coordination (the paper's base policy)", {}, true, ""},
        [](const PolicyEnv& env) { return std::make_unique<GreedyPolicy>(*env.model); });
  r.add({"rollout", "one-agent-at-a-time rollout, Monte-Carlo lookahead over a base policy (Sec. III-A)",
         rollout_params(5000, "greedy", "stochastic"), false, ""},
        rollout_factory("rollout"));
  r.add({"rollout-ce",
         "rollout preset for large maps: auction base, certainty-equivalent futures where the lookahead covers 10 "
         "minutes (Sec. IV-H), stochastic ones over SUMO's short epochs",
         rollout_params(2000, "auction", "auto"), false, ""},
        rollout_factory("rollout-ce"));
  r.add({"auction", "instantaneous assignment of free taxis to requests by Bertsekas' auction (Sec. IV-F)", {}, true, ""},
        [](const PolicyEnv& env) { return std::make_unique<AuctionPolicy>(env.model->graph()); });
  r.add({"auction-cover",
         "the auction, and the taxis it leaves without a request head for the greedy k-median spots of the pickup "
         "distribution (the first f spots for f such taxis, each spot in turn taking the nearest of them) instead of "
         "staying",
         {}, true, ""},
        [](const PolicyEnv& env) -> std::unique_ptr<Policy> {
          if (!env.demand) throw InputError("auction-cover needs a demand model to place the idle taxis by");
          const StreetGraph& g = env.model->graph();
          // One spot per taxi of the fleet (64 when the fleet size is not known when it is built).
          return std::make_unique<AuctionPolicy>(g, cover_targets(g, env.demand->pickup, env.agents > 0 ? env.agents : 64));
        });
  r.add({"tss", "two-step stochastic assignment over sampled next-epoch requests (Lowalekar et al. 2018)",
         {PolicyParamInfo::number("samples", 1000, 0, 1e6, "sampled next-epoch request sets"),
          PolicyParamInfo::number("time_limit_s", 30, 0.01, 1e6,
                                  "CBC's time per decision; without a solution by then greedy decides (counted)")},
         false, ""},
        [](const PolicyEnv& env) {
          return std::make_unique<TssPolicy>(env, env.params.integer("tss.samples"), env.params.number("tss.time_limit_s"));
        });
  r.add({"oracle", "the minimum total wait knowing every future request (MILP, a lower bound)",
         {PolicyParamInfo::number("time_limit_s", 120, 0.1, 1e6,
                                  "CBC time limit per episode; past it the gap is reported")},
         false, ""},
        [](const PolicyEnv& env) {
          return std::make_unique<OraclePolicy>(env, env.params.number("oracle.time_limit_s"));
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
