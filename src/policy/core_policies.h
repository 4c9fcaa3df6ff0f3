#pragma once
// The planning core's policies: greedy, rollout (and its rollout-ce preset), auction (and
// auction-cover), tss, oracle. Registered by an explicit call; core_policies() is a
// registry holding just them (tests, and tools that need no SUMO and no torch).
#include <memory>
#include <string>
#include <vector>

#include "policy/registry.h"
#include "policy/rollout.h"

namespace fleetplay {

// The lookahead's parameters of every rollout-type policy (rollout, rollout-ce, online-play):
// samples, lookahead, lookahead_s, threads, terminal, greedy_samples, deviate_z.
// `auto_z_long`: deviate_z under `auto` where the lookahead covers 10 minutes or more.
std::vector<PolicyParamInfo> lookahead_params(double samples, double lookahead, double auto_z_long = 0);
// Their values for policy `name` (threads 0: env.threads); certainty-equivalent futures when
// `name` declares "futures" and it says so (or "auto" and the lookahead covers 10 minutes).
RolloutOptions rollout_options(const PolicyEnv& env, const std::string& name, double auto_z_long = 0);
// The `terminal` parameter's value for a truncation cost ("count", "queue", ...).
const char* terminal_cost_name(TerminalCost cost);
// The rollout-type policy `name` over `base`, with greedy as a second base policy when its
// greedy_samples say so.
std::unique_ptr<Policy> make_rollout(const PolicyEnv& env, const std::string& name, const BasePolicy& base,
                                     double auto_z_long = 0);
// A lookahead covering at least this many seconds keeps the paper's truncation cost under
// `terminal = auto` (t = 10 one-minute epochs: 660 s).
constexpr double kTerminalCountSeconds = 600;
// The lookahead covers at least this long by default (`lookahead_s`): the paper's t = 10
// one-minute epochs are unchanged, SUMO's 8-s epochs get 30 steps.
constexpr double kMinLookaheadSeconds = 240;
// `deviate_z = auto` under a lookahead shorter than kTerminalCountSeconds: rollout leaves the
// base policy's control for a candidate better by more than two standard errors.
constexpr double kAutoDeviateZ = 2;
// Online play's `deviate_z = auto` over the paper's lookahead: its 200 samples are noisier
// than rollout's 5000, and its base control (the GNN's) is already rollout's, approximated.
constexpr double kOnlinePlayAutoDeviateZ = 1;

void register_core_policies(PolicyRegistry& registry);
const PolicyRegistry& core_policies();

}  // namespace fleetplay
