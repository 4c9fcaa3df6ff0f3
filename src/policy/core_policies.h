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
std::vector<PolicyParamInfo> lookahead_params(double samples, double lookahead);
// Their values for policy `name` (threads 0: env.threads); certainty-equivalent futures when
// `name` declares "futures" and it says so (or "auto" and the lookahead covers 10 minutes).
RolloutOptions rollout_options(const PolicyEnv& env, const std::string& name);
// The rollout-type policy `name` over `base`, with greedy as a second base policy when its
// greedy_samples say so.
std::unique_ptr<Policy> make_rollout(const PolicyEnv& env, const std::string& name, const BasePolicy& base);
// A lookahead covering at least this many seconds keeps the paper's truncation cost under
// `terminal = auto` (t = 10 one-minute epochs: 660 s).
constexpr double kTerminalCountSeconds = 600;
// The lookahead covers at least this long by default (`lookahead_s`): the paper's t = 10
// one-minute epochs are unchanged, SUMO's 8-s epochs get 30 steps.
constexpr double kMinLookaheadSeconds = 240;
// `deviate_z = auto` under a lookahead shorter than kTerminalCountSeconds: rollout leaves the
// base policy's control for a candidate better by more than two standard errors.
constexpr double kAutoDeviateZ = 2;

void register_core_policies(PolicyRegistry& registry);
const PolicyRegistry& core_policies();

}  // namespace fleetplay
