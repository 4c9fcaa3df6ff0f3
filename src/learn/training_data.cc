#include "learn/training_data.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "demand/demand_model.h"
#include "graph/street_graph.h"
#include "learn/gnn_features.h"
#include "learn/gnn_model.h"
#include "util/input_error.h"

namespace fleetplay {

TrainingDataHeader training_data_header(const StreetGraph& graph, int agents, const DemandModel& demand, int horizon,
                                        const std::string& labeller, uint64_t seed) {
  TrainingDataHeader h;
  h.map_name = map_name(graph);
  h.map_hash = map_hash(graph);
  h.nodes = graph.num_nodes();
  h.agents = agents;
  h.feature_layout = kFeatureLayoutVersion;
  h.demand_name = demand.name;
  h.epoch_s = demand.epoch_s;
  h.horizon = horizon;
  h.labeller = labeller;
  h.seed = seed;
  return h;
}

std::string format_header(const TrainingDataHeader& h) {
  std::ostringstream o;
  o << "fleetplay-training-data 1\n";
  o << "map " << h.map_name << " " << h.map_hash << " nodes " << h.nodes << " agents " << h.agents << "\n";
  o << "feature_layout " << h.feature_layout << "\n";
  o << "demand " << h.demand_name << " epoch_s " << h.epoch_s << " horizon " << h.horizon << "\n";
  o << "labeller " << h.labeller << "\n";
  o << "seed " << h.seed << "\n";
  return o.str();
}

namespace {

void put_control(std::ostringstream& o, const Control& c) {
  switch (c.type) {
    case ControlType::kStay: o << 's'; break;
    case ControlType::kMove: o << 'm' << c.target; break;
    case ControlType::kPickup: o << 'p'; break;
    case ControlType::kDispatch:  // gen-data refuses a labeller that dispatches: no record has one
      throw std::logic_error("a dispatch in a training record");
  }
}

}  // namespace

std::string format_record(const LabelledState& s) {
  std::ostringstream o;
  o << s.index << " " << s.state.time << " |";
  for (const Agent& a : s.state.agents) o << " " << a.node << ":" << a.transit << ":" << a.tau << ":" << a.dropoff;
  o << " |";
  for (const Request& r : s.state.outstanding) o << " " << r.pickup << ":" << r.dropoff << ":" << r.arrival;
  o << " |";
  for (const Control& c : s.base) o << " ", put_control(o, c);
  o << " |";
  for (const Control& c : s.chosen) o << " ", put_control(o, c);
  o << "\n";
  return o.str();
}

namespace {

struct LineReader {
  const std::string& path;
  long line;
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path, line, what); }
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  if (!s.empty() && s.back() == sep) parts.push_back("");
  return parts;
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  std::string x;
  while (in >> x) w.push_back(x);
  return w;
}

int64_t to_int64(const std::string& s, const LineReader& r, const char* what) {
  try {
    size_t used = 0;
    const long long v = std::stoll(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    r.fail(std::string("expected an integer (") + what + "), found '" + s + "'");
  }
}

int to_int(const std::string& s, const LineReader& r, const char* what) {
  const int64_t v = to_int64(s, r, what);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    r.fail(std::string(what) + " " + s + " is out of range");
  return static_cast<int>(v);
}

double to_positive(const std::string& s, const LineReader& r, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v) || v <= 0)
    r.fail(std::string("expected a positive number (") + what + "), found '" + s + "'");
  return v;
}

Control to_control(const std::string& s, int nodes, const LineReader& r) {
  if (s == "s") return Control::stay();
  if (s == "p") return Control::pickup();
  if (s.size() > 1 && s[0] == 'm') {
    const int node = to_int(s.substr(1), r, "node of a move");
    if (node < 0 || node >= nodes) r.fail("move to node " + std::to_string(node) + " outside the map's " + std::to_string(nodes));
    return Control::move(node);
  }
  r.fail("expected a control (s, p or mNODE), found '" + s + "'");
}

}  // namespace

