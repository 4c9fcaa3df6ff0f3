#include "config/scenario_config.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "config/sumocfg.h"
#include "policy/registry.h"
#include "util/input_error.h"

#ifndef FLEETPLAY_DATA_DIR
#define FLEETPLAY_DATA_DIR "."
#endif

namespace fleetplay {
namespace fs = std::filesystem;
namespace {

// Reads one TOML table, checking each key once against what it may hold.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string file, std::string where)
      : table_(table), file_(std::move(file)), where_(std::move(where)) {}

  long line_of(const toml::node& n) const { return static_cast<long>(n.source().begin.line); }
  [[noreturn]] void fail(const toml::node& n, const std::string& key, const std::string& what) const {
    throw InputError(file_, line_of(n), "key '" + qualified(key) + "': " + what);
  }
  std::string qualified(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }

  const toml::node* get(const std::string& key) {
    seen_.insert(key);
    return table_.get(key);
  }
  void string(const std::string& key, std::string& out) {
    if (const toml::node* n = get(key)) {
      if (!n->is_string()) fail(*n, key, "expected a string");
      out = n->as_string()->get();
    }
  }
  void integer(const std::string& key, int& out, long lo, long hi) {
    if (const toml::node* n = get(key)) {
      if (!n->is_integer()) fail(*n, key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      const int64_t v = n->as_integer()->get();
      if (v < lo || v > hi) fail(*n, key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
      out = static_cast<int>(v);
    }
  }
  void boolean(const std::string& key, bool& out) {
    if (const toml::node* n = get(key)) {
      if (!n->is_boolean()) fail(*n, key, "expected true or false");
      out = n->as_boolean()->get();
    }
  }
  void number(const std::string& key, double& out, double lo, double hi) {
    if (const toml::node* n = get(key)) {
      double v;
      if (n->is_integer()) v = static_cast<double>(n->as_integer()->get());
      else if (n->is_floating_point()) v = n->as_floating_point()->get();
      else fail(*n, key, "expected a number");
      if (!(v >= lo && v <= hi)) fail(*n, key, "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
      out = v;
    }
  }
  // A number with no fraction, e.g. seconds on SUMO's 1-s steps (8 and 8.0 both pass).
  void whole_number(const std::string& key, double& out, double lo, double hi) {
    number(key, out, lo, hi);
    if (const toml::node* n = get(key); n && out != std::floor(out))
      fail(*n, key, "expected a whole number in [" + fmt(lo) + ", " + fmt(hi) + "] (SUMO steps 1 s), got " + fmt(out));
  }
  void strings(const std::string& key, std::vector<std::string>& out) {
    if (const toml::node* n = get(key)) {
      const toml::array* a = n->as_array();
      if (!a) fail(*n, key, "expected an array of strings");
      out.clear();
      for (const toml::node& item : *a) {
        if (!item.is_string()) fail(item, key, "expected an array of strings");
        out.push_back(item.as_string()->get());
      }
    }
  }
  const toml::table* table(const std::string& key) {
    if (const toml::node* n = get(key)) {
      if (!n->is_table()) fail(*n, key, "expected a table");
      return n->as_table();
    }
    return nullptr;
  }
  // Every key not read is an error: a typo must not be silently ignored.
  void finish(const std::string& expected) const {
    for (const auto& [key, node] : table_)
      if (!seen_.count(std::string(key.str())))
        throw InputError(file_, line_of(node), "unknown key '" + qualified(std::string(key.str())) +
                                                   "' (expected " + expected + ")");
  }

 private:
  static std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  const toml::table& table_;
  std::string file_, where_;
  std::set<std::string> seen_;
};

std::string resolve(const std::string& base_dir, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base_dir) / path).lexically_normal().string();
}

}  // namespace

std::string data_dir() {
  if (const char* dir = std::getenv("FLEETPLAY_DATA_DIR")) return dir;
  return FLEETPLAY_DATA_DIR;
}

std::string default_config_path() { return (fs::path(data_dir()) / "configs" / "default.toml").string(); }

ScenarioConfig load_scenario_config(const std::string& path, const PolicyRegistry& registry) {
  if (!fs::exists(path)) throw InputError(path, 0, "cannot open the scenario file");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, static_cast<long>(e.source().begin.line),
                     "not a valid TOML file: " + std::string(e.description()));
  }
  ScenarioConfig c;
  c.path = path;
  const std::string base = fs::path(path).parent_path().string();
  TableReader top(root, path, "");
  if (const toml::table* t = top.table("scenario")) {
    TableReader r(*t, path, "scenario");
    r.string("name", c.name);
    r.string("net", c.net);
    r.integer("taxis", c.taxis, 1, 1000);
    r.integer("horizon", c.horizon, 1, 100000);
    r.number("epoch_s", c.epoch_s, 1, 3600);
    std::string edge_time = "one-epoch";
    r.string("edge_time", edge_time);
    if (edge_time == "one-epoch") c.edge_time = EdgeTime::kOneEpoch;
    else if (edge_time == "free-flow") c.edge_time = EdgeTime::kFreeFlow;
    else r.fail(*t->get("edge_time"), "edge_time", "expected \"one-epoch\" or \"free-flow\", got \"" + edge_time + "\"");
    r.string("vehicle_class", c.vehicle_class);
    r.number("min_kept_fraction", c.min_kept_fraction, 0, 1);
    int seed = static_cast<int>(c.seed);
    r.integer("seed", seed, 0, 2147483647);
    c.seed = static_cast<uint64_t>(seed);
    r.finish("name, net, taxis, horizon, epoch_s, edge_time, vehicle_class, min_kept_fraction, seed");
  }
  if (c.net.empty()) throw InputError(path, 0, "key 'scenario.net' is required (a SUMO .net.xml)");
  c.net = resolve(base, c.net);
  if (const toml::table* t = top.table("demand")) {
    TableReader r(*t, path, "demand");
    r.string("file", c.demand_file);
    c.demand_file = resolve(base, c.demand_file);
    r.strings("levels", c.demand_levels);
    r.integer("max_per_epoch", c.max_per_epoch, 1, 1000);
    if (const toml::table* s = r.table("requests_per_hour")) {
      for (const auto& [key, node] : *s) {
        const std::string level(key.str());
        TableReader lr(*s, path, "demand.requests_per_hour");
        double v = 0;
        lr.number(level, v, 0, 1e6);
        c.synthetic_requests_per_hour[level] = v;
        c.synthetic_order.push_back(level);
      }
      // TOML tables are unordered: list the levels from the lowest rate up.
      std::stable_sort(c.synthetic_order.begin(), c.synthetic_order.end(), [&](const auto& a, const auto& b) {
        return c.synthetic_requests_per_hour[a] < c.synthetic_requests_per_hour[b];
      });
    }
    r.finish("file, levels, max_per_epoch, requests_per_hour");
  }
  if (c.demand_file.empty() && c.synthetic_order.empty())
    throw InputError(path, 0, "the scenario needs demand: 'demand.file' or a [demand.requests_per_hour] table");
  c.sumo.vtype_file = (fs::path(data_dir()) /
                       "sumo_scenarios" / "taxi.vtype.xml").string();
  if (const toml::table* t = top.table("sumo")) {
    TableReader r(*t, path, "sumo");
    r.string("sumocfg", c.sumo.sumocfg);
    c.sumo.sumocfg = resolve(base, c.sumo.sumocfg);
    std::string vtype_file;
    r.string("vtype_file", vtype_file);
    if (!vtype_file.empty()) c.sumo.vtype_file = resolve(base, vtype_file);
    r.string("vtype", c.sumo.vtype);
    r.string("bridge", c.sumo.bridge);
    if (c.sumo.bridge != "libsumo" && c.sumo.bridge != "traci")
      r.fail(*t->get("bridge"), "bridge", "expected \"libsumo\" or \"traci\", got \"" + c.sumo.bridge + "\"");
    r.whole_number("epoch_s", c.sumo.epoch_s, 1, 3600);  // requests appear and decisions fall on SUMO's 1-s steps
    std::string edge_time = "free-flow";
    r.string("edge_time", edge_time);
    if (edge_time == "one-epoch") c.sumo.edge_time = EdgeTime::kOneEpoch;
    else if (edge_time == "free-flow") c.sumo.edge_time = EdgeTime::kFreeFlow;
    else r.fail(*t->get("edge_time"), "edge_time", "expected \"one-epoch\" or \"free-flow\", got \"" + edge_time + "\"");
    r.number("refresh_edge_times_s", c.sumo.refresh_edge_times_s, 0, 1e6);
    r.boolean("turns", c.sumo.turns);
    r.boolean("signal_delays", c.sumo.signal_delays);
    r.string("light_programs", c.sumo.light_programs);
    if (c.sumo.light_programs != "loaded-last" && c.sumo.light_programs != "net")
      r.fail(*t->get("light_programs"), "light_programs",
             "expected \"loaded-last\" or \"net\", got \"" + c.sumo.light_programs + "\"");
    r.number("dropoff_s", c.sumo.dropoff_s, 0, 3600);
    r.finish("sumocfg, vtype_file, vtype, bridge, epoch_s, edge_time, refresh_edge_times_s, turns, signal_delays, "
             "light_programs, dropoff_s");
  }
  if (const toml::table* t = top.table("run")) {
    TableReader r(*t, path, "run");
    r.string("world", c.world);
    if (c.world != "model" && c.world != "sumo")
      r.fail(*t->get("world"), "world", "expected \"model\" or \"sumo\", got \"" + c.world + "\"");
    r.string("policy", c.policy);
    if (!registry.find(c.policy)) r.fail(*t->get("policy"), "policy", "unknown policy '" + c.policy + "'");
    r.finish("world, policy");
  }
  if (const toml::table* t = top.table("eval")) {
    TableReader r(*t, path, "eval");
    r.strings("policies", c.eval_policies);
    for (const auto& p : c.eval_policies)
      if (!registry.find(p)) r.fail(*t->get("policies"), "policies", "unknown policy '" + p + "'");
    r.strings("demands", c.eval_demands);
    r.integer("episodes", c.eval_episodes, 1, 1000000);
    r.finish("policies, demands, episodes");
  }
  if (const toml::table* t = top.table("policies")) {
    TableReader r(*t, path, "policies");
    for (const auto& [key, node] : *t) {
      const std::string name(key.str());
      const PolicyInfo* info = registry.find(name);
      if (!info) r.fail(node, name, "not a registered policy");
      const toml::table* pt = r.table(name);
      TableReader pr(*pt, path, "policies." + name);
      std::string expected;
      for (const auto& p : info->params) {
        expected += (expected.empty() ? "" : ", ") + p.key;
        const toml::node* n = pt->get(p.key);
        if (!n) continue;
        if (p.kind == ParamKind::kNumber && !(n->is_string() && !p.choices.empty())) {
          double v = 0;
          pr.number(p.key, v, p.min_value, p.max_value);
          c.params.set(name + "." + p.key, v);
        } else {
          std::string v;
          pr.string(p.key, v);
          try {
            registry.check_param(name, p.key, v, "");
          } catch (const InputError& e) {
            pr.fail(*n, p.key, e.what());
          }
          c.params.set(name + "." + p.key, v);
        }
      }
      pr.finish(expected.empty() ? "no parameters" : expected);
    }
    r.finish("a table per policy");
  }
  top.finish("[scenario], [demand], [sumo], [run], [eval], [policies]");
  return c;
}

