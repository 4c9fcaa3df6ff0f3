#include "run/replay.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "graph/projection.h"
#include "run/ride_edges.h"
#include "util/input_error.h"

namespace fleetplay {

EpisodeDraw replay_draw(const Scenario& scenario, const std::vector<Trip>& trips, double start_s, uint64_t seed) {
  const StreetGraph& g = *scenario.graph;
  const NetProjection proj(g.location());
  EpisodeDraw draw = draw_episode(scenario, scenario.demands.front(), seed);  // the taxi starts
  for (auto& step : draw.arrivals) step.clear();
  const double end_s = start_s + scenario.horizon * scenario.epoch_s;
  int32_t id = 0;
  for (const Trip& t : trips) {
    if (t.pickup_node < 0 || t.request_time_s < start_s || t.request_time_s >= end_s) continue;
    Request r;
    r.pickup = t.pickup_node;
    r.dropoff = t.dropoff_node;
    if (r.dropoff < 0) {
      if (!proj.georeferenced()) throw InputError(g.source(), 0, "cannot place off-map dropoffs: " + proj.why_not());
      double x, y;
      proj.to_net(t.dropoff_lon, t.dropoff_lat, &x, &y);
      r.dropoff = g.nearest_node(x, y);
    }
    r.arrival = static_cast<int32_t>((t.request_time_s - start_s) / scenario.epoch_s);
    r.id = id++;
    draw.arrivals[r.arrival].push_back(r);
  }
  // Ids in arrival order, as the model assigns them.
  id = 0;
  for (auto& step : draw.arrivals)
    for (auto& r : step) r.id = id++;
  return draw;
}

void write_sumo_routes(const std::string& path, const Scenario& scenario, const EpisodeDraw& draw,
                       const std::string& vtype) {
  const StreetGraph& g = *scenario.graph;
  const std::vector<int> in_edge = parking_edges(g);
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, "cannot write the route file");
  out << "<routes>\n";
  for (size_t l = 0; l < draw.taxi_nodes.size(); ++l) {
    const GraphEdge& e = g.edge(in_edge[draw.taxi_nodes[l]]);
    out << "    <vehicle id=\"taxi" << l << "\" type=\"" << vtype << "\" depart=\"0\">\n"
        << "        <route edges=\"" << e.id << "\"/>\n"
        << "        <stop lane=\"" << e.id << "_0\" endPos=\"" << parking_position(e)
        << "\" parking=\"true\" duration=\"1000000\"/>\n    </vehicle>\n";
  }
  for (size_t k = 0; k < draw.arrivals.size(); ++k)
    for (const Request& r : draw.arrivals[k]) {
      const RideEdges edges = ride_edges(g, r.pickup, r.dropoff, in_edge);
      const GraphEdge& from = g.edge(edges.pickup_edge);
      const GraphEdge& to = g.edge(edges.dropoff_edge);
      out << "    <person id=\"req" << r.id << "\" depart=\"" << k * scenario.epoch_s << "\" departPos=\""
          << edges.pickup_pos << "\">\n"
          << "        <ride from=\"" << from.id << "\" to=\"" << to.id << "\" lines=\"taxi\"/>\n"
          << "    </person>\n";
    }
  out << "</routes>\n";
}

}  // namespace fleetplay
