#include "graph/sumo_net.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "util/input_error.h"

namespace fleetplay {
namespace {

long line_of_offset(const std::string& text, ptrdiff_t offset) {
  if (offset < 0) return 0;
  const auto end = text.begin() + std::min<ptrdiff_t>(offset, static_cast<ptrdiff_t>(text.size()));
  return 1 + std::count(text.begin(), end, '\n');
}

bool has_token(const char* list, const std::string& token) {
  std::istringstream in(list);
  std::string word;
  while (in >> word)
    if (word == token) return true;
  return false;
}

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// A numeric attribute in [lo, hi] (NaN and infinities are outside every range).
double attribute_number(const pugi::xml_node& node, const char* name, const std::string& file,
                        const std::string& text, double lo, double hi) {
  const pugi::xml_attribute attr = node.attribute(name);
  const char* value = attr.value();
  char* end = nullptr;
  const double x = std::strtod(value, &end);
  if (!attr || end == value || *end != '\0')
    throw InputError(file, line_of_offset(text, node.offset_debug()),
                     std::string("<") + node.name() + "> needs a numeric attribute '" + name +
                         "', got '" + value + "'");
  if (!(x >= lo && x <= hi))
    throw InputError(file, line_of_offset(text, node.offset_debug()),
                     std::string("<") + node.name() + "> attribute '" + name + "' = " + value + " is outside [" +
                         format_number(lo) + ", " + format_number(hi) + "]");
  return x;
}

// Network coordinates (metres): a city is well inside; the Earth's circumference is 4e7.
constexpr double kMaxCoordinate = 1e8;

// SUMO's routers add this to each internal lane entered by a link without priority and
// without traffic light (SUMO 1.15's default --weights.minor-penalty): the time a vehicle
// loses yielding there. Measured: findRoute's left turn on the default grid = lanes' free
// flow + 2 x 1.5 s.
constexpr double kMinorLinkPenalty_s = 1.5;

// A link has priority when its state letter is upper case (MSLink::havePriority).
bool minor_link(const pugi::xml_node& c) {
  const char state = *c.attribute("state").value();
  return !*c.attribute("tl").value() && state != '\0' && !(state >= 'A' && state <= 'Z');
}

// Per traffic light, per link index: the mean wait of a vehicle arriving at a random time
// (NetConnection::signal_s), from a program's static phases (an actuated program's nominal
// durations). A link is passable on G, g (green), s (green after stopping), O and o (signal
// off); it waits on r, y and u. SUMO runs the program loaded last for each light (the net's,
// then those of the additional files in their order), so a later one replaces what is in
// `waits`; returns how many lights it replaced.
using SignalWaits = std::unordered_map<std::string, std::vector<double>>;
int add_signal_waits(const pugi::xml_node& root, const std::string& xml, const std::string& name, SignalWaits& waits) {
  int replaced = 0;
  for (const pugi::xml_node tl : root.children("tlLogic")) {
    const std::string id = tl.attribute("id").value();
    std::vector<std::pair<double, std::string>> phases;
    double cycle = 0;
    size_t links = 0;
    for (const pugi::xml_node ph : tl.children("phase")) {
      const double d = attribute_number(ph, "duration", name, xml, 0, 1e6);
      phases.emplace_back(d, ph.attribute("state").value());
      cycle += d;
      links = std::max(links, phases.back().second.size());
    }
    replaced += waits.count(id) > 0;
    std::vector<double>& w = waits[id];
    w.assign(links, 0.0);
    if (cycle <= 0) continue;
    for (size_t link = 0; link < links; ++link) {
      auto waiting = [&](size_t p) {
        const std::string& st = phases[p].second;
        const char c = link < st.size() ? st[link] : 'O';
        return c == 'r' || c == 'y' || c == 'u';
      };
      // Spans of waiting phases, the last one joined to a first one across the cycle's end.
      double span = 0, sum = 0, first_span = -1;
      for (size_t p = 0; p < phases.size(); ++p) {
        if (waiting(p)) {
          span += phases[p].first;
          continue;
        }
        if (first_span < 0) first_span = span;
        else sum += span * span;
        span = 0;
      }
      if (first_span < 0) sum = cycle * cycle;  // never green: the whole cycle (an odd program)
      else sum += (span + first_span) * (span + first_span);
      w[link] = sum / (2 * cycle);
    }
  }
  return replaced;
}

// The lights' waits of the net and of the programs loaded after it.
SignalWaits signal_waits(const pugi::xml_node& root, const std::string& xml, const std::string& name,
                         const std::vector<XmlText>& programs, SumoNet& net) {
  SignalWaits waits;
  add_signal_waits(root, xml, name, waits);
  for (const XmlText& p : programs) {
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(p.text.data(), p.text.size());
    if (!parsed)
      throw InputError(p.name, line_of_offset(p.text, parsed.offset),
                       std::string("not a well-formed XML file: ") + parsed.description());
    net.replaced_programs += add_signal_waits(doc.first_child(), p.text, p.name, waits);
  }
  return waits;
}

// A lane index attribute of <connection>, checked against the edge's lanes.
int lane_index(const pugi::xml_node& c, const char* attr, size_t lanes, const std::string& file,
               const std::string& text) {
  const double i = attribute_number(c, attr, file, text, 0, 1e6);
  if (i != static_cast<int>(i) || static_cast<size_t>(i) >= lanes)
    throw InputError(file, line_of_offset(text, c.offset_debug()),
                     std::string("<connection> attribute '") + attr + "' = " + c.attribute(attr).value() +
                         " is not a lane of edge '" + c.attribute(attr[0] == 'f' ? "from" : "to").value() + "'");
  return static_cast<int>(i);
}

// The turns between kept edges over lanes the class may use. A connection's passage
// follows its internal lanes: a lane may continue into a further internal lane (SUMO's
// internal junctions), given by a connection from the internal edge.
void read_connections(const pugi::xml_node& root, const std::string& xml, const std::string& name,
                      const std::vector<XmlText>& programs, const std::unordered_map<std::string, double>& internal_lane_s,
                      const std::unordered_map<std::string, std::pair<int, std::vector<char>>>& kept_lanes,
                      SumoNet& net) {
  // internal lane -> the internal lane after it, and whether that link is minor
  std::unordered_map<std::string, std::pair<std::string, bool>> next_via;
  for (const pugi::xml_node c : root.children("connection")) {
    const char* from = c.attribute("from").value();
    if (*from == ':' && *c.attribute("via").value())
      next_via[std::string(from) + "_" + c.attribute("fromLane").value()] = {c.attribute("via").value(), minor_link(c)};
  }
  const SignalWaits waits = signal_waits(root, xml, name, programs, net);
  std::unordered_map<int64_t, size_t> index;  // (from_edge, to_edge) -> connection
  for (const pugi::xml_node c : root.children("connection")) {
    const auto from = kept_lanes.find(c.attribute("from").value());
    const auto to = kept_lanes.find(c.attribute("to").value());
    if (from == kept_lanes.end() || to == kept_lanes.end()) continue;
    const int from_lane = lane_index(c, "fromLane", from->second.second.size(), name, xml);
    const int to_lane = lane_index(c, "toLane", to->second.second.size(), name, xml);
    if (!from->second.second[from_lane] || !to->second.second[to_lane]) continue;
    double passage = 0;
    std::string via = c.attribute("via").value();
    bool minor = minor_link(c);
    for (int hops = 0; !via.empty() && hops < 16; ++hops) {
      const auto t = internal_lane_s.find(via);
      if (t == internal_lane_s.end())
        throw InputError(name, line_of_offset(xml, c.offset_debug()),
                         "<connection> goes via '" + via + "', which is not an internal lane of the network");
      passage += t->second + (minor ? kMinorLinkPenalty_s : 0.0);
      const auto next = next_via.find(via);
      if (next == next_via.end()) break;
      via = next->second.first;
      minor = next->second.second;
    }
    double signal = 0;
    bool signalled = false;
    if (const char* tl = c.attribute("tl").value(); *tl) {
      const auto w = waits.find(tl);
      const int link = c.attribute("linkIndex").as_int(-1);
      if (w != waits.end() && link >= 0 && static_cast<size_t>(link) < w->second.size())
        signal = w->second[link], signalled = true;
    }
    const int64_t key = static_cast<int64_t>(from->second.first) << 32 | to->second.first;
    const auto [it, fresh] = index.emplace(key, net.connections.size());
    if (fresh) {
      net.connections.push_back({from->second.first, to->second.first, passage, signal});
      net.signalled_connections += signalled;
    } else {  // several lane pairs: the quickest of each (a driver picks the lane)
      net.connections[it->second].passage_s = std::min(net.connections[it->second].passage_s, passage);
      net.connections[it->second].signal_s = std::min(net.connections[it->second].signal_s, signal);
    }
  }
}

}  // namespace

bool lane_permits(const char* allow, const char* disallow, const std::string& vehicle_class) {
  if (allow && *allow) return has_token(allow, "all") || has_token(allow, vehicle_class);
  if (disallow && *disallow)
    return !(has_token(disallow, "all") || has_token(disallow, vehicle_class));
  return true;
}

namespace {

std::string read_text(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, std::string("cannot open the ") + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

SumoNet read_sumo_net(const std::string& path, const std::string& vehicle_class,
                      const std::vector<std::string>& program_files) {
  std::string net = read_text(path, "SUMO network file");  // the net's error first
  std::vector<XmlText> programs;
  for (const std::string& f : program_files) programs.push_back({f, read_text(f, "SUMO additional file")});
  return parse_sumo_net(std::move(net), path, vehicle_class, programs);
}

SumoNet parse_sumo_net(std::string xml, const std::string& name, const std::string& vehicle_class,
                       const std::vector<XmlText>& programs) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size());
  if (!parsed)
    throw InputError(name, line_of_offset(xml, parsed.offset),
                     std::string("not a well-formed XML file: ") + parsed.description());
  const pugi::xml_node root = doc.child("net");
  if (!root) throw InputError(name, 1, "expected a SUMO network with a <net> root element");

