// The hot path's cost in instructions, which unlike time does not drift with the machine or
// what runs beside it: rollout 5000 x t = 10 over greedy on the default map (m = 3), one
// thread, at the first 8 high-demand states of bench_rollout's greedy episode. It prints the
// trajectory steps it simulated; tools/instructions_per_step.sh runs it under callgrind,
// counting only RolloutPolicy::decide, and divides.
#include <cstdio>
#include <memory>
#include <vector>

#include "decision_states.h"
#include "policy/greedy.h"
#include "policy/rollout.h"

int main() {
  using namespace fleetplay;
  const Scenario s = bench_scenario(default_config_path());
  const DemandModel& d = s.demand("high");
  std::vector<State> states = decision_states(s, d, 7);
  if (states.size() > 8) states.resize(8);
  PolicyEnv env;
  env.model = s.model.get();
  env.demand = &d;
  env.horizon = s.horizon;
  RolloutOptions o;
  o.threads = 1;
  RolloutPolicy rollout(env, o, BasePolicy(std::make_unique<GreedyPolicy>(*s.model), "greedy"));
  Rng rng(1);
  Controls u;
  for (const State& x : states) rollout.decide(x, rng, u);
  std::printf("decisions %zu trajectory_steps %lld\n", states.size(), static_cast<long long>(rollout.stats().steps));
  return 0;
}
