// Importing real data: OSM maps, cabspotting traces, per-hour demand. Tests that read
// ../shared/data skip with a message where it is absent.
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>

#include "demand/cabspotting.h"
#include "demand/hourly_demand.h"
#include "graph/map_import.h"
#include "graph/projection.h"
#include "run/replay.h"
#include "test_support.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {
namespace fs = std::filesystem;

std::string osm_dir() { return testing::shared_dir() + "/data/osm"; }
std::string cab_dir() { return testing::shared_dir() + "/data/cabspotting"; }
#define REQUIRE_SHARED_DATA()                                                                 \
  if (!fs::exists(osm_dir() + "/sf_south_2014.osm") || !fs::is_directory(cab_dir()))          \
  GTEST_SKIP() << "the San Francisco data is not at " << testing::shared_dir() << "/data"

TEST(Projection, MatchesNetconvertOnARealJunction) {
  // OSM node 1130284621 and the junction netconvert made of it in sf_south_2014.osm.
  NetLocation loc;
  loc.offset_x = -548790.62, loc.offset_y = -4176118.13;
  loc.proj = "+proj=utm +zone=10 +ellps=WGS84 +datum=WGS84 +units=m +no_defs";
  const NetProjection p(loc);
  ASSERT_TRUE(p.georeferenced());
  double x, y;
  p.to_net(-122.3954480, 37.7508090, &x, &y);
  EXPECT_NEAR(x, 4466.79, 0.02);
  EXPECT_NEAR(y, 2221.23, 0.02);
  NetLocation none;
  none.proj = "!";
  EXPECT_FALSE(NetProjection(none).georeferenced());
}

// A georeferenced 2x2 square of junctions 200 m apart around a chosen lon/lat.
struct GeoSquare {
  static constexpr double lon0 = -122.42, lat0 = 37.76;
  double e0, n0;
  std::string xml;
  GeoSquare() {
    wgs84_to_utm(lon0, lat0, 10, false, &e0, &n0);
    // netOffset = -(e0, n0): the square's corner is at net (0, 0).
    xml = "<net>\n<location netOffset=\"" + std::to_string(-e0) + "," + std::to_string(-n0) +
          "\" projParameter=\"+proj=utm +zone=10 +ellps=WGS84 +datum=WGS84 +units=m +no_defs\"/>\n";
    const char* names[4] = {"a", "b", "c", "d"};
    const double xs[4] = {0, 200, 200, 0}, ys[4] = {0, 0, 200, 200};
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      for (auto [u, v] : {std::make_pair(i, j), std::make_pair(j, i)})
        xml += std::string("<edge id=\"") + names[u] + names[v] + "\" from=\"" + names[u] + "\" to=\"" + names[v] +
               "\"><lane id=\"" + names[u] + names[v] + "_0\" speed=\"10\" length=\"200\"/></edge>\n";
    }
    for (int i = 0; i < 4; ++i)
      xml += std::string("<junction id=\"") + names[i] + "\" x=\"" + std::to_string(xs[i]) + "\" y=\"" +
             std::to_string(ys[i]) + "\"/>\n";
    xml += "</net>\n";
  }
  // lat/lon about `dx`, `dy` metres east/north of junction a (good to a metre here).
  static std::string point(double dx, double dy, int occupied, long time) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.6f %.6f %d %ld\n", lat0 + dy / 111000.0, lon0 + dx / 87900.0, occupied, time);
    return buf;
  }
};

