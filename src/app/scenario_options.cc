#include <sstream>

#include "app/commands.h"

#include "app/registries.h"
#include "config/sumocfg_scenario.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {
std::vector<std::string>& arguments() {
  static std::vector<std::string> args;
  return args;
}
}  // namespace

const std::vector<std::string>& command_line() { return arguments(); }
void set_command_line(int argc, char** argv) { arguments().assign(argv, argv + argc); }

std::vector<std::string> split_nonempty(const std::string& s, char separator) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, separator);)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string policy_help() {
  const WorldRegistry& worlds = fleetplay_worlds();
  // A key a world gives another default says so: "default count; world sumo: queue".
  std::string text = fleetplay_policies().help([&](const std::string&, const PolicyParamInfo& k) {
    std::string note;
    for (const WorldInfo& w : worlds.worlds()) {
      const auto it = w.policy_defaults.find(k.key);
      if (it != w.policy_defaults.end() && it->second != k.default_value) note += "; world " + w.name + ": " + it->second;
    }
    return note;
  });
  for (const WorldInfo& w : worlds.worlds())
    for (const WorldDispatcher& d : w.dispatchers) text += "\n  " + d.name + " (world " + w.name + "): " + d.summary;
  return text;
}

CLI::Option* add_world_option(CLI::App& cmd, std::string& world, const std::string& what) {
  const WorldRegistry& worlds = fleetplay_worlds();
  return cmd.add_option("--world", world, what + ":" + worlds.help())->check(CLI::IsMember(worlds.names()));
}

ScenarioConfig ScenarioOptions::load_for(const std::string& world) const {
  return for_world(load(), fleetplay_worlds().get(world), fleetplay_policies());
}

void ScenarioOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--config", config, "scenario file (TOML); default: the embedded downtown grid");
  cmd.add_option("--seed", seed, "base random seed (overrides scenario.seed)")->check(CLI::NonNegativeNumber);
  cmd.add_option("--taxis", taxis, "fleet size (overrides scenario.taxis)")->check(CLI::Range(1, 1000));
  cmd.add_option("--horizon", horizon, "decision epochs per episode (overrides scenario.horizon)")
      ->check(CLI::Range(1, 100000));
  cmd.add_option("--max-wait", max_wait_min,
                 "minutes a request waits at most before it leaves (overrides demand.max_wait_min; 0: never)")
      ->check(CLI::Range(0.0, 1e6));
  cmd.add_flag("--unplanned-max-wait", unplanned_max_wait,
               "requests leave after the maximum wait, but the planning model is not told (demand.plan_max_wait = false)");
  cmd.add_option("--set", sets,
                 "a scenario-file key TABLE.KEY=VALUE, e.g. scenario.taxis=250 or demand.max_wait_min=10 (repeatable; "
                 "docs/configuration.md lists them)");
  cmd.add_option("--param", params, "policy parameter POLICY.KEY=VALUE, e.g. rollout.samples=500 or rollout.base=auction "
                 "(repeatable; each policy's keys are listed with --policy)");
}

void ScenarioOptions::add_sumocfg_to(CLI::App& cmd) {
  cmd.add_option("--sumocfg", sumocfg,
                 "run a SUMO scenario as it is (world sumo-scenario): its own taxis (has.taxi.device) and persons "
                 "(taxi rides), no scenario file needed; waits from SUMO's tripinfo")
      ->check(CLI::ExistingFile);
}

ScenarioConfig ScenarioOptions::load() const {
  ScenarioConfig c = load_scenario_config(config.empty() ? default_config_path() : config, fleetplay_vocabulary(), sets);
  if (!sumocfg.empty()) {
    c = sumocfg_scenario_config(sumocfg, c, demand_file);
    // The embedded default runs switching over networks trained for its own grid, which a
    // user's map does not have: without a scenario file of theirs a user's scenario runs the
    // paper's base policy (as good as any measured there, docs/results/sumo-native).
    if (config.empty()) c.policy = "greedy";
  }
  if (seed >= 0) c.seed = static_cast<uint64_t>(seed);
  if (taxis > 0) c.taxis = taxis;
  if (horizon > 0) c.horizon = horizon;
  if (max_wait_min >= 0) c.max_wait_min = max_wait_min;
  if (unplanned_max_wait) {
    if (c.max_wait_min <= 0)
      throw InputError("--unplanned-max-wait needs a maximum wait (--max-wait MIN or demand.max_wait_min)");
    c.plan_max_wait = false;
  }
  for (const auto& p : params) apply_param_override(c, p, fleetplay_policies());
  return c;
}

}  // namespace fleetplay
