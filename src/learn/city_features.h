#pragma once
// The input of the size-independent GNN family ("city"): for free agent l at junction s, its
// ego network, the junctions within `hops` street hops of s (streets taken both ways), each
// with features that depend on travel times, counts and the demand model only, never on the
// map's size, the fleet's size, junction ids or the other agents' order:
//    0 the agent's own junction (1/0)
//    1 d(s, v), 2 d(v, s)            travel minutes / 10, at most 6
//    3 log1p(requests waiting at v)  not boarded by another agent's control this epoch
//    4 their mean age                minutes / 10
//    5 other free agents at v        count
//    6 other agents' controls moving to or boarding at v  count (the paper's channel m)
//    7 busy agents becoming free at v, each exp(-minutes until free / 5)
//    8 log1p(pickups per hour at v), 9 log1p(dropoffs per hour at v)   the demand model
//   10, 11 requests near v:  sum over waiting r of exp(-d(v, rho_r) / sigma), sigma 3, 10 min
//   12, 13 free agents near v: sum over other free j of exp(-d(where j goes, v) / sigma)
//   14, 15 demand near v: log1p(sum over u of pickups/h at u * exp(-d(v, u) / sigma))
//   16 the nearest waiting request from v          minutes / 10, at most 6 (also when none)
//   17 the nearest request l reaches no later than every other free agent   same scale
//   18 busy agents becoming free near v: sum exp(-(minutes until free + d(free at, v)) / 10)
//   19 sum over waiting r of (age_r / 10 min) exp(-d(v, rho_r) / 10)
//   20 log1p(waiting requests), 21 log1p(free agents), 22 log1p(requests of 17)   the whole city
// Features 10-19 reach every request and agent of the city through the graph's shortest-path
// table, so a taxi sees demand thirty hops away; message passing over the ego network adds
// the street structure around it. Candidates: stay (the agent's node, local 0) and each
// out-neighbour the agent may take (StreetGraph::may_take), with (is stay, street minutes / 10).
// Not thread-safe (scratch buffers); one per thread.
#include <cstdint>
#include <vector>

#include "model/state.h"

namespace fleetplay {

class StreetGraph;
struct DemandModel;

constexpr int kCityFeatureLayoutVersion = 1;
constexpr int kCityChannels = 23;
constexpr int kCityCandidateChannels = 2;

struct CityInput {
  int nodes = 0;                        // ego junctions; local 0 is the agent's own
  std::vector<int32_t> junction;        // graph index of each local node, breadth-first order
  std::vector<int32_t> level_end;       // [d]: local nodes within d hops (a prefix), d = 0..hops
  std::vector<float> x;                 // nodes x kCityChannels
  std::vector<int32_t> nb_offset, nb;   // neighbours within the ego network (CSR over local nodes)
  std::vector<int32_t> candidate;       // local node of each control: [0] = 0 (stay), then moves
  std::vector<float> candidate_x;       // candidates x kCityCandidateChannels
  bool can_board = false;               // a request waits at s that earlier agents do not board
  int candidates() const { return static_cast<int>(candidate.size()); }
};

class CityFeatures {
 public:
  // epoch_s: the seconds of one of the graph's epochs (distances are in epochs).
  CityFeatures(const StreetGraph& graph, const DemandModel& demand, double epoch_s, int hops);
  int hops() const { return hops_; }
  // context[j] for j != l: the other agents' controls (earlier chosen, later base).
  void compute(const State& x, int l, const Control* context, CityInput& out);

 private:
  float decay(int32_t epochs, int sigma) const {  // exp(-minutes / sigma_min), tabled by epochs
    return epochs < static_cast<int32_t>(decay_[sigma].size()) ? decay_[sigma][epochs] : 0.0f;
  }
  float minutes10(int32_t epochs) const;

  const StreetGraph* g_;
  int hops_;
  double epoch_min_;
  std::vector<float> pickups_h_, dropoffs_h_;  // per junction, per hour
  std::vector<float> log_pickups_h_, log_dropoffs_h_;  // features 8, 9
  std::vector<float> demand_near_[2];          // features 14, 15 (static per map and demand)
  std::vector<float> decay_[3];                // sigma 3, 10, 5 minutes
  std::vector<int32_t> und_offset_, und_;      // streets taken both ways (CSR)
  // Scratch.
  std::vector<int32_t> local_, queue_, waiting_, busy_at_, busy_epochs_, free_at_, free_to_;
  std::vector<uint8_t> claimed_;
  std::vector<int32_t> free_here_, heading_;  // features 5, 6 per local node
};

}  // namespace fleetplay
