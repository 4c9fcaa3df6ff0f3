#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "graph/street_graph.h"
#include "graph/strongly_connected.h"
#include "test_support.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

using testing::grid_graph;

// Breadth-first hop counts from s: the reference for unit-time shortest paths.
std::vector<int> bfs(const StreetGraph& g, int s) {
  std::vector<int> d(g.num_nodes(), -1);
  std::deque<int> q{s};
  d[s] = 0;
  while (!q.empty()) {
    const int v = q.front();
    q.pop_front();
    for (const int32_t* w = g.neighbours_begin(v); w != g.neighbours_end(v); ++w)
      if (d[*w] < 0) d[*w] = d[v] + 1, q.push_back(*w);
  }
  return d;
}

void expect_paths_match_bfs(const StreetGraph& g) {
  for (int s = 0; s < g.num_nodes(); ++s) {
    const std::vector<int> d = bfs(g, s);
    for (int t = 0; t < g.num_nodes(); ++t) {
      ASSERT_EQ(g.distance(s, t), d[t]) << s << "->" << t;
      if (s == t) continue;
      const int h = g.next_hop(s, t);
      ASSERT_GE(g.edge_between(s, h), 0);
      ASSERT_EQ(g.distance(h, t), d[t] - 1);
    }
  }
}

// A tiny SUMO net text: junctions at given points, edges "from to [allow]".
std::string net_xml(const std::vector<std::pair<std::string, std::pair<double, double>>>& junctions,
                    const std::vector<std::tuple<std::string, std::string, std::string>>& edges) {
  std::string x = "<?xml version=\"1.0\"?>\n<net version=\"1.9\">\n"
                  "  <location netOffset=\"0.00,0.00\" projParameter=\"!\"/>\n";
  int k = 0;
  for (const auto& [a, b, allow] : edges) {
    x += "  <edge id=\":internal" + std::to_string(k) + "\" function=\"internal\"><lane id=\":i" + std::to_string(k) +
         "_0\" index=\"0\" speed=\"10\" length=\"5\"/></edge>\n";
    x += "  <edge id=\"" + a + "_" + b + "\" from=\"" + a + "\" to=\"" + b + "\"><lane id=\"" + a + "_" + b +
         "_0\" index=\"0\" speed=\"10\" length=\"100\"" + (allow.empty() ? "" : " allow=\"" + allow + "\"") + "/></edge>\n";
    ++k;
  }
  for (const auto& [id, p] : junctions)
    x += "  <junction id=\"" + id + "\" type=\"priority\" x=\"" + std::to_string(p.first) + "\" y=\"" +
         std::to_string(p.second) + "\"/>\n";
  x += "  <junction id=\":internal_j\" type=\"internal\" x=\"0\" y=\"0\"/>\n</net>\n";
  return x;
}

TEST(StronglyConnected, FindsCyclesAndSinks) {
  int count = 0;
  // 0 <-> 1 -> 2 <-> 3, 4 alone
  const auto c = strongly_connected_components(5, {{0, 1}, {1, 0}, {1, 2}, {2, 3}, {3, 2}}, &count);
  EXPECT_EQ(count, 3);
  EXPECT_EQ(c[0], c[1]);
  EXPECT_EQ(c[2], c[3]);
  EXPECT_NE(c[0], c[2]);
  EXPECT_NE(c[4], c[0]);
}

TEST(StreetGraph, GridShortestPathsEqualBfs) {
  const StreetGraph g = grid_graph(3, 3);
  EXPECT_EQ(g.num_nodes(), 9);
  EXPECT_EQ(g.num_edges(), 24);
  EXPECT_EQ(g.distance(0, 8), 4);
  EXPECT_EQ(g.distance(4, 4), 0);
  EXPECT_EQ(g.next_hop(4, 4), 4);
  expect_paths_match_bfs(g);
}

TEST(StreetGraph, DefaultNetHasThePapersSizeAndKeepsOneWays) {
  const StreetGraph g = load_street_graph(testing::source_dir() + "/nets/downtown.net.xml");
  EXPECT_EQ(g.num_nodes(), 42);
  EXPECT_EQ(g.num_edges(), 125);
  EXPECT_EQ(g.report().dropped_nodes, 0);
  EXPECT_EQ(g.report().components, 1);
  int one_way = 0;
  for (const auto& e : g.edges())
    if (g.edge_between(e.to, e.from) < 0) ++one_way;
  EXPECT_EQ(one_way, 17);
  // Row 1 is one-way eastbound: n1_0 -> n1_1 exists, the reverse does not.
  const int a = g.find_node("n1_0"), b = g.find_node("n1_1");
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  EXPECT_GE(g.edge_between(a, b), 0);
  EXPECT_LT(g.edge_between(b, a), 0);
  EXPECT_EQ(g.distance(a, b), 1);
  EXPECT_GT(g.distance(b, a), 1);
  // SUMO ids and coordinates are kept.
  EXPECT_EQ(g.edge(g.edge_between(a, b)).id, "n1_0_to_n1_1");
  EXPECT_NEAR(g.node(b).x - g.node(a).x, 100.0, 1e-6);
  expect_paths_match_bfs(g);
}

