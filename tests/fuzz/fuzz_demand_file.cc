// The demand file (p_eta, p_rho, p_delta per model) read against the 3 x 3 grid; what it
// returns must be usable: distributions that sample.
#include "demand/demand_model.h"
#include "fuzz_support.h"
#include "util/rng.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fleetplay;
  const std::string path = fuzz::input_file(data, size, "demand.txt");
  try {
    Rng rng(1);
    for (const DemandModel& m : read_demand_file(path, fuzz::grid3())) {
      const int pickup = m.pickup.sample(rng), dropoff = m.dropoff.sample(rng);
      if (pickup < 0 || pickup >= 9 || dropoff < 0 || dropoff >= 9 || m.eta.sample(rng) < 0) __builtin_trap();
    }
  } catch (const InputError&) {
  }
  return 0;
}
