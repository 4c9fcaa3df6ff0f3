// Turn-aware planning (GraphOptions::turns) on hand-checked nets: a forbidden left turn
// makes the way longer, minor links cost SUMO's yielding penalty, internal-junction chains
// add up, and streets SUMO cannot drive around from are reported and avoided.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "demand/demand_model.h"
#include "graph/street_graph.h"
#include "graph/turn_graph.h"
#include "model/planning_model.h"
#include "policy/greedy.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

struct Lane {
  double length_m, speed_ms;
};
struct Turn {
  std::string from, to;  // edge ids
  std::vector<Lane> via;  // internal lanes in order (an internal-junction chain when two)
  char state = 'M';
};

// A net of 100 m, 10 m/s two-way streets "a_b" between the named junctions, with exactly the
// given turns.
std::string turn_net(const std::vector<std::pair<std::string, double>>& junctions_x,
                     const std::vector<std::pair<std::string, std::string>>& streets, const std::vector<Turn>& turns) {
  std::string x = "<net version=\"1.9\">\n";
  int k = 0;
  std::string connections;
  for (const Turn& t : turns) {
    std::string from = t.from, from_lane = "0";
    for (size_t h = 0; h < t.via.size(); ++h) {
      const std::string edge = ":v" + std::to_string(k++);
      x += "  <edge id=\"" + edge + "\" function=\"internal\"><lane id=\"" + edge + "_0\" index=\"0\" speed=\"" +
           std::to_string(t.via[h].speed_ms) + "\" length=\"" + std::to_string(t.via[h].length_m) + "\"/></edge>\n";
      connections += "  <connection from=\"" + from + "\" to=\"" + t.to + "\" fromLane=\"" + from_lane +
                     "\" toLane=\"0\" via=\"" + edge + "_0\" state=\"" + t.state + "\"/>\n";
      from = edge;
    }
    connections += "  <connection from=\"" + from + "\" to=\"" + t.to + "\" fromLane=\"0\" toLane=\"0\" state=\"" +
                   t.state + "\"/>\n";
  }
  for (const auto& [a, b] : streets)
    for (const auto& [p, q] : {std::make_pair(a, b), std::make_pair(b, a)})
      x += "  <edge id=\"" + p + "_" + q + "\" from=\"" + p + "\" to=\"" + q + "\"><lane id=\"" + p + "_" + q +
           "_0\" index=\"0\" speed=\"10\" length=\"100\"/></edge>\n";
  for (const auto& [id, px] : junctions_x)
    x += "  <junction id=\"" + id + "\" type=\"priority\" x=\"" + std::to_string(px) + "\" y=\"" +
         std::to_string(id == "n" ? 100.0 : 0.0) + "\"/>\n";
  return x + connections + "</net>\n";
}

// w - c - e on a line, n above c. At c the left turn w->n is forbidden; e->n is a minor
// right turn; n->e passes an internal junction (two internal lanes, both minor).
std::string t_junction(bool dead_end_x = false) {
  std::vector<std::pair<std::string, double>> junctions = {{"w", 0}, {"c", 100}, {"e", 200}, {"n", 100}};
  std::vector<std::pair<std::string, std::string>> streets = {{"w", "c"}, {"c", "e"}, {"c", "n"}};
  std::vector<Turn> turns = {
      {"w_c", "c_e", {{10, 10}}},          // straight, 1 s
      {"e_c", "c_w", {{10, 10}}},          // straight, 1 s
      {"e_c", "c_n", {{2, 5}}, 'm'},       // minor right: 0.4 s + 1.5 s
      {"n_c", "c_w", {{10, 10}}},          // 1 s
      {"n_c", "c_e", {{5, 5}, {5, 5}}, 'm'},  // two minor internal lanes: 2 x (1 s + 1.5 s)
      {"c_w", "w_c", {{10, 10}}},          // u-turns at the ends, 1 s
      {"c_e", "e_c", {{10, 10}}},
      {"c_n", "n_c", {{10, 10}}},
  };
  if (dead_end_x) {
    // x beyond e: a street in and out, but no u-turn at x and nothing turns into x_e.
    junctions.push_back({"x", 300});
    streets.push_back({"e", "x"});
    turns.push_back({"c_e", "e_x", {{10, 10}}});
  }
  return turn_net(junctions, streets, turns);
}

GraphOptions turn_options(bool turns = true) {
  GraphOptions o;
  o.edge_time = EdgeTime::kFreeFlow;
  o.epoch_s = 1;
  o.turns = turns;
  return o;
}