TrainingData read_training_data(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the training-data file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TrainingData d;
  TrainingDataHeader& h = d.header;
  size_t pos = 0;
  long line_no = 0;
  auto next_line = [&](std::string& out) {
    const size_t end = text.find('\n', pos);
    if (end == std::string::npos) return false;  // none, or an unterminated (interrupted) one
    out = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    return true;
  };
  std::string line;
  auto header_line = [&](const char* key, size_t count) {
    if (!next_line(line)) throw InputError(path, line_no + 1, std::string("the file ends in its header, before '") + key + "'");
    std::vector<std::string> w = words(line);
    if (w.empty() || w[0] != key || (count && w.size() != count))
      throw InputError(path, line_no, std::string("expected the header line '") + key + " ...', found '" + line + "'");
    return w;
  };
  auto header_int = [&](const std::string& s, const char* what) { return to_int(s, LineReader{path, line_no}, what); };
  if (!next_line(line) || line != "fleetplay-training-data 1")
    throw InputError(path, 1, "not a fleetplay training-data file of version 1 (first line '" + line + "')");
  auto w = header_line("map", 7);
  h.map_name = w[1];
  h.map_hash = w[2];
  h.nodes = header_int(w[4], "nodes");
  h.agents = header_int(w[6], "agents");
  w = header_line("feature_layout", 2);
  h.feature_layout = header_int(w[1], "feature layout");
  w = header_line("demand", 6);
  h.demand_name = w[1];
  h.epoch_s = to_positive(w[3], LineReader{path, line_no}, "epoch_s");
  h.horizon = header_int(w[5], "horizon");
  header_line("labeller", 0);
  h.labeller = line.size() > 9 ? line.substr(9) : "";
  w = header_line("seed", 2);
  h.seed = static_cast<uint64_t>(to_int64(w[1], LineReader{path, line_no}, "seed"));
  d.valid_bytes = static_cast<int64_t>(pos);
  while (next_line(line)) {
    const LineReader lr{path, line_no};
    const std::vector<std::string> parts = split(line, '|');
    if (parts.size() != 5) lr.fail("expected 5 fields separated by '|' (index time, agents, requests, base, chosen)");
    LabelledState s;
    const std::vector<std::string> head = words(parts[0]);
    if (head.size() != 2) lr.fail("expected 'INDEX TIME' before the first '|'");
    s.index = to_int64(head[0], lr, "state index");
    s.state.time = to_int(head[1], lr, "time");
    if (s.state.time < 0 || s.state.time >= h.horizon) lr.fail("time " + head[1] + " outside the horizon");
    for (const std::string& a : words(parts[1])) {
      const std::vector<std::string> f = split(a, ':');
      if (f.size() != 4) lr.fail("an agent is node:transit:tau:dropoff, found '" + a + "'");
      Agent ag;
      ag.node = to_int(f[0], lr, "agent node");
      ag.transit = to_int(f[1], lr, "transit");
      ag.tau = to_int(f[2], lr, "tau");
      ag.dropoff = to_int(f[3], lr, "dropoff");
      if (ag.node < 0 || ag.node >= h.nodes || ag.transit < 0 || ag.tau < 0 || ag.dropoff < -1 || ag.dropoff >= h.nodes)
        lr.fail("agent '" + a + "' outside the map or negative");
      s.state.agents.push_back(ag);
    }
    if (static_cast<int>(s.state.agents.size()) != h.agents)
      lr.fail(std::to_string(s.state.agents.size()) + " agents, the header says " + std::to_string(h.agents));
    for (const std::string& q : words(parts[2])) {
      const std::vector<std::string> f = split(q, ':');
      if (f.size() != 3) lr.fail("a request is pickup:dropoff:arrival, found '" + q + "'");
      Request req;
      req.id = s.state.next_request_id++;
      req.pickup = to_int(f[0], lr, "pickup");
      req.dropoff = to_int(f[1], lr, "dropoff");
      req.arrival = to_int(f[2], lr, "arrival");
      if (req.pickup < 0 || req.pickup >= h.nodes || req.dropoff < 0 || req.dropoff >= h.nodes)
        lr.fail("request '" + q + "' outside the map");
      s.state.outstanding.push_back(req);
    }
    for (const std::string& c : words(parts[3])) s.base.push_back(to_control(c, h.nodes, lr));
    for (const std::string& c : words(parts[4])) s.chosen.push_back(to_control(c, h.nodes, lr));
    if (static_cast<int>(s.base.size()) != h.agents || static_cast<int>(s.chosen.size()) != h.agents)
      lr.fail("expected " + std::to_string(h.agents) + " base and " + std::to_string(h.agents) + " chosen controls");
    d.states.push_back(std::move(s));
    d.valid_bytes = static_cast<int64_t>(pos);
  }
  return d;
}

