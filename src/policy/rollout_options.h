#pragma once
// The options of every rollout-type policy (rollout, rollout-ce, online-play), each declared
// once (OptionTable): a key is the name of its field here.
#include <map>
#include <string>

#include "policy/option_table.h"

namespace fleetplay {

// The futures each candidate is scored on: independent draws of the demand model, or its
// expected arrivals in every sample (certainty equivalence, Sec. IV-H).
enum class Futures { kStochastic, kCertaintyEquivalent };
// The cost charged where the lookahead is truncated (policy/truncation_cost.h).
enum class TerminalCost { kCount, kQueue, kNearest };
// Which free taxis rollout may stop: any (the paper's), or only those the base policy stops.
enum class Stops { kAny, kBase };
// Which boardings rollout may forgo: any (the paper's), or none its base policy makes (a taxi
// its base boards at its junction boards there).
enum class Boardings { kAny, kBase };

struct RolloutOptions {
  int samples = 5000;        // Monte-Carlo trajectories per candidate control
  int lookahead = 10;        // t, base-policy steps after the first
  double lookahead_s = 240;  // ... and at least this many seconds ahead
  int threads = 0;           // per decision; 0: the evaluation's share of the cores
  std::string base = "greedy";
  Futures futures = Futures::kStochastic;
  TerminalCost terminal = TerminalCost::kCount;
  double deviate_z = 0;      // > 0: the significance gate (policy/significance_gate.h)
  Stops stops = Stops::kAny;
  Boardings boardings = Boardings::kAny;
  int gnn_steps = -1;        // online play: steps the GNN decides before greedy; -1: all
  // > 0: at most this many free taxis are decided by rollout, those nearest a waiting request
  // (the others take the base policy's control); 0: every free taxi (the paper's). An
  // operator's fleet has hundreds of free taxis, most of them far from every request, whose
  // candidates all score alike.
  int agents = 0;

  // The lookahead's base-policy steps over epochs of `epoch_s`: t, or more to reach lookahead_s.
  int steps_for(double epoch_s) const;
};

// samples, lookahead, lookahead_s, threads, terminal, deviate_z, stops with `preset`'s
// defaults: the keys of every rollout-type policy.
OptionTable<RolloutOptions> lookahead_options(const RolloutOptions& preset);
// Those, base and futures: rollout's and rollout-ce's.
OptionTable<RolloutOptions> rollout_option_table(const RolloutOptions& preset);

// The lookahead regime of SUMO's 8-s epochs, which the SUMO worlds give as their defaults of
// these keys (the declared defaults are the paper's one-minute regime). Their 30 steps reach
// 240 s ahead where the paper's t = 10 reached 11 minutes:
//  terminal = queue: |r| is blind to a request no taxi reaches within the lookahead, so far
//    requests were left waiting; the queue charges each its time to the taxi free first.
//  deviate_z = 2: most candidates' true differences are within the noise, and the plain argmin
//    redirected idle taxis for nothing (the winner's curse).
//  stops = base: a stop in SUMO is a parking manoeuvre and a merge the plan does not charge.
//  futures = stochastic: certainty equivalence put the few requests of a short lookahead at
//    the same junctions in every sample and decision, and steered idle taxis to them.
// docs/decisions.md has the measurements.
const std::map<std::string, std::string>& short_epoch_lookahead_defaults();
// The same for a SUMO user's own scenario (world sumo-scenario), but
//  terminal = nearest: its persons come as they come, often more than its taxis serve within
//    the lookahead, and the base (greedy, the auction) serves that queue nearest first, not
//    oldest first; charging it oldest first made rollout prefer what the base would not
//    (4taxis_120persons: rollout 2900 min against its base's 2662 with queue, 2621 with
//    nearest; docs/results/sumo-native).
//  boardings = base: half of rollout's deviations there passed over the person at the taxi's
//    own junction for one a street away, each predicted to gain, together losing to the base
//    (2taxis_10persons 60.8 min against greedy's 55.3; 4taxis_120persons 2631 against 2585
//    over 20 seeds); with them kept, rollout-ce over auction-cover waited 4.8% ± 2.9% less in
//    Bologna (6 seeds; docs/decisions.md).
const std::map<std::string, std::string>& user_scenario_lookahead_defaults();

const char* terminal_cost_name(TerminalCost cost);

}  // namespace fleetplay
