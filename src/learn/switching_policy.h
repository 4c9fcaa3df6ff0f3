#pragma once
// Switching between trained GNNs while an episode runs (Sec. III-C): the policy decides with
// one model of a library (gnn, or online play over it) and keeps it while the current demand
// estimate p~_eta,c stays inside the model's Wasserstein ambiguity set,
//   d_W(p~_eta,c, centre) < theta (the q-valid radius);
// once outside, it changes to the library model whose centre is nearest to the estimate
// (DemandSwitcher has the rule). The estimate counts the requests the world reports
// (observe_arrivals) over the last W epochs of the library's length (a minute), whatever
// the world's decision epoch. Each model's inner policy is built on first use and kept.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "demand/demand_switcher.h"
#include "demand/wasserstein.h"
#include "learn/model_library.h"
#include "policy/policy.h"

namespace fleetplay {

struct SwitchingOptions {
  std::string policy = "online-play";  // what decides with the active model: gnn or online-play
  // Window, confirmation and hold, in library epochs (docs/decisions.md: why 30, 2
  // and 15); the radius is computed from q, X and the log base.
  SwitcherOptions rule{30, 2, 0, 15};
  double q = 0.54, data_points = 5000;  // the radius's q and X
  LogBase log_base = LogBase::kTen;
  std::string initial = "auto";  // a model's name, or auto: the one of the planning demand
  // Proactive switching: p_eta of each hour of the day (24, empty: reactive), the time of
  // day at time 0 (seconds after midnight) and how far ahead the estimate reaches.
  std::vector<std::vector<double>> hourly_eta;
  double clock_s = 0;
  int lead_epochs = 0;
};

class SwitchingPolicy : public Policy {
 public:
  // `env.registry` builds the inner policies; throws InputError for an unknown initial model.
  SwitchingPolicy(const PolicyEnv& env, std::shared_ptr<const ModelLibrary> library, const SwitchingOptions& options);
  void begin_episode(const State& initial) override;
  void decide(const State& state, Rng& rng, Controls& out) override;
  void observe_arrivals(int epoch, const std::vector<Request>& entered) override;
  std::vector<ModelSwitch> switches() const override { return switches_; }

 private:
  Policy& inner(int model);

  PolicyEnv env_;  // what the inner policies are built with (no switching.* keys)
  std::shared_ptr<const ModelLibrary> library_;
  SwitchingOptions options_;
  int initial_;
  DemandSwitcher switcher_;
  std::map<int, std::unique_ptr<Policy>> inner_;
  std::vector<ModelSwitch> switches_;
};

// The `switching` policy and its parameters (switching.policy, library, window_min, q, x,
// log, confirm_min, hold_min, initial; forecast, lead_min, clock_h for proactive switching). gnn and online-play become switching policies when
// switching.library is set.
void register_switching_policy(PolicyRegistry& registry);
// For the gnn and online-play factories: the switching policy over `inner` when the user set
// switching.library and `allowed` (not INNER.switching=off), else nullptr.
std::unique_ptr<Policy> make_switching_if_asked(const PolicyEnv& env, const std::string& inner, bool allowed);

}  // namespace fleetplay
