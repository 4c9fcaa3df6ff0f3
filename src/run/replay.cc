#include "run/replay.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <pugixml.hpp>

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
  auto number = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  // pugixml escapes ids and types (a SUMO id may hold '&' or '"'); numbers as before.
  pugi::xml_document doc;
  pugi::xml_node routes = doc.append_child("routes");
  for (size_t l = 0; l < draw.taxi_nodes.size(); ++l) {
    const GraphEdge& e = g.edge(in_edge[draw.taxi_nodes[l]]);
    pugi::xml_node v = routes.append_child("vehicle");
    v.append_attribute("id") = ("taxi" + std::to_string(l)).c_str();
    v.append_attribute("type") = vtype.c_str();
    v.append_attribute("depart") = "0";
    v.append_child("route").append_attribute("edges") = e.id.c_str();
    pugi::xml_node stop = v.append_child("stop");
    stop.append_attribute("lane") = (e.id + "_0").c_str();
    stop.append_attribute("endPos") = number(parking_position(e)).c_str();
    stop.append_attribute("parking") = "true";
    stop.append_attribute("duration") = "1000000";
  }
  for (size_t k = 0; k < draw.arrivals.size(); ++k)
    for (const Request& r : draw.arrivals[k]) {
      const RideEdges edges = ride_edges(g, r.pickup, r.dropoff, in_edge);
      pugi::xml_node p = routes.append_child("person");
      p.append_attribute("id") = ("req" + std::to_string(r.id)).c_str();
      p.append_attribute("depart") = number(appear_time_s(static_cast<int>(k), scenario.epoch_s)).c_str();
      p.append_attribute("departPos") = number(edges.pickup_pos).c_str();
      pugi::xml_node ride = p.append_child("ride");
      ride.append_attribute("from") = g.edge(edges.pickup_edge).id.c_str();
      ride.append_attribute("to") = g.edge(edges.dropoff_edge).id.c_str();
      ride.append_attribute("lines") = "taxi";
    }
  if (!doc.save_file(path.c_str(), "    ")) throw InputError(path, 0, "cannot write the route file");
}

}  // namespace fleetplay
