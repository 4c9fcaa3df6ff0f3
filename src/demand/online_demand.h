#pragma once
// The demand a scenario that brings no demand file plans with: learnt while it runs, from the
// requests seen so far, with the paper's smoothing (Sec. IV-B) so every node and count keeps
// some probability: p_rho and p_delta from the pickups and dropoffs seen per node, p_eta from
// the number of requests in each epoch elapsed (counts above B clipped to B). Before the
// first epoch has elapsed it expects no request (the lookahead then plans as its base does).
#include <utility>
#include <vector>

#include "demand/demand_model.h"

namespace fleetplay {

class OnlineDemand {
 public:
  // Over `nodes` junctions, epochs of `epoch_s`, at most `max_per_epoch` requests an epoch.
  OnlineDemand(int nodes, double epoch_s, int max_per_epoch);
  // One more epoch has elapsed, in which requests with these (pickup, dropoff) nodes arrived.
  void observe_epoch(const std::vector<std::pair<int, int>>& entered);
  const DemandModel& model() const { return model_; }
  int epochs() const { return epochs_; }
  int requests() const { return requests_; }

 private:
  DemandModel model_;
  std::vector<double> pickups_, dropoffs_, per_epoch_;
  int epochs_ = 0, requests_ = 0;
};

}  // namespace fleetplay
