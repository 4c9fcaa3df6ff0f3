#include "run/requests_writer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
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
    // The streets it rode between: as SUMO's person had them, else where fleetplay put it.
    std::string pickup_edge = r.pickup_edge, dropoff_edge = r.dropoff_edge;
    if (pickup_edge.empty() && r.pickup >= 0 && r.dropoff >= 0) {
      const RideEdges edges = ride_edges(g, r.pickup, r.dropoff, parking);
      pickup_edge = g.edge(edges.pickup_edge).id;
      dropoff_edge = g.edge(edges.dropoff_edge).id;
    }
    out += demand + "," + policy + "," + std::to_string(episode) + "," + std::to_string(r.id) + ",";
    std::snprintf(number, sizeof number, "%.1f", r.arrival_s);
    out += std::string(number) + "," + (r.pickup >= 0 ? g.node(r.pickup).id : "") + "," + pickup_edge + "," +
           (r.dropoff >= 0 ? g.node(r.dropoff).id : "") + "," + dropoff_edge + ",";
    if (r.boarded_s >= 0) {
      std::snprintf(number, sizeof number, "%.1f", r.boarded_s);
      out += number;
    }
    std::snprintf(number, sizeof number, "%.4f", r.wait_min);
    // A rejected request has no wait, but in a user's scenario (SUMO's measure) it waited too.
    out += std::string(",") + (r.rejected && r.wait_min == 0 ? "" : number) + "," + r.taxi + "," +
           (r.rejected ? "rejected" : r.abandoned ? "abandoned" : r.boarded_s >= 0 ? "served" : "unserved") + "\n";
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

std::vector<RequestRow> read_requests_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the requests file");
  std::string line;
  if (!std::getline(in, line) || line != kRequestsHeader)
    throw InputError(path, 1, std::string("expected the header '") + kRequestsHeader + "'");
  std::vector<RequestRow> rows;
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> f;
    size_t start = 0;
    for (size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      f.push_back(line.substr(start, comma - start));
    f.push_back(line.substr(start));
    if (f.size() != 13) throw InputError(path, line_no, "expected 13 fields, got " + std::to_string(f.size()));
    RequestRow r;
    r.demand = f[0], r.policy = f[1], r.pickup_node = f[5], r.status = f[12];
    char* end = nullptr;
    r.episode = static_cast<int>(std::strtol(f[2].c_str(), &end, 10));
    const bool episode_ok = !f[2].empty() && *end == '\0';
    r.request = static_cast<int>(std::strtol(f[3].c_str(), &end, 10));
    const bool request_ok = !f[3].empty() && *end == '\0';
    r.arrival_s = std::strtod(f[4].c_str(), &end);
    const bool arrival_ok = !f[4].empty() && *end == '\0' && std::isfinite(r.arrival_s);
    r.wait_min = f[10].empty() ? std::nan("") : std::strtod(f[10].c_str(), &end);
    const bool wait_ok = f[10].empty() ? r.status == "rejected" : *end == '\0' && std::isfinite(r.wait_min) && r.wait_min >= 0;
    if (!episode_ok || !request_ok || !arrival_ok || !wait_ok)
      throw InputError(path, line_no, "expected numbers for episode, request, arrival_s and wait_min");
    if (r.status != "served" && r.status != "unserved" && r.status != "rejected" && r.status != "abandoned")
      throw InputError(path, line_no, "status must be served, unserved, abandoned or rejected, got '" + r.status + "'");
    rows.push_back(r);
  }
  return rows;
}

}  // namespace fleetplay
