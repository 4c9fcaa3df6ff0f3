#pragma once
// A historical taxi trip, the row format of trips.csv (docs/files.md).
#include <string>
#include <vector>

namespace fleetplay {

struct Trip {
  double request_time_s = 0;  // unix time of the pickup
  double dropoff_time_s = 0;
  int pickup_node = -1;  // graph node index, -1 when this end lies outside the map
  int dropoff_node = -1;
  double pickup_lat = 0, pickup_lon = 0, dropoff_lat = 0, dropoff_lon = 0;
};

}  // namespace fleetplay
