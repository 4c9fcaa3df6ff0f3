#include "policy/rollout_options.h"

#include <algorithm>
#include <cmath>

namespace fleetplay {

int RolloutOptions::steps_for(double epoch_s) const {
  if (epoch_s <= 0) return lookahead;
  return std::max(lookahead, static_cast<int>(std::ceil(lookahead_s / epoch_s - 1e-9)));
}

OptionTable<RolloutOptions> lookahead_options(const RolloutOptions& preset) {
  using O = RolloutOptions;
  OptionTable<O> t(preset);
  t.integer("samples", &O::samples, 1, 1e7, "Monte-Carlo trajectories per candidate control");
  t.integer("lookahead", &O::lookahead, 0, 1000, "base-policy steps t before truncation");
  t.number("lookahead_s", &O::lookahead_s, 0, 1e6,
           "at least this many seconds ahead: t = max(lookahead, lookahead_s / epoch) (SUMO's 8-s epochs: 30 "
           "steps; 0: lookahead alone)");
  t.integer("threads", &O::threads, 0, 256, "threads per decision (0: the evaluation's share of the cores)").hidden();
  t.choice("terminal", &O::terminal,
           {{"count", TerminalCost::kCount}, {"queue", TerminalCost::kQueue}, {"nearest", TerminalCost::kNearest}},
           "cost at truncation: count (the paper's |r|), queue (the waiting requests oldest first, each by the taxi "
           "free to reach it first, which is then busy with its trip), nearest (the same queue as a nearest-request "
           "dispatcher serves it: the taxi free first takes its nearest waiting request)");
  t.number("deviate_z", &O::deviate_z, 0, 100,
           "leave the base policy's control only for a candidate whose mean Q-factor is lower by more than this many "
           "standard errors of the paired difference over the same futures (0: the plain argmin)");
  t.choice("stops", &O::stops, {{"any", Stops::kAny}, {"base", Stops::kBase}},
           "which free taxis rollout may stop: any (the paper's), base (only those the base policy stops)");
  t.choice("boardings", &O::boardings, {{"any", Boardings::kAny}, {"base", Boardings::kBase}},
           "which boardings rollout may forgo: any (the paper's), base (none the base policy makes: a taxi it "
           "boards at its junction boards there)");
  t.integer("agents", &O::agents, 0, 1e6,
            "free taxis decided by rollout a decision, those nearest a waiting request by travel time (ties: the "
            "lower index); the others take the base policy's control, which keeps rollout's cost improvement "
            "(0: every free taxi)");
  return t;
}

OptionTable<RolloutOptions> rollout_option_table(const RolloutOptions& preset) {
  using O = RolloutOptions;
  OptionTable<O> t = lookahead_options(preset);
  t.base_policy("base", &O::base, "the base policy of the lookahead and of the agents not yet decided");
  t.choice("futures", &O::futures,
           {{"stochastic", Futures::kStochastic}, {"certainty-equivalent", Futures::kCertaintyEquivalent}},
           "sampled futures: independent demand draws, or certainty-equivalent (Sec. IV-H)");
  return t;
}

const std::map<std::string, std::string>& short_epoch_lookahead_defaults() {
  static const std::map<std::string, std::string> defaults = {
      {"terminal", "queue"}, {"deviate_z", "2"}, {"stops", "base"}, {"futures", "stochastic"}};
  return defaults;
}

const std::map<std::string, std::string>& user_scenario_lookahead_defaults() {
  static const std::map<std::string, std::string> defaults = [] {
    std::map<std::string, std::string> d = short_epoch_lookahead_defaults();
    d["terminal"] = "nearest";
    d["boardings"] = "base";
    return d;
  }();
  return defaults;
}

const char* terminal_cost_name(TerminalCost c) {
  return c == TerminalCost::kQueue ? "queue" : c == TerminalCost::kNearest ? "nearest" : "count";
}

}  // namespace fleetplay