TEST(TurnGraph, ReadsConnectionsWithPassageTimes) {
  const SumoNet net = parse_sumo_net(t_junction(), "t.net.xml");
  ASSERT_EQ(net.connections.size(), 8u);
  auto passage = [&](const std::string& from, const std::string& to) {
    for (const NetConnection& c : net.connections)
      if (net.edges[c.from_edge].id == from && net.edges[c.to_edge].id == to) return c.passage_s;
    return -1.0;
  };
  EXPECT_DOUBLE_EQ(passage("w_c", "c_e"), 1.0);
  EXPECT_DOUBLE_EQ(passage("e_c", "c_n"), 0.4 + 1.5);
  EXPECT_DOUBLE_EQ(passage("n_c", "c_e"), 2 * (1.0 + 1.5));
  EXPECT_DOUBLE_EQ(passage("w_c", "c_n"), -1.0);  // forbidden
}

// The T junction with a traffic light at c over the straight turns: w_c -> c_e (link 0) is
// green 40 s, yellow 5 s, red 45 s; e_c -> c_w (link 1) red 20 s, green 50 s, red 20 s (one
// red span of 40 s across the cycle's end).
std::string signalled_t_junction(bool second_program = false) {
  std::string xml = t_junction();
  for (const auto& [from, link] : {std::make_pair("w_c", "0"), std::make_pair("e_c", "1")}) {
    const std::string at = std::string("<connection from=\"") + from + "\" to=\"c_";
    const size_t k = xml.find(at);
    xml.insert(xml.find("state=", k), std::string("tl=\"c\" linkIndex=\"") + link + "\" ");
  }
  const std::string logic =
      "  <tlLogic id=\"c\" type=\"static\" programID=\"0\" offset=\"0\">\n"
      "    <phase duration=\"20\" state=\"Gr\"/>\n    <phase duration=\"20\" state=\"GG\"/>\n"
      "    <phase duration=\"5\" state=\"yG\"/>\n    <phase duration=\"25\" state=\"rG\"/>\n"
      "    <phase duration=\"20\" state=\"rr\"/>\n  </tlLogic>\n";
  const std::string other =
      "  <tlLogic id=\"c\" type=\"static\" programID=\"other\" offset=\"0\">\n"
      "    <phase duration=\"1\" state=\"rr\"/>\n  </tlLogic>\n";
  xml.insert(xml.find("  <junction"), second_program ? logic + other : logic);
  return xml;
}

// The mean wait of a vehicle arriving at a random time: sum over red spans d^2 / (2 C).
TEST(TurnGraph, TrafficLightsCostTheirMeanWaitWhenAsked) {
  const SumoNet net = parse_sumo_net(signalled_t_junction(), "t.net.xml");
  auto signal = [&](const std::string& from, const std::string& to) {
    for (const NetConnection& c : net.connections)
      if (net.edges[c.from_edge].id == from && net.edges[c.to_edge].id == to) return c.signal_s;
    return -1.0;
  };
  EXPECT_EQ(net.signalled_connections, 2);
  EXPECT_NEAR(signal("w_c", "c_e"), 50.0 * 50.0 / (2 * 90), 1e-9);  // yellow and red: 50 s
  EXPECT_NEAR(signal("e_c", "c_w"), 40.0 * 40.0 / (2 * 90), 1e-9);  // 20 s at the end + 20 s at the start
  EXPECT_DOUBLE_EQ(signal("e_c", "c_n"), 0.0);  // no light
  GraphOptions with = turn_options();
  with.signal_delays = true;
  const StreetGraph plain(parse_sumo_net(signalled_t_junction(), "t.net.xml"), turn_options());
  const StreetGraph signalled(parse_sumo_net(signalled_t_junction(), "t.net.xml"), with);
  const int gw = plain.find_node("w"), ge = plain.find_node("e");
  // From the end of c_w: u-turn (1) + w_c (10) + straight through the light (1) + c_e (10).
  EXPECT_NEAR(plain.travel_s(gw, ge), 22.0, 1e-9);
  EXPECT_NEAR(signalled.travel_s(gw, ge), 22.0 + 2500.0 / 180, 1e-9);
  EXPECT_NEAR(signalled.travel_s(ge, gw), 22.0 + 1600.0 / 180, 1e-9);
  EXPECT_EQ(signalled.report().signalled_turns, 2);
}

