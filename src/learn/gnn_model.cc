#include "learn/gnn_model.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <tuple>

#include <toml++/toml.h>

#include "graph/street_graph.h"
#include "learn/gnn_features.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

uint64_t fnv1a(uint64_t h, const std::string& s) {
  for (unsigned char ch : s) h = (h ^ ch) * 0x100000001b3ull;
  return (h ^ 0xff) * 0x100000001b3ull;  // separator
}

void write_network(const std::string& path, const GnnNetwork& net) {
  std::ofstream out(path, std::ios::binary);
  net.write(out);
  if (!out) throw InputError(path + ": cannot write");
}

// The bytes of a network file; they are hashed into `h` (the model's weights_hash).
std::string read_network_bytes(const std::string& path, uint64_t& h) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path + ": cannot open the network file");
  std::ostringstream read;
  read << file.rdbuf();
  std::string bytes = read.str();
  h = fnv1a(h, bytes);
  return bytes;
}

GnnNetwork read_network(const std::string& path, uint64_t& h) {
  std::istringstream in(read_network_bytes(path, h));
  return GnnNetwork::read(in, path);
}

std::string quoted(const std::string& s) {
  std::ostringstream o;
  o << toml::value<std::string>(s);
  return o.str();
}

}  // namespace

std::string map_hash(const StreetGraph& g) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const GraphNode& n : g.nodes()) h = fnv1a(h, n.id);
  for (const GraphEdge& e : g.edges())
    h = fnv1a(h, std::to_string(e.from) + ">" + std::to_string(e.to) + ":" + e.id);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string map_name(const StreetGraph& g) {
  std::string stem = std::filesystem::path(g.source()).filename().string();
  for (const char* suffix : {".gz", ".xml", ".net"})
    if (stem.size() > std::strlen(suffix) && stem.compare(stem.size() - std::strlen(suffix), std::string::npos, suffix) == 0)
      stem.resize(stem.size() - std::strlen(suffix));
  return stem;
}

void save_gnn_model(const std::string& dir, const GnnModel& model) {
  std::filesystem::create_directories(dir);
  const GnnModelInfo& i = model.info;
  std::ostringstream t;
  t << std::setprecision(17);
  t << (model.is_city() ? "# A fleetplay GNN policy model of the size-independent family: network city.net beside this file.\n"
                        : "# A fleetplay GNN policy model: networks pickup.net and move.net beside this file.\n");
  t << "format = 1\n";
  if (model.is_city()) t << "family = \"city\"\ntrained_on = " << quoted(i.trained_on) << "\n";
  t << "map_name = " << quoted(i.map_name) << "\nmap_hash = " << quoted(i.map_hash) << "\n";
  t << "nodes = " << i.nodes << "\nagents = " << i.agents << "\nfeature_layout = " << i.feature_layout << "\n";
  t << "demand_name = " << quoted(i.demand_name) << "\nepoch_s = " << i.epoch_s
    << "\nrequests_per_hour = " << i.requests_per_hour << "\neta = [";
  for (size_t k = 0; k < i.eta.size(); ++k) t << (k ? ", " : "") << i.eta[k];
  t << "]\neta_epoch_s = " << i.eta_epoch_s;
  t << "\ndata = " << quoted(i.data) << "\nsamples = " << i.samples << "\ntraining = " << quoted(i.training) << "\n";
  t << std::setprecision(6) << "pickup_accuracy = " << i.pickup_accuracy << "\nmove_accuracy = " << i.move_accuracy << "\n";
  t << "created = " << quoted(i.created) << "\n";
  if (model.is_city()) {
    t << "architecture = " << quoted(model.city.architecture().describe()) << "\n";
    t << "weights = " << model.city.parameter_count() << "\n";
  } else {
    t << "pickup_architecture = " << quoted(model.pickup.architecture().describe()) << "\n";
    t << "move_architecture = " << quoted(model.move.architecture().describe()) << "\n";
  }
  const std::string meta = dir + "/model.toml";
  std::ofstream out(meta);
  out << t.str();
  if (!out) throw InputError(meta + ": cannot write");
  if (model.is_city()) {
    std::ofstream net(dir + "/city.net", std::ios::binary);
    model.city.write(net);
    if (!net) throw InputError(dir + "/city.net: cannot write");
    return;
  }
  write_network(dir + "/pickup.net", model.pickup);
  write_network(dir + "/move.net", model.move);
}

