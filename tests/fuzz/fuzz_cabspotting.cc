// The cabspotting trace parser ("latitude longitude occupancy unix_time" lines), against a
// small grid placed in San Francisco through a UTM zone 10 projection.
#include "demand/cabspotting.h"
#include "fuzz_support.h"

namespace {

const fleetplay::NetProjection& sf_projection() {
  static const fleetplay::NetProjection projection = [] {
    double e = 0, n = 0;
    fleetplay::wgs84_to_utm(-122.42, 37.77, 10, false, &e, &n);
    fleetplay::NetLocation location;
    location.proj = "+proj=utm +zone=10 +ellps=WGS84 +datum=WGS84 +units=m +no_defs";
    location.offset_x = -e;
    location.offset_y = -n;
    return fleetplay::NetProjection(location);
  }();
  return projection;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fleetplay;
  std::vector<Trip> trips;
  TripImportReport report;
  try {
    trips_of_trace(std::string(reinterpret_cast<const char*>(data), size), "new_fuzz.txt", fuzz::grid3(), sf_projection(),
                   100, trips, report);
  } catch (const InputError&) {
  }
  for (const Trip& t : trips)
    if (t.pickup_node < -1 || t.pickup_node >= 9 || t.dropoff_node < -1 || t.dropoff_node >= 9) __builtin_trap();
  return 0;
}
