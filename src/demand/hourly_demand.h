#pragma once
// Per-hour-of-day demand models (Sec. IV-B): for hour h, p_eta from the number of requests
// in each epoch of hour h on every day of the data, p_rho / p_delta from that hour's pickups
// and dropoffs in the map with the paper's smoothing. Also a "current" model from one hour
// of one day, and the choice of representative low / medium / high hours.
#include <string>
#include <vector>

#include "demand/demand_model.h"

namespace fleetplay {

struct DemandEstimateOptions {
  double epoch_s = 60;
  int max_per_epoch = -1;     // B; -1 = the largest count observed
  double utc_offset_h = -7;   // San Francisco in May 2008 was on PDT
};

// Models "h00".."h23" (hours of local time) over every local day the trips cover.
std::vector<DemandModel> estimate_hourly(const std::vector<Trip>& trips, int num_nodes,
                                         const DemandEstimateOptions& options, int* days = nullptr);
// The model of one hour of one local day, "YYYY-MM-DD", named `name`.
DemandModel estimate_current(const std::vector<Trip>& trips, int num_nodes, const std::string& day, int hour,
                             const DemandEstimateOptions& options, const std::string& name = "current");

// Index of the hour whose requests per hour come closest to each target, all distinct.
std::vector<int> representative_hours(const std::vector<DemandModel>& hourly, const std::vector<double>& targets);

// Unix time of local midnight of "YYYY-MM-DD"; throws InputError.
double local_midnight(const std::string& day, double utc_offset_h);

}  // namespace fleetplay
