#pragma once
// The policy interface every dispatcher implements (greedy, rollout, the OR baselines, the
// GNN policies). A policy plans on the PlanningModel only, never on SUMO, so the same
// policy runs in the "model" world and in the SUMO co-simulation.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "model/planning_model.h"
#include "util/rng.h"

namespace fleetplay {

struct DemandModel;

// Named numeric parameters of policies ("rollout.samples" = 5000, ...), from the config file
// and the command line. Policies read what they know and ignore the rest.
struct PolicyParams {
  std::map<std::string, double> values;
  double get(const std::string& key, double fallback) const {
    const auto it = values.find(key);
    return it == values.end() ? fallback : it->second;
  }
};

// What a policy may know when it is built: the planning model, the demand model it plans
// with, the horizon, and its parameters.
struct PolicyEnv {
  const PlanningModel* model = nullptr;
  const DemandModel* demand = nullptr;
  int horizon = 60;       // N, in epochs
  double epoch_s = 60.0;  // for reporting only
  int threads = 1;        // threads a parallel policy may use for one decision
  PolicyParams params;
};

// Requests of a whole episode, known in advance only to clairvoyant policies (the oracle).
struct EpisodeForesight {
  // arrivals[k] = requests entering in epoch k (ids as the model will assign them).
  std::vector<std::vector<Request>> arrivals;
};

class Policy {
 public:
  virtual ~Policy() = default;
  // Called once before an episode's first decision.
  virtual void begin_episode(const State& /*initial*/) {}
  // Clairvoyant policies override this to receive the episode's future requests.
  virtual bool wants_foresight() const { return false; }
  virtual void set_foresight(const EpisodeForesight& /*future*/) {}
  // Chooses one control per agent for `state`. `rng` is the policy's own stream.
  virtual void decide(const State& state, Rng& rng, Controls& out) = 0;
};

}  // namespace fleetplay
