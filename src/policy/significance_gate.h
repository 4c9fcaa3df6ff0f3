#pragma once
// Which candidate control rollout keeps, from its Monte-Carlo Q-factors over common futures.
// Without a gate (deviate_z = 0): the lowest mean, ties to the first (the base policy's
// control, so that rollout improves on its base). With deviate_z = z > 0, a candidate may
// replace the base control only when it is better by more than z standard errors of the
// paired difference (its cost minus the base control's on the same future): the argmin over
// sampled Q-factors favours candidates whose noise happened to be low (the winner's curse),
// and where the true differences are small every such deviation moves a taxi off its base
// policy's course for nothing. With exact Q-factors (zero variance) the gate is the argmin.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fleetplay {

// q[c]: candidate c's total cost over `samples` futures; sq[c]: the sum of its squared
// differences to candidate 0's cost (read only when deviate_z > 0). `held` is set when the
// gate kept candidate 0 against a lower mean.
size_t best_candidate(const std::vector<int64_t>& q, const std::vector<int64_t>& sq, int64_t samples,
                      double deviate_z, bool& held);

}  // namespace fleetplay