TEST(StreetGraph, NetgenerateGridParses) {
  const std::string dir = testing::temp_dir("netgenerate_grid");
  const auto r = testing::run_command("netgenerate --grid --grid.number=4 --grid.length=100 --no-turnarounds true -o " +
                                      dir + "/grid.net.xml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const StreetGraph g = load_street_graph(dir + "/grid.net.xml");
  EXPECT_EQ(g.num_nodes(), 16);
  EXPECT_EQ(g.num_edges(), 48);  // 24 two-way street segments
  EXPECT_GT(g.report().skipped_internal_edges, 0);
  expect_paths_match_bfs(g);
}

TEST(StreetGraph, FreeFlowEdgeTimesInEpochs) {
  GraphOptions o;
  o.edge_time = EdgeTime::kFreeFlow;
  o.epoch_s = 15;
  const StreetGraph g = load_street_graph(testing::source_dir() + "/nets/downtown.net.xml", o);
  // ~100 m at 13.89 m/s is ~7 s: rounds to 0 epochs of 15 s, kept at the minimum of one.
  for (const auto& e : g.edges()) EXPECT_EQ(e.epochs, 1);
  o.epoch_s = 2;
  const StreetGraph slow = load_street_graph(testing::source_dir() + "/nets/downtown.net.xml", o);
  for (const auto& e : slow.edges()) EXPECT_EQ(e.epochs, std::lround(e.length_m / e.speed_ms / 2));
  EXPECT_GT(slow.distance(0, slow.num_nodes() - 1), g.distance(0, g.num_nodes() - 1));
}

TEST(StreetGraph, MultiEpochNextHopsFollowShortestPaths) {
  GraphOptions o;
  o.edge_time = EdgeTime::kFreeFlow;
  o.epoch_s = 3;
  const StreetGraph g = load_street_graph(testing::source_dir() + "/nets/downtown.net.xml", o);
  for (int s = 0; s < g.num_nodes(); ++s)
    for (int t = 0; t < g.num_nodes(); ++t) {
      if (s == t) continue;
      const int h = g.next_hop(s, t);
      const int e = g.edge_between(s, h);
      ASSERT_GE(e, 0);
      ASSERT_EQ(g.distance(s, t), g.edge(e).epochs + g.distance(h, t));
    }
}

TEST(StreetGraph, NewEdgeTimesRecomputeShortestPaths) {
  StreetGraph g = testing::grid_graph(1, 3);  // 0 - 1 - 2, two-way
  ASSERT_EQ(g.distance(0, 2), 2);
  std::vector<int32_t> epochs(g.num_edges(), 1);
  epochs[g.edge_between(1, 2)] = 5;  // a jam from 1 to 2
  EXPECT_TRUE(g.set_edge_epochs(epochs));
  EXPECT_EQ(g.distance(0, 2), 6);
  EXPECT_EQ(g.distance(2, 0), 2);
  EXPECT_FALSE(g.set_edge_epochs(epochs));
}

TEST(StreetGraph, RespectsAllowAndDisallow) {
  EXPECT_TRUE(lane_permits(nullptr, nullptr, "taxi"));
  EXPECT_TRUE(lane_permits("passenger taxi", nullptr, "taxi"));
  EXPECT_FALSE(lane_permits("pedestrian bicycle", nullptr, "taxi"));
  EXPECT_TRUE(lane_permits("all", nullptr, "taxi"));
  EXPECT_FALSE(lane_permits(nullptr, "all", "taxi"));
  EXPECT_FALSE(lane_permits(nullptr, "taxi bus", "taxi"));
  EXPECT_TRUE(lane_permits(nullptr, "pedestrian", "taxi"));
  const std::string xml = net_xml({{"a", {0, 0}}, {"b", {100, 0}}, {"c", {200, 0}}},
                                  {{"a", "b", ""}, {"b", "a", ""}, {"b", "c", "pedestrian"}, {"c", "b", "pedestrian"}});
  const StreetGraph g(parse_sumo_net(xml, "mem.net.xml"), GraphOptions{});
  EXPECT_EQ(g.num_nodes(), 2);
  EXPECT_EQ(g.num_edges(), 2);
  EXPECT_EQ(g.report().skipped_forbidden_edges, 2);
  EXPECT_EQ(g.report().isolated_junctions, 1);
}

TEST(StreetGraph, RestrictsToLargestComponentAndReports) {
  // A 2x2 ring a-b-c-d plus a one-way dead end d -> e.
  const std::string xml = net_xml(
      {{"a", {0, 0}}, {"b", {100, 0}}, {"c", {100, 100}}, {"d", {0, 100}}, {"e", {0, 200}}},
      {{"a", "b", ""}, {"b", "c", ""}, {"c", "d", ""}, {"d", "a", ""}, {"d", "e", ""}});
  const StreetGraph g(parse_sumo_net(xml, "mem.net.xml"), GraphOptions{});
  EXPECT_EQ(g.num_nodes(), 4);
  EXPECT_EQ(g.num_edges(), 4);
  EXPECT_EQ(g.report().components, 2);
  EXPECT_EQ(g.report().dropped_nodes, 1);
  EXPECT_EQ(g.report().dropped_edges, 1);
  EXPECT_EQ(g.find_node("e"), -1);
  EXPECT_EQ(g.distance(g.find_node("b"), g.find_node("a")), 3);  // one-way ring
}

TEST(StreetGraph, NearestNode) {
  const StreetGraph g = grid_graph(3, 3);
  double d = 0;
  EXPECT_EQ(g.nearest_node(0, 0, &d), 0);
  EXPECT_NEAR(d, 0, 1e-9);
  EXPECT_EQ(g.nearest_node(190, 110, &d), 5);  // node (r=1, c=2) at (200, 100)
  EXPECT_NEAR(d, std::hypot(10, 10), 1e-9);
  EXPECT_EQ(g.nearest_node(-500, 1000), 6);    // far outside, top-left corner
  // Matches a linear scan everywhere on a sample of points.
  for (double x = -120; x <= 320; x += 37)
    for (double y = -90; y <= 310; y += 41) {
      int best = 0;
      for (int i = 1; i < g.num_nodes(); ++i)
        if (std::hypot(g.node(i).x - x, g.node(i).y - y) < std::hypot(g.node(best).x - x, g.node(best).y - y)) best = i;
      EXPECT_EQ(g.nearest_node(x, y), best) << x << "," << y;
    }
}

TEST(StreetGraphErrors, MissingFileNamesIt) {
  try {
    load_street_graph("/nonexistent/x.net.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.net.xml"), std::string::npos);
  }
}

