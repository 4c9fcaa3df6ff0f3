#pragma once
// Longitude/latitude to SUMO network coordinates, through the net's <location>: SUMO's
// OSM import projects with UTM (projParameter "+proj=utm +zone=Z [+south] ...") and shifts
// by netOffset. Implemented here (Krueger series, sub-millimetre within a zone) so that
// fleetplay needs no PROJ library.
#include <string>

#include "graph/sumo_net.h"

namespace fleetplay {

class NetProjection {
 public:
  explicit NetProjection(const NetLocation& location);
  // False for nets without a geographic reference ("!") or with a projection other than UTM.
  bool georeferenced() const { return utm_zone_ > 0; }
  const std::string& why_not() const { return why_not_; }
  // Network x/y (metres) of a WGS84 longitude/latitude (degrees).
  void to_net(double lon, double lat, double* x, double* y) const;

 private:
  int utm_zone_ = 0;
  bool south_ = false;
  double offset_x_ = 0, offset_y_ = 0;
  std::string why_not_;
};

// UTM easting/northing (metres) of a WGS84 point in the given zone.
void wgs84_to_utm(double lon, double lat, int zone, bool south, double* easting, double* northing);

}  // namespace fleetplay
