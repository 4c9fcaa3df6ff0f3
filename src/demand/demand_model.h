#pragma once
// The demand model of Sec. II-B / IV-B: three categorical distributions, p_eta over the
// number of requests per decision epoch {0..B}, p_rho over pickup nodes and p_delta over
// dropoff nodes, estimated from trips with the paper's smoothing
//   p(y) = (s_y + 1/|V|) / (1 + sum_j s_j).
#include <string>
#include <utility>
#include <vector>

#include "demand/categorical.h"
#include "demand/trip.h"
#include "util/rng.h"

namespace fleetplay {

class StreetGraph;

struct DemandModel {
  std::string name;
  double epoch_s = 60;     // p_eta counts requests per epoch of this length
  Categorical eta;         // requests per epoch, support {0..B}
  Categorical pickup;      // over graph nodes
  Categorical dropoff;     // over graph nodes

  int max_per_epoch() const { return eta.size() - 1; }
  // E[eta] * (3600 / epoch_s): expected requests per hour.
  double requests_per_hour() const { return eta.mean() * 3600.0 / epoch_s; }
};

// The paper's smoothing over |V| = counts.size() categories (graph nodes; also the values
// 0..B of p_eta, for the current demand estimate).
std::vector<double> smoothed_node_distribution(const std::vector<double>& counts);

// p_eta from the number of requests in each epoch of `windows` ([start, end) in seconds,
// several windows for "this hour on every day"). Counts above max_per_epoch are clipped
// to it; max_per_epoch < 0 takes the largest observed count as B. `times` need not be sorted.
std::vector<double> estimate_eta(const std::vector<double>& times,
                                 const std::vector<std::pair<double, double>>& windows,
                                 double epoch_s, int max_per_epoch, int* clipped = nullptr);

// Full model from trips: p_eta and p_rho from the trips whose pickup lies in the map,
// p_delta from those whose dropoff lies in the map (Sec. IV-B, ends estimated separately).
DemandModel estimate_demand(const std::vector<Trip>& trips, int num_nodes,
                            const std::vector<std::pair<double, double>>& windows, double epoch_s,
                            int max_per_epoch, const std::string& name);

// Poisson(lambda) truncated to {0..B}, with lambda chosen so that the mean is exactly `mean`.
std::vector<double> truncated_poisson_with_mean(double mean, int max_per_epoch);

// The synthetic demand of the embedded default map: pickups concentrated downtown (around
// the centroid), dropoffs towards a corner "station", both through the paper's smoothing;
// p_eta a truncated Poisson with E[eta] = requests_per_hour * epoch_s / 3600. Junctions a
// taxi cannot serve (StreetGraph::servable) get neither.
DemandModel synthetic_demand(const StreetGraph& graph, double requests_per_hour, double epoch_s,
                             int max_per_epoch, const std::string& name);

// The same model for another epoch length: for shorter epochs each request of an epoch
// falls into a given sub-epoch independently (binomial thinning); for an integer multiple
// the per-epoch counts add up (convolution). Other ratios throw std::invalid_argument.
DemandModel rescale_epoch(const DemandModel& model, double epoch_s);

// Demand files hold several named models over the same node list (SUMO junction ids):
//   fleetplay-demand 1
//   nodes N id_1 ... id_N
//   model NAME / epoch_s S / eta p_0 .. p_B / pickup p_1 .. p_N / dropoff p_1 .. p_N / end
void write_demand_file(const std::string& path, const StreetGraph& graph,
                       const std::vector<DemandModel>& models, const std::string& comment = "");
// Reads and checks against the graph's node ids (same ids, any order); InputError names
// the file and line.
std::vector<DemandModel> read_demand_file(const std::string& path, const StreetGraph& graph);

}  // namespace fleetplay
