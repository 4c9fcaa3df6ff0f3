#include "config/scenario_config.h"


#include <algorithm>
#include <cmath>
#include <sstream>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "config/toml_overrides.h"
#include "config/toml_table_reader.h"
#include "policy/registry.h"
#include "util/data_dir.h"
#include "util/input_error.h"


namespace fleetplay {
namespace fs = std::filesystem;
namespace {

std::string resolve(const std::string& base_dir, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base_dir) / path).lexically_normal().string();
}

}  // namespace

std::string default_config_path() { return (fs::path(data_dir()) / "configs" / "default.toml").string(); }

namespace {

ScenarioConfig read_scenario_config(const toml::table& root, const std::string& path, const ConfigVocabulary& names) {
  const PolicyRegistry& registry = *names.policies;
  auto is_controller = [&](const std::string& p) {
    auto listed = [&](const std::vector<std::string>& v) { return std::find(v.begin(), v.end(), p) != v.end(); };
    return registry.find(p) || listed(names.dispatchers) || listed(names.other_policies);
  };
  ScenarioConfig c;
  c.path = path;
  const std::string base = fs::path(path).parent_path().string();
  TomlTableReader top(root, path, "");
  if (const toml::table* t = top.table("scenario")) {
    TomlTableReader r(*t, path, "scenario");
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
    r.finish();
  }
  if (c.net.empty()) throw InputError(path, 0, "key 'scenario.net' is required (a SUMO .net.xml)");
  c.net = resolve(base, c.net);
  if (const toml::table* t = top.table("demand")) {
    TomlTableReader r(*t, path, "demand");
    r.string("file", c.demand_file);
    c.demand_file = resolve(base, c.demand_file);
    r.strings("levels", c.demand_levels);
    r.integer("max_per_epoch", c.max_per_epoch, 1, 1000);
    r.number("max_wait_min", c.max_wait_min, 0, 1e6);
    r.number("abandon_cost_min", c.abandon_cost_min, 0, 1e6);
    r.boolean("plan_max_wait", c.plan_max_wait);
    if (const toml::table* s = r.table("requests_per_hour")) {
      for (const auto& [key, node] : *s) {
        const std::string level(key.str());
        TomlTableReader lr(*s, path, "demand.requests_per_hour");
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
    r.finish();
  }
  if (c.demand_file.empty() && c.synthetic_order.empty())
    throw InputError(path, 0, "the scenario needs demand: 'demand.file' or a [demand.requests_per_hour] table");
  c.sumo.vtype_file = (fs::path(data_dir()) /
                       "sumo_scenarios" / "taxi.vtype.xml").string();
  if (const toml::table* t = top.table("sumo")) {
    TomlTableReader r(*t, path, "sumo");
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
    r.finish();
  }
  if (const toml::table* t = top.table("run")) {
    TomlTableReader r(*t, path, "run");
    r.choice("world", c.world, names.worlds);
    r.string("policy", c.policy);
    if (!is_controller(c.policy)) r.fail(*t->get("policy"), "policy", "unknown policy '" + c.policy + "'");
    r.finish();
  }
  if (const toml::table* t = top.table("eval")) {
    TomlTableReader r(*t, path, "eval");
    r.strings("policies", c.eval_policies);
    for (const auto& p : c.eval_policies)
      if (!is_controller(p)) r.fail(*t->get("policies"), "policies", "unknown policy '" + p + "'");
    r.strings("demands", c.eval_demands);
    r.integer("episodes", c.eval_episodes, 1, 1000000);
    r.finish();
  }
  if (const toml::table* t = top.table("policies")) {
    TomlTableReader r(*t, path, "policies");
    for (const auto& [key, node] : *t) {
      const std::string name(key.str());
      const PolicyInfo* info = registry.find(name);
      if (!info) r.fail(node, name, "not a registered policy");
      const toml::table* pt = r.table(name);
      TomlTableReader pr(*pt, path, "policies." + name);
      for (const auto& p : info->params) {
        const toml::node* n = pr.get(p.key);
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
      pr.finish();
    }
    r.finish();
  }
  top.finish();
  return c;
}

}  // namespace

ScenarioConfig load_scenario_config(const std::string& path, const ConfigVocabulary& names,
                                    const std::vector<std::string>& sets) {
  if (!fs::exists(path)) throw InputError(path, 0, "cannot open the scenario file");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, static_cast<long>(e.source().begin.line),
                     "not a valid TOML file: " + std::string(e.description()));
  }
  apply_toml_overrides(root, sets);
  try {
    return read_scenario_config(root, path, names);
  } catch (const InputError& e) {
    // A value the command line set is named as given there.
    const std::string what = e.what();
    for (const std::string& set : sets)
      if (what.find("key '" + set.substr(0, set.find('=')) + "'") != std::string::npos)
        throw InputError("--set " + set + ": " + what);
    throw;
  }
}

ScenarioConfig apply_sumo_table(const ScenarioConfig& config) {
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

}  // namespace fleetplay
