#include "demand/hourly_demand.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>

#include "util/input_error.h"

namespace fleetplay {

double local_midnight(const std::string& day, double utc_offset_h) {
  int y, m, d;
  char tail;
  if (std::sscanf(day.c_str(), "%d-%d-%d%c", &y, &m, &d, &tail) != 3 || m < 1 || m > 12 || d < 1 || d > 31)
    throw InputError("expected a day as YYYY-MM-DD, got '" + day + "'");
  std::tm tm{};
  tm.tm_year = y - 1900, tm.tm_mon = m - 1, tm.tm_mday = d;
  return static_cast<double>(timegm(&tm)) - utc_offset_h * 3600.0;
}

std::vector<DemandModel> estimate_hourly(const std::vector<Trip>& trips, int num_nodes,
                                         const DemandEstimateOptions& o, int* days_out) {
  const double offset = o.utc_offset_h * 3600.0;
  double first = std::numeric_limits<double>::infinity(), last = -first;
  for (const Trip& t : trips)
    if (t.pickup_node >= 0 || t.dropoff_node >= 0) {
      first = std::min(first, t.request_time_s);
      last = std::max(last, t.request_time_s);
    }
  std::vector<DemandModel> models;
  if (!std::isfinite(first)) return models;
  const long first_day = static_cast<long>(std::floor((first + offset) / 86400.0));
  const long last_day = static_cast<long>(std::floor((last + offset) / 86400.0));
  if (days_out) *days_out = static_cast<int>(last_day - first_day + 1);
  // B is shared by all hours so that their p_eta have one support (Wasserstein needs it).
  int b = o.max_per_epoch;
  if (b < 0) {
    std::vector<double> times;
    for (const Trip& t : trips)
      if (t.pickup_node >= 0) times.push_back(t.request_time_s);
    const std::vector<std::pair<double, double>> all = {{first_day * 86400.0 - offset, (last_day + 1) * 86400.0 - offset}};
    b = static_cast<int>(estimate_eta(times, all, o.epoch_s, -1).size()) - 1;
  }
  for (int h = 0; h < 24; ++h) {
    std::vector<std::pair<double, double>> windows;
    for (long d = first_day; d <= last_day; ++d)
      windows.emplace_back(d * 86400.0 - offset + h * 3600.0, d * 86400.0 - offset + (h + 1) * 3600.0);
    char name[8];
    std::snprintf(name, sizeof name, "h%02d", h);
    models.push_back(estimate_demand(trips, num_nodes, windows, o.epoch_s, b, name));
  }
  return models;
}

DemandModel estimate_current(const std::vector<Trip>& trips, int num_nodes, const std::string& day, int hour,
                             const DemandEstimateOptions& o, const std::string& name) {
  if (hour < 0 || hour > 23) throw InputError("--hour expects 0..23, got " + std::to_string(hour));
  const double start = local_midnight(day, o.utc_offset_h) + hour * 3600.0;
  return estimate_demand(trips, num_nodes, {{start, start + 3600.0}}, o.epoch_s, o.max_per_epoch, name);
}

std::vector<int> representative_hours(const std::vector<DemandModel>& hourly, const std::vector<double>& targets) {
  std::vector<int> chosen;
  for (double target : targets) {
    int best = -1;
    for (int h = 0; h < static_cast<int>(hourly.size()); ++h) {
      if (std::find(chosen.begin(), chosen.end(), h) != chosen.end()) continue;
      if (best < 0 || std::abs(hourly[h].requests_per_hour() - target) < std::abs(hourly[best].requests_per_hour() - target))
        best = h;
    }
    chosen.push_back(best);
  }
  return chosen;
}

}  // namespace fleetplay
