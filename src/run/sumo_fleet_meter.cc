#include "run/sumo_fleet_meter.h"

#include <algorithm>

namespace fleetplay {

void SumoFleetMeter::observe(const std::string& taxi, const TaxiSnapshot& s) {
  // SUMO's device.taxi.state: 0 empty, 1 to a pickup, 2 occupied, 3 occupied and to a pickup.
  const int state = s.taxi_state >= 2 ? 2 : s.taxi_state;
  Last& last = last_[taxi];
  if (s.odometer_m >= 0) {
    if (last.state == 1) last.pickup_m += std::max(0.0, s.odometer_m - last.odometer_m);
    last.odometer_m = s.odometer_m;
  }
  last.occupied_m = std::max(last.occupied_m, s.occupied_m);
  last.state = state;
  if (state == 2) m_.occupied_epochs += 1;
  else if (state == 1) m_.pickup_epochs += 1;
  else if (s.stopped) m_.idle_epochs += 1;
  else m_.empty_epochs += 1;
}

FleetMeasures SumoFleetMeter::measures() const {
  FleetMeasures m = m_;
  for (const auto& [taxi, t] : last_) {
    const double occupied = std::min(t.occupied_m, t.odometer_m), pickup = std::min(t.pickup_m, t.odometer_m - occupied);
    m.occupied_km += occupied / 1000.0;
    m.pickup_km += pickup / 1000.0;
    m.empty_km += std::max(0.0, t.odometer_m - occupied - pickup) / 1000.0;
  }
  m.finish_shares();
  return m;
}

}  // namespace fleetplay
