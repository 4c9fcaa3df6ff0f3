#pragma once
// The policy interface every dispatcher implements (greedy, rollout, the OR baselines, the
// learned policies). A policy plans on the PlanningModel only, never on SUMO, so the same
// policy runs in the "model" world and in the SUMO co-simulation.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "demand/model_switch.h"
#include "model/planning_model.h"
#include "policy/policy_params.h"
#include "util/rng.h"

namespace fleetplay {

struct DemandModel;
class PolicyRegistry;

// What a policy may know when it is built: the planning model, the demand model it plans
// with, the horizon, its parameters, and the registry (to build the policies it is made of,
// e.g. rollout's base policy).
struct PolicyEnv {
  const PlanningModel* model = nullptr;
  const DemandModel* demand = nullptr;
  int horizon = 60;       // N, in epochs
  double epoch_s = 60.0;  // seconds per epoch (reports; rollout's truncation cost under terminal=auto)
  int threads = 1;        // threads a parallel policy may use for one decision
  int agents = 0;         // m, the fleet size (0: not known when the policy is built)
  PolicyParams params;
  const PolicyRegistry* registry = nullptr;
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
  // The requests the world reported entering during epoch `epoch` (after its decision):
  // what an adaptive policy estimates the current demand from.
  virtual void observe_arrivals(int /*epoch*/, const std::vector<Request>& /*entered*/) {}
  // The model switches of the episode so far (adaptive policies).
  virtual std::vector<ModelSwitch> switches() const { return {}; }
  // Decisions of the episode so far that the policy could not make its own way and made by a
  // simpler rule instead (TSS without a solution in its time limit: greedy). Said and counted.
  virtual int fallbacks() const { return 0; }

  // As a base policy of the rollout lookahead: an independent copy for another thread, or
  // nullptr when this policy cannot be one (clairvoyant, or solving a program per step).
  // A base policy's controls depend on the state alone, not on its rng: the lookahead runs
  // the trajectories of identical futures once.
  virtual std::unique_ptr<Policy> clone() const { return nullptr; }
  // Controls for n states at once, states[i]'s m agents in out[i*m .. i*m+m). For a base
  // policy that prefers batches the lookahead calls this once per step with every distinct
  // state of that step (a level of its tree of futures), so a learned policy can evaluate
  // them as one batch. The default decides them one by one.
  virtual void decide_batch(const State* const* states, int n, Rng& rng, Control* out);
  // How many states decide_batch serves best at once (1: no gain from batching).
  virtual int preferred_batch() const { return 1; }
  // A step of `model` with this policy's controls decided and carried out in one pass, for
  // the lookahead's steps (greedy's: policy/greedy_step.h); nullptr where the policy has none
  // for this model (then decide, and PlanningModel::step). Returns the stage cost; `scratch`
  // is the caller's, so that the step allocates nothing once grown.
  using FusedStep = int (*)(const PlanningModel& model, State& state, const Request* arrivals, int num_arrivals,
                            std::vector<int32_t>& scratch);
  virtual FusedStep fused_step(const PlanningModel& /*model*/) const { return nullptr; }

 private:
  Controls batch_controls_;
};

}  // namespace fleetplay
