#pragma once
// Training data for the GNN (Sec. III-A2, Fig. 2): random states labelled by the
// one-agent-at-a-time rollout. One record per state holds the state x, the base controls
// mu(x) and the rollout's controls u~; the sample of free agent l is
//   F(x, l) = (x, u~^1..u~^(l-1), mu^(l+1)..mu^m), label u~^l.
//
// File format (text, one record per line, appended as states are labelled):
//   fleetplay-training-data 1
//   map NAME HASH nodes N agents M
//   feature_layout 1
//   demand NAME epoch_s S horizon H
//   labeller TEXT                       (the rollout's settings; online play's names its
//                                        model by GnnModelInfo::weights_hash)
//   seed S
//   then per state:  INDEX TIME | agents | requests | base | chosen
//     agents   node:transit:tau:dropoff, one per agent, space separated
//     requests pickup:dropoff:arrival, oldest first
//     controls s (stay), mN (move to node N), p (board the oldest request here)
// State INDEX depends only on (seed, INDEX): an interrupted run resumes at the first
// missing index and gives the same file as an uninterrupted one.
#include <cstdint>
#include <string>
#include <vector>

#include "model/state.h"
#include "util/rng.h"

namespace fleetplay {

class StreetGraph;
struct DemandModel;

struct LabelledState {
  int64_t index = 0;
  State state;
  Controls base, chosen;
};

struct TrainingDataHeader {
  std::string map_name, map_hash;
  int nodes = 0, agents = 0, feature_layout = 0;
  std::string demand_name;
  double epoch_s = 60;
  int horizon = 60;
  std::string labeller;
  uint64_t seed = 0;
};

// The header of data for this graph, fleet size and demand.
TrainingDataHeader training_data_header(const StreetGraph& graph, int agents, const DemandModel& demand, int horizon,
                                        const std::string& labeller, uint64_t seed);

std::string format_header(const TrainingDataHeader& h);
std::string format_record(const LabelledState& s);

struct TrainingData {
  TrainingDataHeader header;
  std::vector<LabelledState> states;
  int64_t valid_bytes = 0;  // length of the file up to its last complete record
};

// Reads a data file. A last line without its newline (an interrupted write) is not a
// record and is left out. Throws InputError with file and line for anything else.
TrainingData read_training_data(const std::string& path);
// Throws InputError naming the file and what differs when `h` was written for another map
// (by hash), fleet size or feature layout; `strict` also compares demand, horizon,
// labeller and seed (resuming must continue the same job).
void check_training_header(const TrainingDataHeader& h, const TrainingDataHeader& expected, const std::string& path,
                           bool strict);

// A random state of the kind the GNN must decide (the paper's "random states"): time
// uniform in [0, horizon); taxis at uniform random junctions, a quarter of them carrying a
// passenger (dropoff drawn from p_delta, tau its remaining trip), some empty ones still on a
// street that takes several epochs; outstanding requests of the last 1..W epochs drawn
// from the demand model (p_eta per epoch, p_rho, p_delta), W = max(10, round(1.5 / E[eta])).
State random_training_state(const StreetGraph& graph, const DemandModel& demand, int agents, int horizon, Rng& rng);

}  // namespace fleetplay
