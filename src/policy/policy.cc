#include "policy/policy.h"

#include <algorithm>

namespace fleetplay {

void Policy::decide_batch(const State* const* states, int n, Rng& rng, Control* out) {
  for (int i = 0; i < n; ++i) {
    decide(*states[i], rng, batch_controls_);
    const size_t m = states[i]->agents.size();
    batch_controls_.resize(m);
    std::copy(batch_controls_.begin(), batch_controls_.end(), out);
    out += m;
  }
}

}  // namespace fleetplay