TEST(CabspottingImport, HandWrittenTracesGiveExactlyTheExpectedTrips) {
  const GeoSquare sq;
  const StreetGraph g(parse_sumo_net(sq.xml, "square.net.xml"), GraphOptions{});
  ASSERT_EQ(g.num_nodes(), 4);
  const NetProjection proj(g.location());
  const std::string dir = testing::temp_dir("cabspotting");
  // Cab 1, plain, newest first: free at a, picked up at a (t=1000), dropped at c (t=1300),
  // with a garbage line, a short line and one from outside the planet in between.
  const std::string cab1 = GeoSquare::point(205, 195, 0, 1400) + GeoSquare::point(200, 200, 0, 1300) +
                           "37.76 -122.42 garbage 1250\n" + GeoSquare::point(100, 100, 1, 1200) +
                           "37.76 -122.42 1\n" + "95.0 -122.42 1 1150\n" + GeoSquare::point(2, 3, 1, 1000) +
                           GeoSquare::point(0, 0, 0, 900);
  testing::write_file(dir + "/new_cabone.txt", cab1);
  // Cab 2, gzip, oldest first: picked up at b (t=500), dropped 5 km away (outside the map,
  // t=700), a line whose time goes backwards, then a trip entirely outside the map.
  const std::string cab2 = GeoSquare::point(0, -1000, 0, 400) + GeoSquare::point(198, 1, 1, 500) +
                           GeoSquare::point(3000, 0, 1, 600) + GeoSquare::point(5000, 0, 0, 700) +
                           GeoSquare::point(5000, 0, 0, 650) + GeoSquare::point(6000, 0, 1, 800) +
                           GeoSquare::point(7000, 0, 0, 900);
  gzFile f = gzopen((dir + "/new_cabtwo.txt.gz").c_str(), "wb");
  gzwrite(f, cab2.data(), static_cast<unsigned>(cab2.size()));
  gzclose(f);
  testing::write_file(dir + "/_cabs.txt", "<cab id=\"cabone\"/>\n");  // not a trace: ignored

  TripImportOptions o;
  o.dir = dir;
  o.max_distance_m = 50;
  TripImportReport r;
  const std::vector<Trip> trips = import_cabspotting(g, proj, o, &r);
  EXPECT_EQ(r.files, 2);
  EXPECT_EQ(r.bad_fields, 1);
  EXPECT_EQ(r.bad_numbers, 1);
  EXPECT_EQ(r.bad_coordinates, 1);
  EXPECT_EQ(r.time_backwards, 1);
  ASSERT_EQ(r.examples.size(), 4u);
  bool named = false;
  for (const auto& e : r.examples) named = named || e.find("new_cabone.txt:3: ") != std::string::npos;
  EXPECT_TRUE(named) << r.examples[0];
  EXPECT_EQ(r.trips, 3);
  EXPECT_EQ(r.in_map, 2);
  EXPECT_EQ(r.both_ends, 1);
  EXPECT_EQ(r.pickup_only, 1);
  ASSERT_EQ(trips.size(), 2u);
  // Sorted by request time: cab 2's trip (t=500) first.
  EXPECT_EQ(trips[0].request_time_s, 500);
  EXPECT_EQ(trips[0].dropoff_time_s, 700);
  EXPECT_EQ(trips[0].pickup_node, g.find_node("b"));
  EXPECT_EQ(trips[0].dropoff_node, -1);
  EXPECT_EQ(trips[1].request_time_s, 1000);
  EXPECT_EQ(trips[1].dropoff_time_s, 1300);
  EXPECT_EQ(trips[1].pickup_node, g.find_node("a"));
  EXPECT_EQ(trips[1].dropoff_node, g.find_node("c"));
  // trips.csv round trip.
  write_trips_csv(dir + "/trips.csv", trips);
  const auto back = read_trips_csv(dir + "/trips.csv", g.num_nodes());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].dropoff_node, trips[1].dropoff_node);
  EXPECT_THROW(read_trips_csv(dir + "/trips.csv", 2), InputError);  // nodes of another net
}

TEST(Replay, TripsInTheWindowBecomeRequestsAndOffMapDropoffsTheNearestNode) {
  const GeoSquare sq;
  Scenario sc;
  sc.graph = std::make_shared<StreetGraph>(parse_sumo_net(sq.xml, "square.net.xml"), GraphOptions{});
  sc.model = std::make_shared<PlanningModel>(*sc.graph);
  sc.taxis = 2;
  sc.horizon = 10;
  sc.epoch_s = 60;
  sc.demands.push_back(synthetic_demand(*sc.graph, 1, 60, 6, "any"));
  const StreetGraph& g = *sc.graph;
  std::vector<Trip> trips(4);
  trips[0].request_time_s = 1000 + 130, trips[0].pickup_node = 0, trips[0].dropoff_node = 2;  // epoch 2
  trips[1].request_time_s = 1000 + 10, trips[1].pickup_node = 1, trips[1].dropoff_node = -1;  // epoch 0, leaves
  trips[1].dropoff_lat = GeoSquare::lat0 + 5000 / 111000.0, trips[1].dropoff_lon = GeoSquare::lon0 + 150 / 87900.0;
  trips[2].request_time_s = 1000 + 700, trips[2].pickup_node = 0;  // after the window
  trips[3].request_time_s = 1000 + 20, trips[3].pickup_node = -1, trips[3].dropoff_node = 3;  // only ends here
  const EpisodeDraw d = replay_draw(sc, trips, 1000, 7);
  ASSERT_EQ(d.taxi_nodes.size(), 2u);
  ASSERT_EQ(d.arrivals[0].size(), 1u);
  EXPECT_EQ(d.arrivals[0][0].pickup, 1);
  EXPECT_EQ(d.arrivals[0][0].dropoff, g.find_node("c"));  // 5 km north of b, nearest is c (200,200)
  EXPECT_EQ(d.arrivals[0][0].id, 0);
  ASSERT_EQ(d.arrivals[2].size(), 1u);
  EXPECT_EQ(d.arrivals[2][0].id, 1);
  int total = 0;
  for (const auto& step : d.arrivals) total += static_cast<int>(step.size());
  EXPECT_EQ(total, 2);
}