// SUMO runs the program loaded last for each light (checked with SUMO 1.15's TraCI: a second
// program in the net, or one in an additional file, is the one running): the net's second
// program, then an additional file's, replace the first.
TEST(TurnGraph, TheTrafficLightProgramLoadedLastIsTheOnePlanned) {
  auto signal = [](const SumoNet& net, const std::string& from) {
    for (const NetConnection& c : net.connections)
      if (net.edges[c.from_edge].id == from && c.signal_s > 0) return c.signal_s;
    return -1.0;
  };
  const SumoNet two = parse_sumo_net(signalled_t_junction(true), "t.net.xml");
  EXPECT_NEAR(signal(two, "w_c"), 0.5, 1e-9);  // "other": red for its whole 1-s cycle
  EXPECT_EQ(two.replaced_programs, 0);         // counts only programs of later files
  const XmlText utopia{"tls.add.xml",
                       "<add>\n  <tlLogic id=\"c\" type=\"static\" programID=\"utopia\" offset=\"0\">\n"
                       "    <phase duration=\"30\" state=\"Gr\"/>\n    <phase duration=\"10\" state=\"rG\"/>\n"
                       "  </tlLogic>\n  <tlLogic id=\"elsewhere\" programID=\"x\"><phase duration=\"5\" state=\"r\"/></tlLogic>\n"
                       "</add>\n"};
  const SumoNet net = parse_sumo_net(signalled_t_junction(), "t.net.xml", "taxi", {utopia});
  EXPECT_EQ(net.replaced_programs, 1);  // a light the net lacks replaces nothing
  EXPECT_EQ(net.signalled_connections, 2);
  EXPECT_NEAR(signal(net, "w_c"), 10.0 * 10.0 / (2 * 40), 1e-9);  // link 0 red for 10 s of 40
  EXPECT_NEAR(signal(net, "e_c"), 30.0 * 30.0 / (2 * 40), 1e-9);  // link 1 red for 30 s of 40
  try {
    parse_sumo_net(signalled_t_junction(), "t.net.xml", "taxi", {XmlText{"bad.add.xml", "<add>\n<tlLogic id=\"c\">\n"}});
    FAIL() << "a malformed additional file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.add.xml"), std::string::npos) << e.what();
  }
}

TEST(TurnGraph, ForbiddenLeftTurnMakesTheWayLonger) {
  const StreetGraph g(parse_sumo_net(t_junction(), "t.net.xml"), turn_options());
  ASSERT_TRUE(g.turn_aware());
  const int w = g.find_node("w"), n = g.find_node("n"), e = g.find_node("e");
  EXPECT_EQ(g.edge(g.parking_edge(w)).id, "c_w");
  // From the end of c_w: u-turn (1) + w_c (10), straight (1) + c_e (10), u-turn at e (1) +
  // e_c (10), minor right (1.9) + c_n (10).
  EXPECT_NEAR(g.travel_s(w, n), 44.9, 1e-9);
  EXPECT_EQ(g.distance(w, n), 45);
  EXPECT_TRUE(g.turn_routed(w, n));
  // From the end of c_n: u-turn (1) + n_c (10), the internal-junction chain (5) + c_e (10).
  EXPECT_NEAR(g.travel_s(n, e), 26.0, 1e-9);
  EXPECT_NEAR(g.travel_s(n, w), 22.0, 1e-9);
  EXPECT_EQ(g.report().pairs_without_turn_route, 0);
  // Next hops chain into a path to the target from every junction.
  for (int i = 0; i < g.num_nodes(); ++i)
    for (int j = 0; j < g.num_nodes(); ++j) {
      int v = i, steps = 0;
      while (v != j && steps++ < g.num_nodes()) v = g.next_hop(v, j);
      EXPECT_EQ(v, j) << i << "->" << j;
    }
  // The street graph alone: w -> c -> n is two streets.
  const StreetGraph plain(parse_sumo_net(t_junction(), "t.net.xml"), turn_options(false));
  EXPECT_FALSE(plain.turn_aware());
  EXPECT_EQ(plain.distance(w, n), 20);
  EXPECT_NEAR(plain.travel_s(w, n), 20.0, 1e-9);
}