GnnModel load_gnn_model(const std::string& dir) {
  const std::string meta = dir + "/model.toml";
  if (!std::filesystem::exists(meta))
    throw InputError(meta + ": no model here (expected model.toml, pickup.net and move.net; train one with `fleetplay train`)");
  toml::table t;
  try {
    t = toml::parse_file(meta);
  } catch (const toml::parse_error& e) {
    throw InputError(meta, static_cast<long>(e.source().begin.line), std::string(e.description()));
  }
  auto need = [&](const char* key) -> toml::node& {
    toml::node* n = t.get(key);
    if (!n) throw InputError(meta + ": missing key '" + key + "'");
    return *n;
  };
  auto text = [&](const char* key) {
    auto v = need(key).value<std::string>();
    if (!v) throw InputError(meta + ": '" + key + "' must be a string");
    return *v;
  };
  // as_integer, not value<int64_t>: toml++ converts a float such as 2e74 to an integer
  // without a range check (undefined behaviour; found by fuzz_gnn_model).
  auto integer = [&](const char* key, int64_t lo = 0, int64_t hi = int64_t{1} << 40) {
    const toml::value<int64_t>* v = need(key).as_integer();
    if (!v) throw InputError(meta + ": '" + key + "' must be an integer");
    if (v->get() < lo || v->get() > hi)
      throw InputError(meta + ": '" + key + "' = " + std::to_string(v->get()) + " is outside [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
    return v->get();
  };
  auto number = [&](const char* key) {
    auto v = need(key).value<double>();
    if (!v || !std::isfinite(*v)) throw InputError(meta + ": '" + key + "' must be a finite number");
    return *v;
  };
  if (integer("format") != 1) throw InputError(meta + ": model format " + std::to_string(integer("format")) + ", this fleetplay reads 1");
  GnnModel m;
  GnnModelInfo& i = m.info;
  i.map_name = text("map_name");
  i.map_hash = text("map_hash");
  i.nodes = static_cast<int>(integer("nodes", 1, 10000000));
  i.agents = static_cast<int>(integer("agents", 1, 1000000));
  i.feature_layout = static_cast<int>(integer("feature_layout", 0, 1000000));
  if (t.contains("family")) i.family = text("family");
  if (i.family != "paper" && i.family != "city")
    throw InputError(meta + ": family '" + i.family + "' is neither 'paper' nor 'city'");
  const int layout = i.family == "city" ? kCityFeatureLayoutVersion : kFeatureLayoutVersion;
  if (i.family == "city") i.trained_on = text("trained_on");
  if (i.feature_layout != layout)
    throw InputError(meta + ": feature layout " + std::to_string(i.feature_layout) + ", this fleetplay computes layout " +
                     std::to_string(layout) + ": retrain the model");
  i.demand_name = text("demand_name");
  i.epoch_s = number("epoch_s");
  i.requests_per_hour = number("requests_per_hour");
  const toml::array* eta = need("eta").as_array();
  if (!eta) throw InputError(meta + ": 'eta' must be an array of probabilities");
  for (const toml::node& v : *eta) {
    const std::optional<double> p = v.value<double>();
    if (!p || !(*p >= 0 && *p <= 1)) throw InputError(meta + ": 'eta' must hold probabilities in [0, 1]");
    i.eta.push_back(*p);
  }
  // Older files decided and counted over the same epoch.
  i.eta_epoch_s = t.contains("eta_epoch_s") ? number("eta_epoch_s") : i.epoch_s;
  if (!(i.epoch_s > 0) || !(i.eta_epoch_s > 0)) throw InputError(meta + ": 'epoch_s' and 'eta_epoch_s' must be positive");
  i.data = text("data");
  i.samples = integer("samples");
  i.training = text("training");
  i.pickup_accuracy = number("pickup_accuracy");
  i.move_accuracy = number("move_accuracy");
  i.created = text("created");
  i.dir = dir;
  uint64_t h = 0xcbf29ce484222325ull;
  char hash[17];
  if (m.is_city()) {
    const std::string path = dir + "/city.net";
    std::istringstream in(read_network_bytes(path, h));
    m.city = CityNetwork::read(in, path);
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(h));
    i.weights_hash = hash;
    return m;
  }
  m.pickup = read_network(dir + "/pickup.net", h);
  m.move = read_network(dir + "/move.net", h);
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(h));
  i.weights_hash = hash;
  const FeatureShape shape{i.nodes, i.agents};
  for (const auto& [name, net, outputs] : {std::tuple<const char*, const GnnNetwork*, int>{"pickup.net", &m.pickup, 1},
                                            {"move.net", &m.move, i.nodes}}) {
    const GnnArchitecture& a = net->architecture();
    if (a.nodes != shape.nodes || a.node_channels != shape.node_channels() || a.global != shape.global() ||
        a.outputs != outputs)
      throw InputError(dir + "/" + name + ": its shape (nodes " + std::to_string(a.nodes) + ", channels " +
                       std::to_string(a.node_channels) + ", outputs " + std::to_string(a.outputs) +
                       ") does not match model.toml (" + std::to_string(i.nodes) + " nodes, " +
                       std::to_string(i.agents) + " agents)");
  }
  return m;
}

bool trained_on_map(const GnnModel& model, const StreetGraph& graph) {
  const std::string hash = map_hash(graph);
  if (!model.is_city()) return model.info.map_hash == hash;
  return model.info.trained_on.find(":" + hash) != std::string::npos;
}

void check_model_fits(const GnnModel& model, const StreetGraph& graph, int agents, const std::string& dir) {
  if (model.is_city()) return;
  const GnnModelInfo& i = model.info;
  const std::string here = map_name(graph) + " (" + std::to_string(graph.num_nodes()) + " junctions, hash " + map_hash(graph) + ")";
  if (i.map_hash != map_hash(graph) || i.nodes != graph.num_nodes())
    throw InputError(dir + ": the model was trained on map " + i.map_name + " (" + std::to_string(i.nodes) +
                     " junctions, hash " + i.map_hash + "), not on this scenario's map " + here);
  if (i.agents != agents)
    throw InputError(dir + ": the model was trained for " + std::to_string(i.agents) + " taxis on " + i.map_name +
                     ", this scenario has " + std::to_string(agents) + " (the features have one channel per taxi)");
}

}  // namespace fleetplay