TEST(CabspottingImport, NeedsAGeoreferencedNet) {
  const StreetGraph g = load_street_graph(testing::source_dir() + "/nets/downtown.net.xml");
  TripImportOptions o;
  o.dir = testing::temp_dir("cab_nogeo");
  EXPECT_THROW(import_cabspotting(g, NetProjection(g.location()), o, nullptr), InputError);
}

// The sf-mission-small cut (tools/build_sf_scenarios.sh) into `dir`.
MapImportOptions mission_cut(const std::string& dir) {
  MapImportOptions o;
  o.osm_path = osm_dir() + "/sf_south_2014.osm";
  o.out_path = dir + "/small.net.xml";
  o.box = parse_geo_box("-122.4228,37.7572,-122.4152,37.7632");
  return o;
}

TEST(MapImport, BoxOfTheMissionGivesAStronglyConnectedGraph) {
  REQUIRE_SHARED_DATA();
  const MapImportOptions o = mission_cut(testing::temp_dir("import_map"));
  const MapImportReport r = import_map(o);
  EXPECT_GE(r.nodes, 30);
  EXPECT_LE(r.nodes, 80);
  EXPECT_GE(r.edges, 2 * r.nodes);
  const StreetGraph g = load_street_graph(o.out_path);
  EXPECT_EQ(g.report().components, 1);  // written net = its largest strongly connected component
  EXPECT_EQ(g.num_nodes(), r.nodes);
  EXPECT_TRUE(NetProjection(g.location()).georeferenced());
  for (int i = 0; i < g.num_nodes(); ++i)
    for (int j = 0; j < g.num_nodes(); ++j) ASSERT_LT(g.distance(i, j), StreetGraph::kUnreachable);
}

TEST(MapImport, ClearErrors) {
  REQUIRE_SHARED_DATA();
  const std::string dir = testing::temp_dir("import_map_errors");
  MapImportOptions o;
  o.osm_path = osm_dir() + "/sf_mission_sample_2014.osm";
  o.out_path = dir + "/x.net.xml";
  o.box = parse_geo_box("2.29,48.85,2.30,48.86");  // Paris
  try {
    import_map(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the data"), std::string::npos) << e.what();
  }
  o.box = parse_geo_box("-122.40665,37.74870,-122.40660,37.74875");  // a few metres: no street
  EXPECT_THROW(import_map(o), InputError);
  o.box = parse_geo_box("-122.42,37.75,-122.40,37.76");
  o.netconvert = "/nonexistent/netconvert";
  try {
    import_map(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("netconvert"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_geo_box("1,2,3"), InputError);
  EXPECT_THROW(parse_geo_box("3,2,1,4"), InputError);
  EXPECT_THROW(parse_geo_box("-200,2,3,4"), InputError);
}

TEST(HourlyDemand, MissionRatesArePlausibleAndVaryOverTheDay) {
  REQUIRE_SHARED_DATA();
  const MapImportOptions mo = mission_cut(testing::temp_dir("hourly_demand"));
  import_map(mo);
  const StreetGraph g = load_street_graph(mo.out_path);
  TripImportOptions o;
  o.dir = cab_dir();
  TripImportReport r;
  const auto trips = import_cabspotting(g, NetProjection(g.location()), o, &r);
  EXPECT_EQ(r.files, 537);
  EXPECT_GT(r.lines, 11000000);
  EXPECT_GT(r.trips, 400000);
  // Only a few percent of the pickups in the cut also end in it (Sec. IV-B).
  EXPECT_LT(r.both_ends, r.pickup_only / 5);
  int days = 0;
  const auto hourly = estimate_hourly(trips, g.num_nodes(), DemandEstimateOptions{}, &days);
  ASSERT_EQ(hourly.size(), 24u);
  EXPECT_GE(days, 24);
  double lo = 1e9, hi = 0;
  for (const auto& m : hourly) {
    EXPECT_GT(m.requests_per_hour(), 0);
    EXPECT_LT(m.requests_per_hour(), 200);
    lo = std::min(lo, m.requests_per_hour());
    hi = std::max(hi, m.requests_per_hour());
  }
  EXPECT_GT(hi, 3 * lo);  // night life against early morning
  const auto chosen = representative_hours(hourly, {3, 9, 25});
  EXPECT_LT(hourly[chosen[0]].requests_per_hour(), hourly[chosen[1]].requests_per_hour());
  EXPECT_LT(hourly[chosen[1]].requests_per_hour(), hourly[chosen[2]].requests_per_hour());
  // A "current" model of one hour of one day.
  const DemandModel current = estimate_current(trips, g.num_nodes(), "2008-05-20", 22, DemandEstimateOptions{});
  EXPECT_GT(current.requests_per_hour(), 0);
}

}  // namespace
}  // namespace fleetplay
