#include "learn/torch_runtime.h"

#include <torch/torch.h>

namespace fleetplay {
std::string init_torch_runtime(int threads) {
  if (threads > 0) at::set_num_threads(threads);
  return "libtorch " + std::to_string(TORCH_VERSION_MAJOR) + "." + std::to_string(TORCH_VERSION_MINOR) + ", " + std::to_string(at::get_num_threads()) + " threads";
}
}  // namespace fleetplay
