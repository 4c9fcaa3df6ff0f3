#pragma once
// requests.csv: one row per request of each episode, the same columns in both worlds:
//   demand,policy,episode,request,arrival_s,pickup_node,pickup_edge,dropoff_node,dropoff_edge,
//   boarded_s,wait_min,taxi,status
// Nodes are SUMO junction ids; the edges are where the person waits and rides to (as world
// sumo places them, ride_edges); boarded_s is empty and taxi empty when nobody boarded it;
// status is served, unserved (not boarded by the horizon), abandoned (left after the maximum
// wait) or rejected (the world could
// not accept it).
#include <string>
#include <vector>

#include "graph/street_graph.h"
#include "run/episode.h"

namespace fleetplay {

extern const char* const kRequestsHeader;

// The rows of one episode's requests, each ending in a newline.
std::string format_request_rows(const StreetGraph& g, const std::string& demand, const std::string& policy,
                                int episode, const std::vector<RequestRecord>& log);
// One row of requests.csv as read back (the report): the columns it draws from.
struct RequestRow {
  std::string demand, policy;
  int episode = 0, request = 0;
  double arrival_s = 0;
  std::string pickup_node;
  double wait_min = 0;  // NaN for a rejected request
  std::string status;   // served, unserved, abandoned, rejected
};
// Throws InputError naming the file and line for a damaged file.
std::vector<RequestRow> read_requests_csv(const std::string& path);

// requests.csv of a single episode (run --out).
void write_requests_csv(const std::string& path, const StreetGraph& g, const std::string& demand,
                        const std::string& policy, int episode, const std::vector<RequestRecord>& log);

}  // namespace fleetplay
