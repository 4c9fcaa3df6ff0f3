#pragma once
// Sampling the requests of one epoch from a demand model: eta ~ p_eta, then for each
// request rho ~ p_rho and delta ~ p_delta, independently (Sec. II-B).
#include <vector>

#include "demand/demand_model.h"
#include "model/state.h"
#include "util/rng.h"

namespace fleetplay {

// Appends the epoch's new requests to `out` (ids and arrival time are set by the model's
// step). Returns how many were appended.
inline int sample_arrivals(const DemandModel& demand, Rng& rng, std::vector<Request>& out) {
  const int eta = demand.eta.sample(rng);
  for (int i = 0; i < eta; ++i) {
    Request r;
    r.pickup = demand.pickup.sample(rng);
    r.dropoff = demand.dropoff.sample(rng);
    out.push_back(r);
  }
  return eta;
}

}  // namespace fleetplay