TEST(TurnGraph, StreetsSumoCannotDriveAroundFromAreReportedAndAvoided) {
  const StreetGraph g(parse_sumo_net(t_junction(true), "t.net.xml"), turn_options());
  ASSERT_EQ(g.num_nodes(), 5);  // x has a street in and one out: the street graph keeps it
  const int x = g.find_node("x"), e = g.find_node("e"), w = g.find_node("w");
  EXPECT_EQ(g.report().streets_outside_turns, 2);  // e_x (no way back) and x_e (no way on)
  EXPECT_EQ(g.report().pairs_without_turn_route, 8);  // from x and into x
  EXPECT_FALSE(g.turn_routed(w, x));
  EXPECT_FALSE(g.turn_routed(x, w));
  EXPECT_EQ(g.edge(g.edge_between(e, x)).epochs, StreetGraph::kOutsideTurnsEpochs);
  EXPECT_NE(g.next_hop(w, e), x);
  EXPECT_TRUE(g.turn_routed(w, e));
  // No move leads into it, whatever street a taxi came by (SUMO removed taxis sent there).
  for (int k = 0; k < g.out_degree(e); ++k)
    if (g.neighbour(e, k) == x) {
      EXPECT_FALSE(g.may_take(-1, e, k));
      EXPECT_FALSE(g.may_take(g.edge_between(g.find_node("c"), e), e, k));
    }
  EXPECT_EQ(g.next_hop_after(-1, e, x), g.find_node("c"));  // the one street it may take
  // From the dead end itself no move is permitted: the policies stay.
  State stuck = initial_state({x});
  stuck.agents[0].street = g.edge_between(e, x);
  EXPECT_EQ(g.next_hop_after(stuck.agents[0].street, x, w), -1);
  EXPECT_EQ(move_toward(g, stuck.agents[0], w), Control::stay());
}

// SUMO rejects a request at a junction the fleet cannot stop at and drive on from; the
// synthetic demand (the Bologna configs use it) places none there.
TEST(TurnGraph, SyntheticDemandPlacesNoRequestWhereNoTaxiCanServeIt) {
  const StreetGraph g(parse_sumo_net(t_junction(true), "t.net.xml"), turn_options());
  const int x = g.find_node("x");
  for (int v = 0; v < g.num_nodes(); ++v) EXPECT_EQ(g.servable(v), v != x) << g.node(v).id;
  // x lies furthest east, so the dropoff "station" bump would be on it.
  const DemandModel d = synthetic_demand(g, 60, 60, 8, "high");
  EXPECT_EQ(d.pickup.probabilities()[x], 0.0);
  EXPECT_EQ(d.dropoff.probabilities()[x], 0.0);
  double total = 0;
  for (double p : d.dropoff.probabilities()) total += p;
  EXPECT_NEAR(total, 1.0, 1e-12);
  const StreetGraph plain(parse_sumo_net(t_junction(true), "t.net.xml"), turn_options(false));
  for (int v = 0; v < plain.num_nodes(); ++v) EXPECT_TRUE(plain.servable(v));
}

TEST(TurnGraph, NewStreetTimesRecomputeTheDistances) {
  StreetGraph g(parse_sumo_net(t_junction(), "t.net.xml"), turn_options());
  const int w = g.find_node("w"), n = g.find_node("n");
  std::vector<double> seconds(g.timed_streets().size(), 10.0);
  EXPECT_FALSE(g.set_street_seconds(seconds));  // the free-flow times again
  for (size_t f = 0; f < seconds.size(); ++f)
    if (g.timed_streets()[f] == "c_n") seconds[f] = 30;
  EXPECT_TRUE(g.set_street_seconds(seconds));
  EXPECT_NEAR(g.travel_s(w, n), 64.9, 1e-9);
  EXPECT_THROW(g.set_street_seconds({1.0}), std::invalid_argument);
}

TEST(TurnGraph, LargestComponentOfStreets) {
  const SumoNet net = parse_sumo_net(t_junction(true), "t.net.xml");
  const TurnGraph turns(net);
  const std::vector<char> kept = turns.largest_component();
  for (size_t f = 0; f < net.edges.size(); ++f)
    EXPECT_EQ(kept[f], net.edges[f].id != "e_x" && net.edges[f].id != "x_e") << net.edges[f].id;
}

TEST(TurnGraphErrors, BadConnectionsNameTheLine) {
  std::string xml = t_junction();
  const std::string good = "from=\"w_c\" to=\"c_e\" fromLane=\"0\"";
  xml.replace(xml.find(good), good.size(), "from=\"w_c\" to=\"c_e\" fromLane=\"3\"");
  try {
    parse_sumo_net(xml, "t.net.xml");
    FAIL() << "a lane the edge lacks was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.net.xml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a lane of edge 'w_c'"), std::string::npos) << e.what();
  }
  xml = t_junction();
  xml.replace(xml.find("via=\":v0_0\""), 11, "via=\":zz_0\"");
  EXPECT_THROW(parse_sumo_net(xml, "t.net.xml"), InputError);
}


