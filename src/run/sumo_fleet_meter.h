#pragma once
// The fleet measures of a SUMO world (FleetMeasures) from what SUMO says of each taxi every
// epoch: its odometer and its taxi device's occupied distance (what SUMO's tripinfo reports:
// routeLength, occupiedDistance), the distance between two looks while the device was on its
// way to a pickup, and the device's state (the epoch counts to it; parked and empty is idle).
#include <string>
#include <unordered_map>

#include "run/episode.h"
#include "sumo/sumo_bridge.h"

namespace fleetplay {

class SumoFleetMeter {
 public:
  void observe(const std::string& taxi, const TaxiSnapshot& s);
  // The measures so far (shares computed).
  FleetMeasures measures() const;

 private:
  struct Last {
    double odometer_m = 0;  // the last one SUMO could say
    double occupied_m = 0;
    double pickup_m = 0;    // driven while on the way to a pickup
    int state = 0;          // at the last look: 0 empty, 1 to a pickup, 2 occupied
  };
  std::unordered_map<std::string, Last> last_;
  FleetMeasures m_;
};

}  // namespace fleetplay
