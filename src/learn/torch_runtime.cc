#include "learn/torch_runtime.h"

#include <dlfcn.h>

#include <torch/torch.h>

namespace fleetplay {
namespace {

// libtorch's CPU matrix products go to OpenBLAS here, which keeps a pool of its own (one
// busy-waiting thread per core) that at::set_num_threads does not touch. With two trainings,
// or a training beside an evaluation, on 2 cores those threads spun against each other:
// a move-network epoch took 60 s instead of 6 s. Its setter is looked up at run time, so
// a libtorch on another BLAS is unaffected.
void set_blas_threads(int threads) {
  using Setter = void (*)(int);
  for (const char* name : {"openblas_set_num_threads", "goto_set_num_threads"})
    if (auto set = reinterpret_cast<Setter>(dlsym(RTLD_DEFAULT, name))) {
      set(threads);
      return;
    }
}

}  // namespace

std::string init_torch_runtime(int threads) {
  if (threads > 0) {
    at::set_num_threads(threads);
    set_blas_threads(threads);
  }
  return "libtorch " + std::to_string(TORCH_VERSION_MAJOR) + "." + std::to_string(TORCH_VERSION_MINOR) + ", " + std::to_string(at::get_num_threads()) + " threads";
}
}  // namespace fleetplay
