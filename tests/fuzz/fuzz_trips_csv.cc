// trips.csv (import-trips' output, the demand command's input) for a 9-node map.
#include "demand/cabspotting.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fleetplay;
  const std::string path = fuzz::input_file(data, size, "trips.csv");
  try {
    for (const Trip& t : read_trips_csv(path, 9))
      if (t.pickup_node < -1 || t.pickup_node >= 9 || t.dropoff_node < -1 || t.dropoff_node >= 9) __builtin_trap();
  } catch (const InputError&) {
  }
  return 0;
}