  SumoNet net;
  net.path = name;
  if (const pugi::xml_node loc = root.child("location")) {
    const std::string offset = loc.attribute("netOffset").value();
    if (!offset.empty() &&
        std::sscanf(offset.c_str(), "%lf,%lf", &net.location.offset_x, &net.location.offset_y) != 2)
      throw InputError(name, line_of_offset(xml, loc.offset_debug()),
                       "netOffset must be 'x,y', got '" + offset + "'");
    net.location.proj = loc.attribute("projParameter").value();
  }

  std::unordered_map<std::string, int> junction_index;
  for (const pugi::xml_node j : root.children("junction")) {
    if (std::string(j.attribute("type").value()) == "internal") continue;
    NetJunction junction;
    junction.id = j.attribute("id").value();
    if (junction.id.empty())
      throw InputError(name, line_of_offset(xml, j.offset_debug()), "<junction> without an id");
    junction.x = attribute_number(j, "x", name, xml, -kMaxCoordinate, kMaxCoordinate);
    junction.y = attribute_number(j, "y", name, xml, -kMaxCoordinate, kMaxCoordinate);
    junction_index.emplace(junction.id, static_cast<int>(net.junctions.size()));
    net.junctions.push_back(std::move(junction));
  }

  // Internal lanes (junction passages): their seconds at the speed limit, for connections.
  std::unordered_map<std::string, double> internal_lane_s;
  // Per normal edge kept: its index in net.edges and which lanes the class may use.
  std::unordered_map<std::string, std::pair<int, std::vector<char>>> kept_lanes;
  for (const pugi::xml_node e : root.children("edge")) {
    const std::string function = e.attribute("function").value();
    if (!function.empty() && function != "normal") {
      ++net.skipped_internal_edges;
      if (function == "internal")
        for (const pugi::xml_node lane : e.children("lane")) {
          const double length = attribute_number(lane, "length", name, xml, 0, kMaxCoordinate);
          const double speed = attribute_number(lane, "speed", name, xml, 1e-3, 1000);
          internal_lane_s[lane.attribute("id").value()] = length / speed;
        }
      continue;
    }
    // The line is counted only for an error message: counting it for every edge made
    // reading a city-sized net quadratic.
    auto line = [&] { return line_of_offset(xml, e.offset_debug()); };
    NetEdge edge;
    edge.id = e.attribute("id").value();
    const auto from = junction_index.find(e.attribute("from").value());
    const auto to = junction_index.find(e.attribute("to").value());
    if (from == junction_index.end() || to == junction_index.end())
      throw InputError(name, line(),
                       "edge '" + edge.id + "' connects junctions that the network does not define ('" +
                           e.attribute("from").value() + "' -> '" + e.attribute("to").value() + "')");
    edge.from = from->second;
    edge.to = to->second;
    bool any_lane = false, permitted = false;
    std::vector<char> lane_ok;
    for (const pugi::xml_node lane : e.children("lane")) {
      any_lane = true;
      lane_ok.push_back(0);
      if (!lane_permits(lane.attribute("allow").as_string(nullptr),
                        lane.attribute("disallow").as_string(nullptr), vehicle_class))
        continue;
      lane_ok.back() = 1;
      permitted = true;
      edge.length_m = std::max(edge.length_m, attribute_number(lane, "length", name, xml, 0, kMaxCoordinate));
      // A lane of speed 0 could never be crossed: SUMO itself refuses such nets.
      edge.speed_ms = std::max(edge.speed_ms, attribute_number(lane, "speed", name, xml, 1e-3, 1000));
    }
    if (!any_lane) throw InputError(name, line(), "edge '" + edge.id + "' has no <lane>");
    if (!permitted) {
      ++net.skipped_forbidden_edges;
      continue;
    }
    if (edge.speed_ms <= 0)
      throw InputError(name, line(), "edge '" + edge.id + "' has a non-positive lane speed");
    kept_lanes[edge.id] = {static_cast<int>(net.edges.size()), std::move(lane_ok)};
    net.edges.push_back(std::move(edge));
  }
  read_connections(root, xml, name, programs, internal_lane_s, kept_lanes, net);
  return net;
}

}  // namespace fleetplay