ScenarioConfig for_world(const ScenarioConfig& config, const std::string& world) {
  if (world == "model") return config;
  if (world != "sumo") throw InputError("unknown world '" + world + "' (expected model or sumo)");
  ScenarioConfig c = config;
  c.horizon = std::max(1, static_cast<int>(std::lround(config.horizon * config.epoch_s / config.sumo.epoch_s)));
  c.epoch_s = config.sumo.epoch_s;
  c.edge_time = config.sumo.edge_time;
  c.turns = config.sumo.turns;
  c.signal_delays = config.sumo.signal_delays;
  c.dropoff_s = config.sumo.dropoff_s;
  return c;
}

void apply_param_override(ScenarioConfig& config, const std::string& assignment, const PolicyRegistry& registry) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw InputError("--param expects POLICY.KEY=VALUE, got '" + assignment + "'");
  const std::string policy = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string value = assignment.substr(eq + 1);
  registry.check_param(policy, key, value, "--param");
  config.params.set(policy + "." + key, value);
}

namespace {

// An error in a file the scenario names also says which scenario named it, and how.
template <class Read>
auto named_by(const ScenarioConfig& c, const char* key, Read&& read) {
  try {
    return read();
  } catch (const InputError& e) {
    if (c.path.empty()) throw;
    throw InputError(std::string(e.what()) + " (" + key + " of " + c.path + ")");
  }
}

}  // namespace

