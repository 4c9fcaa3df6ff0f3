#pragma once
// The only header that describes the linked libtorch; it does not include torch itself,
// so files that include it compile fast.
#include <string>

namespace fleetplay {
// Sets libtorch's intra-op thread count (its default was 1 on a 2-core machine) and
// returns "libtorch X.Y.Z, T threads".
std::string init_torch_runtime(int threads);
}  // namespace fleetplay