TEST(StreetGraphErrors, TruncatedXmlNamesTheLine) {
  std::string xml = testing::read_file(testing::source_dir() + "/nets/downtown.net.xml");
  xml.resize(xml.size() / 2);
  try {
    parse_sumo_net(xml, "half.net.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("half.net.xml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("well-formed"), std::string::npos) << e.what();
  }
}

TEST(StreetGraphErrors, NoDrivableEdge) {
  const std::string xml = net_xml({{"a", {0, 0}}, {"b", {100, 0}}}, {{"a", "b", "pedestrian"}, {"b", "a", "pedestrian"}});
  EXPECT_THROW(StreetGraph(parse_sumo_net(xml, "walk.net.xml"), GraphOptions{}), InputError);
}

TEST(StreetGraphErrors, DisconnectedNet) {
  // Two separate two-way pairs: the largest component keeps only half the junctions... and
  // three pairs keep a third, below the 50% threshold.
  const std::string xml = net_xml({{"a", {0, 0}}, {"b", {100, 0}}, {"c", {500, 0}}, {"d", {600, 0}}, {"e", {900, 0}}, {"f", {1000, 0}}},
                                  {{"a", "b", ""}, {"b", "a", ""}, {"c", "d", ""}, {"d", "c", ""}, {"e", "f", ""}, {"f", "e", ""}});
  try {
    StreetGraph(parse_sumo_net(xml, "islands.net.xml"), GraphOptions{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("disconnected"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// Found by fuzzing (fuzz_sumo_net): a junction at y = 5.6e45 overflowed the spatial index's
// int cell count (undefined behaviour). Coordinates beyond 1e8 m are now refused with the line.
TEST(StreetGraphErrors, CoordinatesOutsideAnyCityNameTheLine) {
  for (const std::string bad : {"5.6e45", "nan", "inf"}) {
    std::string xml = net_xml({{"a", {0, 0}}, {"b", {100, 0}}}, {{"a", "b", ""}, {"b", "a", ""}});
    const std::string at = "y=\"0.000000\"";
    xml.replace(xml.find(at), at.size(), "y=\"" + bad + "\"");
    try {
      parse_sumo_net(xml, "far.net.xml");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("far.net.xml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos) << e.what();
    }
  }
}

// A long thin map (junctions 1e7 m apart in x, none apart in y) keeps a small spatial grid
// and still finds the nearest node.
TEST(StreetGraph, FarApartJunctionsGetABoundedSpatialIndex) {
  const std::string xml =
      net_xml({{"a", {0, 0}}, {"b", {1e7, 0}}, {"c", {2e7, 0}}}, {{"a", "b", ""}, {"b", "a", ""}, {"b", "c", ""}, {"c", "b", ""}});
  const StreetGraph g(parse_sumo_net(xml, "thin.net.xml"), GraphOptions{});
  EXPECT_EQ(g.nearest_node(1.1e7, 5), 1);
  EXPECT_EQ(g.nearest_node(1.9e7, -5), 2);
}

}  // namespace
}  // namespace fleetplay
