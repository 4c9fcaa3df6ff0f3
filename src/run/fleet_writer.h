#pragma once
// fleet.csv: one row per episode of what an operator measures besides the total wait
// (FleetMeasures, the wait's quantiles, requests served and still waiting):
//   demand,policy,episode,source,empty_km,pickup_km,occupied_km,idle_share,empty_share,
//   pickup_share,occupied_share,requests,served,abandoned,waiting,p50_wait_min,p90_wait_min,
//   p95_wait_min,max_wait_min
// source says whose distances they are: "graph" (the model world's street lengths) or "sumo"
// (SUMO's odometers); pickup_km is empty where the world has no drive to a pickup.
#include <string>
#include <vector>

#include "run/episode.h"

namespace fleetplay {

inline constexpr const char* kFleetHeader =
    "demand,policy,episode,source,empty_km,pickup_km,occupied_km,idle_share,empty_share,pickup_share,occupied_share,"
    "requests,served,abandoned,waiting,p50_wait_min,p90_wait_min,p95_wait_min,max_wait_min";

std::string format_fleet_row(const std::string& demand, const std::string& policy, int episode, const std::string& world,
                             const EpisodeResult& result);
// The row's numbers back (the table's second part); throws InputError naming path and line.
struct FleetRow {
  std::string demand, policy;
  int episode = 0;
  double empty_km = 0, pickup_km = -1, occupied_km = 0, idle_share = 0, occupied_share = 0;
  double p90_wait_min = 0, max_wait_min = 0;
  int requests = 0, abandoned = 0;
};
std::vector<FleetRow> read_fleet_csv(const std::string& path);
// The table's second part: per demand and policy the mean distances, shares and wait tails.
std::string format_fleet_table_md(const std::vector<FleetRow>& rows, const std::string& world);
// "empty 3.2 km, to pickups 1.1 km, occupied 5.0 km; idle 60%, occupied 25% of the taxis' time"
std::string describe_fleet(const FleetMeasures& fleet);

}  // namespace fleetplay
