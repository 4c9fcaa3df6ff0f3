#include "graph/projection.h"

#include <cmath>
#include <sstream>

namespace fleetplay {

void wgs84_to_utm(double lon, double lat, int zone, bool south, double* easting, double* northing) {
  constexpr double a = 6378137.0, f = 1 / 298.257223563, k0 = 0.9996;
  constexpr double deg = M_PI / 180;
  const double n = f / (2 - f);
  const double A = a / (1 + n) * (1 + n * n / 4 + n * n * n * n / 64);
  const double alpha[3] = {n / 2 - 2 * n * n / 3 + 5 * n * n * n / 16, 13 * n * n / 48 - 3 * n * n * n / 5,
                           61 * n * n * n / 240};
  const double phi = lat * deg, dlambda = (lon - (zone * 6.0 - 183.0)) * deg;
  const double c = 2 * std::sqrt(n) / (1 + n);
  const double t = std::sinh(std::atanh(std::sin(phi)) - c * std::atanh(c * std::sin(phi)));
  const double xi = std::atan2(t, std::cos(dlambda));
  const double eta = std::atanh(std::sin(dlambda) / std::sqrt(1 + t * t));
  double e = eta, nn = xi;
  for (int j = 1; j <= 3; ++j) {
    e += alpha[j - 1] * std::cos(2 * j * xi) * std::sinh(2 * j * eta);
    nn += alpha[j - 1] * std::sin(2 * j * xi) * std::cosh(2 * j * eta);
  }
  *easting = 500000.0 + k0 * A * e;
  *northing = (south ? 10000000.0 : 0.0) + k0 * A * nn;
}

NetProjection::NetProjection(const NetLocation& location)
    : offset_x_(location.offset_x), offset_y_(location.offset_y) {
  std::istringstream words(location.proj);
  bool utm = false;
  int zone = 0;
  for (std::string w; words >> w;) {
    if (w == "+proj=utm") utm = true;
    else if (w.rfind("+zone=", 0) == 0) zone = std::atoi(w.c_str() + 6);
    else if (w == "+south") south_ = true;
  }
  if (location.proj.empty() || location.proj == "!")
    why_not_ = "the network has no geographic reference (projParameter \"!\")";
  else if (!utm || zone < 1 || zone > 60)
    why_not_ = "unsupported projection \"" + location.proj + "\" (fleetplay reads UTM, netconvert's default for OSM)";
  else
    utm_zone_ = zone;
}

void NetProjection::to_net(double lon, double lat, double* x, double* y) const {
  double e, n;
  wgs84_to_utm(lon, lat, utm_zone_, south_, &e, &n);
  *x = e + offset_x_;
  *y = n + offset_y_;
}

}  // namespace fleetplay
