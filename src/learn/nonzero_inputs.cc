#include "learn/nonzero_inputs.h"

namespace fleetplay {

int nonzero_indices(const float* z, int n, int32_t* out) { return nonzero_indices_fast(z, n, out); }

}  // namespace fleetplay