Scenario build_scenario(const ScenarioConfig& c) {
  Scenario s;
  s.name = c.name;
  s.net_path = c.net;
  s.taxis = c.taxis;
  s.horizon = c.horizon;
  s.epoch_s = c.epoch_s;
  s.params = c.params;
  GraphOptions options;
  options.edge_time = c.edge_time;
  options.epoch_s = c.epoch_s;
  options.vehicle_class = c.vehicle_class;
  options.min_kept_fraction = c.min_kept_fraction;
  options.turns = c.turns;
  options.signal_delays = c.signal_delays;
  // SUMO runs the lights' programs of the configuration's additional files where they
  // replace the net's (Bologna's "utopia" programs: other cycles than its net's). A missing
  // configuration is world sumo's error (check_sumo_inputs), not the graph's.
  if (c.signal_delays && !c.sumo.sumocfg.empty() && c.sumo.light_programs == "loaded-last" &&
      std::filesystem::exists(c.sumo.sumocfg))
    options.signal_program_files = named_by(c, "sumo.sumocfg", [&] { return sumocfg_additional_files(c.sumo.sumocfg); });
  auto graph = std::make_shared<StreetGraph>(named_by(c, "scenario.net", [&] { return load_street_graph(c.net, options); }));
  s.graph = graph;
  s.dropoff_s = c.dropoff_s;
  s.model = std::make_shared<PlanningModel>(*graph, dropoff_epochs(c.dropoff_s, c.epoch_s));
  if (!c.demand_file.empty()) {
    std::vector<DemandModel> all = named_by(c, "demand.file", [&] { return read_demand_file(c.demand_file, *graph); });
    // Every model of the file can be asked for by name (--demand h07); the levels are the
    // ones run and eval use by default.
    for (auto& m : all) {
      try {
        s.demands.push_back(rescale_epoch(m, c.epoch_s));
      } catch (const std::invalid_argument& e) {
        throw InputError(c.demand_file, 0, e.what());
      }
    }
    for (const auto& level : c.demand_levels)
      s.demand(level);  // throws for a level the file lacks
    s.levels = c.demand_levels;
  }
  for (const auto& level : c.synthetic_order) {
    const double rate = c.synthetic_requests_per_hour.at(level);
    const double mean = rate * c.epoch_s / 3600.0;
    if (mean >= c.max_per_epoch)
      throw InputError(c.path, 0, "demand level '" + level + "': " + std::to_string(rate) +
                                      " requests per hour exceed max_per_epoch per epoch");
    s.demands.push_back(synthetic_demand(*graph, rate, c.epoch_s, c.max_per_epoch, level));
  }
  return s;
}

}  // namespace fleetplay