void check_training_header(const TrainingDataHeader& h, const TrainingDataHeader& e, const std::string& path,
                           bool strict) {
  if (h.map_hash != e.map_hash || h.nodes != e.nodes)
    throw InputError(path + ": training data of map " + h.map_name + " (" + std::to_string(h.nodes) + " junctions, hash " +
                     h.map_hash + "), not of " + e.map_name + " (" + std::to_string(e.nodes) + " junctions, hash " +
                     e.map_hash + ")");
  if (h.agents != e.agents)
    throw InputError(path + ": training data for " + std::to_string(h.agents) + " taxis, expected " + std::to_string(e.agents));
  if (h.feature_layout != e.feature_layout)
    throw InputError(path + ": feature layout " + std::to_string(h.feature_layout) + ", this fleetplay uses " +
                     std::to_string(e.feature_layout) + ": generate the data again");
  if (!strict) return;
  auto differs = [&](const std::string& what, const std::string& a, const std::string& b) {
    if (a != b)
      throw InputError(path + ": the file was generated with " + what + " '" + a + "', this run asks for '" + b +
                       "': resume with the same settings or write another file");
  };
  differs("demand", h.demand_name, e.demand_name);
  differs("horizon", std::to_string(h.horizon), std::to_string(e.horizon));
  differs("labeller", h.labeller, e.labeller);
  differs("seed", std::to_string(h.seed), std::to_string(e.seed));
}

State random_training_state(const StreetGraph& g, const DemandModel& d, int agents, int horizon, Rng& rng) {
  State x;
  const int n = g.num_nodes();
  x.time = static_cast<int32_t>(rng.below(static_cast<uint32_t>(horizon)));
  for (int l = 0; l < agents; ++l) {
    Agent a;
    a.node = static_cast<int32_t>(rng.below(n));
    const double kind = rng.uniform();
    if (kind < 0.25) {  // carrying a passenger, somewhere on the way to the dropoff
      const int dropoff = d.dropoff.sample(rng);
      const int32_t left = g.distance(a.node, dropoff);
      if (left > 0) {
        a.dropoff = dropoff;
        a.tau = left;
      }
    } else if (kind < 0.35) {  // empty, on a street into its node that takes several epochs
      int slow = -1, count = 0;
      for (int e = 0; e < g.num_edges(); ++e)
        if (g.edge(e).to == a.node && g.edge(e).epochs > 1 && rng.below(++count) == 0) slow = e;
      if (slow >= 0) a.transit = 1 + static_cast<int32_t>(rng.below(g.edge(slow).epochs - 1));
    }
    x.agents.push_back(a);
  }
  // Requests of the last 1..W epochs; W = 10, longer where demand is so thin that ten epochs
  // would hold hardly any request (~1.5 expected over W): states without requests teach only
  // repositioning, and a low-demand model trained on them mishandled the requests it met.
  const double per_epoch = d.eta.mean();
  const int longest = std::max(10, per_epoch > 0 ? static_cast<int>(std::lround(1.5 / per_epoch)) : 10);
  const int window = 1 + static_cast<int>(rng.below(static_cast<uint32_t>(longest)));
  for (int k = window - 1; k >= 0; --k) {
    const int count = d.eta.sample(rng);
    for (int i = 0; i < count; ++i) {
      Request r;
      r.id = x.next_request_id++;
      r.pickup = d.pickup.sample(rng);
      r.dropoff = d.dropoff.sample(rng);
      r.arrival = std::max(0, x.time - k);
      x.outstanding.push_back(r);
    }
  }
  return x;
}

}  // namespace fleetplay
