#include "run/fleet_writer.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "run/evaluation.h"
#include "util/csv_fields.h"
#include "util/input_error.h"

namespace fleetplay {

std::string format_fleet_row(const std::string& demand, const std::string& policy, int episode, const std::string& world,
                             const EpisodeResult& r) {
  std::vector<double> w = r.waits_min;
  std::sort(w.begin(), w.end());
  auto q = [&](double p) { return w.empty() ? 0.0 : nearest_rank_quantile(w, p); };
  const FleetMeasures& f = r.fleet;
  char buf[512];
  char pickup[32] = "";
  if (f.pickup_km >= 0) std::snprintf(pickup, sizeof pickup, "%.3f", f.pickup_km);
  std::snprintf(buf, sizeof buf, ",%s,%.3f,%s,%.3f,%.4f,%.4f,%.4f,%.4f,%d,%d,%d,%d,%.4f,%.4f,%.4f,%.4f\n",
                world == "model" ? "graph" : "sumo", f.empty_km, pickup, f.occupied_km, f.idle_share, f.empty_share,
                f.pickup_share, f.occupied_share, r.requests, r.served, r.abandoned, r.requests - r.served - r.abandoned,
                q(0.5), q(0.9), q(0.95), w.empty() ? 0.0 : w.back());
  return demand + "," + policy + "," + std::to_string(episode) + buf;
}

std::vector<FleetRow> read_fleet_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<FleetRow> rows;
  if (!in) return rows;
  std::string line;
  long number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != kFleetHeader) throw InputError(path, 1, std::string("expected the header '") + kFleetHeader + "'");
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string> f = csv_fields(line);
    if (f.size() != 19) throw InputError(path, number, "expected 19 fields, got " + std::to_string(f.size()));
    try {
      FleetRow r;
      r.demand = f[0], r.policy = f[1], r.episode = std::stoi(f[2]);
      r.empty_km = std::stod(f[4]);
      r.pickup_km = f[5].empty() ? -1 : std::stod(f[5]);
      r.occupied_km = std::stod(f[6]);
      r.idle_share = std::stod(f[7]);
      r.occupied_share = std::stod(f[10]);
      r.requests = std::stoi(f[11]);
      r.abandoned = std::stoi(f[13]);
      r.p90_wait_min = std::stod(f[16]);
      r.max_wait_min = std::stod(f[18]);
      rows.push_back(r);
    } catch (const std::exception&) {
      throw InputError(path, number, "expected numbers in fields 3 and 5-19");
    }
  }
  return rows;
}

std::string format_fleet_table_md(const std::vector<FleetRow>& rows, const std::string& world) {
  if (rows.empty()) return "";
  std::vector<std::pair<std::string, std::string>> keys;
  for (const FleetRow& r : rows)
    if (std::find(keys.begin(), keys.end(), std::make_pair(r.demand, r.policy)) == keys.end())
      keys.emplace_back(r.demand, r.policy);
  std::string out = "\nThe fleet, mean over episodes (distances from " +
                    std::string(world == "model" ? "the graph's street lengths: the planning model has no drive to a "
                                                   "pickup of its own, moves to a request count as empty"
                                                 : "SUMO's odometers, by the taxi device's state") +
                    "):\n\n| Demand | Policy | Empty km | To pickups km | Occupied km | Idle share | Occupied share | "
                    "Abandoned | p90 wait (min) | Max wait (min) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [demand, policy] : keys) {
    double n = 0, empty = 0, pickup = 0, occupied = 0, idle = 0, occ = 0, p90 = 0, max = 0, requests = 0, left = 0;
    bool pickup_known = true;
    for (const FleetRow& r : rows) {
      if (r.demand != demand || r.policy != policy) continue;
      ++n, empty += r.empty_km, occupied += r.occupied_km, idle += r.idle_share, occ += r.occupied_share;
      p90 += r.p90_wait_min, max = std::max(max, r.max_wait_min);
      requests += r.requests, left += r.abandoned;
      if (r.pickup_km < 0) pickup_known = false;
      else pickup += r.pickup_km;
    }
    char line[320];
    char pk[32] = "n/a";
    if (pickup_known) std::snprintf(pk, sizeof pk, "%.2f", pickup / n);
    std::snprintf(line, sizeof line, "| %s | %s | %.2f | %s | %.2f | %.1f%% | %.1f%% | %.1f%% | %.2f | %.2f |\n",
                  demand.c_str(), policy.c_str(), empty / n, pk, occupied / n, 100 * idle / n, 100 * occ / n,
                  requests > 0 ? 100 * left / requests : 0.0, p90 / n, max);
    out += line;
  }
  return out;
}

std::string describe_fleet(const FleetMeasures& f) {
  char buf[256];
  char pickup[48] = "";
  if (f.pickup_km >= 0) std::snprintf(pickup, sizeof pickup, ", to pickups %.1f km", f.pickup_km);
  std::snprintf(buf, sizeof buf, "empty %.1f km%s, occupied %.1f km; idle %.0f%%, occupied %.0f%% of the taxis' time",
                f.empty_km, pickup, f.occupied_km, 100 * f.idle_share, 100 * f.occupied_share);
  return buf;
}

}  // namespace fleetplay