// The planning state is the junction; the street a taxi came by decides which moves SUMO can
// drive from there without a detour around the block (world sumo measured 20-36 km of such
// detours an hour on Bologna before moves were checked against it).
TEST(TurnGraph, AMoveIsLegalOnlyWhereSumoTurnsFromTheStreetTheTaxiCameBy) {
  const StreetGraph g(parse_sumo_net(t_junction(), "t.net.xml"), turn_options());
  const int w = g.find_node("w"), c = g.find_node("c"), e = g.find_node("e"), n = g.find_node("n");
  const int from_w = g.edge_between(w, c), from_e = g.edge_between(e, c);
  // Came from w: straight on to e only (the left turn to n and the u-turn are not in the net).
  auto allowed = [&](int street) {
    std::vector<int> v;
    for (int k = 0; k < g.out_degree(c); ++k)
      if (g.may_take(street, c, k)) v.push_back(g.neighbour(c, k));
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(allowed(from_w), std::vector<int>{e});
  std::vector<int> from_east = {w, n}, any = {w, e, n};
  std::sort(from_east.begin(), from_east.end());
  std::sort(any.begin(), any.end());
  EXPECT_EQ(allowed(from_e), from_east);
  EXPECT_EQ(allowed(-1), any);  // unknown street: every move
  // The way toward n from there: not the forbidden turn, the permitted neighbour nearest n.
  EXPECT_EQ(g.next_hop(c, n), n);
  EXPECT_EQ(g.next_hop_after(from_w, c, n), e);
  EXPECT_EQ(g.next_hop_after(from_e, c, n), n);
  EXPECT_EQ(g.next_hop_after(-1, c, n), n);

  const PlanningModel model(g);
  State s = initial_state({c});
  s.agents[0].street = from_w;
  s.outstanding.push_back({0, n, w, 0});
  s.next_request_id = 1;
  Controls legal;
  model.legal_controls(s, 0, true, legal);
  EXPECT_EQ(legal, (Controls{Control::stay(), Control::move(e)}));
  EXPECT_FALSE(model.is_legal(s, 0, Control::move(n)));
  EXPECT_EQ(model.illegal_controls(s, {Control::move(n)}), 1);
  // Greedy heads for the request the way SUMO can drive.
  Controls out(1);
  GreedyPolicy::decide_all(g, s, out.data());
  EXPECT_EQ(out[0], Control::move(e));
  s.agents[0].street = -1;
  GreedyPolicy::decide_all(g, s, out.data());
  EXPECT_EQ(out[0], Control::move(n));
  // A move records the street: at e, come from c, the u-turn back is permitted.
  model.step(s, Controls{Control::move(e)}, {});
  EXPECT_EQ(s.agents[0].street, g.edge_between(c, e));
  // Without turns (the model world's graph) every move stays legal whatever the street.
  const StreetGraph plain(parse_sumo_net(t_junction(), "t.net.xml"), turn_options(false));
  for (int k = 0; k < plain.out_degree(c); ++k) EXPECT_TRUE(plain.may_take(plain.edge_between(w, c), c, k));
  EXPECT_EQ(plain.next_hop_after(plain.edge_between(w, c), c, n), n);
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// With turns, distances are the permitted ways from each junction's parking edge and next
// hops the street graph's paths: they need not chain (from the next junction the way can be
// shorter than what is left of the first one's). A passenger trip in the planning model once
// put the taxi on the next street for dist(i, d) - dist(hop, d) - 1 epochs, which went
// negative there: the taxi was never free again in rollout's lookahead (world sumo).
TEST(TurnGraph, APassengerTripEndsWithTheTaxiFreeFromEveryJunctionToEveryOther) {
  for (bool dead_end : {false, true}) {
    const StreetGraph g(parse_sumo_net(t_junction(dead_end), "t.net.xml"), turn_options());
    const PlanningModel model(g);
    for (int i = 0; i < g.num_nodes(); ++i)
      for (int d = 0; d < g.num_nodes(); ++d) {
        if (i == d || g.distance(i, d) >= StreetGraph::kUnreachable) continue;
        State s = initial_state({i});
        s.agents[0].tau = g.distance(i, d);
        s.agents[0].dropoff = d;
        const Control stay = Control::stay();
        int epochs = 0;
        while (!s.agents[0].available() && epochs < 10 * g.distance(i, d) + 100) {
          model.step(s, &stay, nullptr, 0, nullptr);
          ++epochs;
          ASSERT_GE(s.agents[0].transit, 0) << g.node(i).id << " -> " << g.node(d).id << " at epoch " << epochs;
        }
        EXPECT_TRUE(s.agents[0].available()) << g.node(i).id << " -> " << g.node(d).id;
        EXPECT_EQ(epochs, g.distance(i, d)) << g.node(i).id << " -> " << g.node(d).id << ": the trip takes tau";
      }
  }
}

}  // namespace
}  // namespace fleetplay
