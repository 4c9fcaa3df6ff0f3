#include "run/requests_writer.h"

#include <cstdio>
#include <fstream>

#include "run/ride_edges.h"
#include "util/input_error.h"

namespace fleetplay {

const char* const kRequestsHeader =
    "demand,policy,episode,request,arrival_s,pickup_node,pickup_edge,dropoff_node,dropoff_edge,boarded_s,wait_min,"
    "taxi,status";

std::string format_request_rows(const StreetGraph& g, const std::string& demand, const std::string& policy,
                                int episode, const std::vector<RequestRecord>& log) {
  const std::vector<int> parking = parking_edges(g);
  std::string out;
  char number[64];
  for (const RequestRecord& r : log) {
    const RideEdges edges = ride_edges(g, r.pickup, r.dropoff, parking);
    out += demand + "," + policy + "," + std::to_string(episode) + "," + std::to_string(r.id) + ",";
    std::snprintf(number, sizeof number, "%.1f", r.arrival_s);
    out += std::string(number) + "," + g.node(r.pickup).id + "," + g.edge(edges.pickup_edge).id + "," +
           g.node(r.dropoff).id + "," + g.edge(edges.dropoff_edge).id + ",";
    if (r.boarded_s >= 0) {
      std::snprintf(number, sizeof number, "%.1f", r.boarded_s);
      out += number;
    }
    std::snprintf(number, sizeof number, "%.4f", r.wait_min);
    out += std::string(",") + (r.rejected ? "" : number) + "," + r.taxi + "," +
           (r.rejected ? "rejected" : r.boarded_s >= 0 ? "served" : "unserved") + "\n";
  }
  return out;
}

void write_requests_csv(const std::string& path, const StreetGraph& g, const std::string& demand,
                        const std::string& policy, int episode, const std::vector<RequestRecord>& log) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, "cannot write requests");
  out << kRequestsHeader << '\n' << format_request_rows(g, demand, policy, episode, log);
  out.flush();  // a full disk shows here, not in the destructor
  if (!out) throw InputError(path, 0, "error while writing requests");
}

}  // namespace fleetplay
