#include "run/world_registry.h"

#include <algorithm>
#include <stdexcept>

#include "policy/registry.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

// The controller's side of an episode its world dispatches itself: the world shows it no
// taxi, so run_episode never asks it to decide.
class WorldDispatches : public Policy {
 public:
  void decide(const State& state, Rng&, Controls& out) override {
    if (!state.agents.empty()) throw std::logic_error("a world that dispatches itself showed the controller its taxis");
    out.clear();
  }
};

}  // namespace

EpisodeDraw draw_for(const WorldInfo& world, const Scenario& scenario, const DemandSchedule& demand, uint64_t seed) {
  if (!world.own_demand) return draw_episode(scenario, demand, seed);
  EpisodeDraw none;
  none.arrivals.resize(scenario.horizon);
  return none;
}

std::unique_ptr<Policy> world_dispatches() { return std::make_unique<WorldDispatches>(); }

const WorldDispatcher* WorldInfo::dispatcher(const std::string& n) const {
  for (const auto& d : dispatchers)
    if (d.name == n) return &d;
  return nullptr;
}

void WorldRegistry::add(WorldInfo info) {
  if (find(info.name)) throw std::logic_error("world '" + info.name + "' registered twice");
  worlds_.push_back(std::move(info));
}

const WorldInfo* WorldRegistry::find(const std::string& name) const {
  for (const auto& w : worlds_)
    if (w.name == name) return &w;
  return nullptr;
}

const WorldInfo& WorldRegistry::get(const std::string& name) const {
  if (const WorldInfo* w = find(name)) return *w;
  throw InputError("unknown world '" + name + "' (known: " + joined(names()) + ")");
}

std::vector<std::string> WorldRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& w : worlds_) n.push_back(w.name);
  return n;
}

const WorldInfo* WorldRegistry::first_simulator() const {
  for (const auto& w : worlds_)
    if (w.simulator) return &w;
  return nullptr;
}

std::vector<std::string> WorldRegistry::dispatcher_names() const {
  std::vector<std::string> n;
  for (const auto& w : worlds_)
    for (const auto& d : w.dispatchers)
      if (std::find(n.begin(), n.end(), d.name) == n.end()) n.push_back(d.name);
  return n;
}

std::string WorldRegistry::help() const {
  std::string text;
  for (const auto& w : worlds_) text += "\n  " + w.name + ": " + w.summary;
  return text;
}

ScenarioConfig for_world(const ScenarioConfig& config, const WorldInfo& world, const PolicyRegistry& policies) {
  ScenarioConfig c = world.adjust ? world.adjust(config) : config;
  for (const PolicyInfo& p : policies.policies())
    for (const PolicyParamInfo& k : p.params) {
      const auto it = world.policy_defaults.find(k.key);
      if (it != world.policy_defaults.end() && !c.params.has(p.name + "." + k.key)) c.params.set(p.name + "." + k.key, it->second);
    }
  return c;
}

void check_controllers(const std::vector<std::string>& names, const PolicyRegistry& policies,
                       const WorldRegistry& worlds, const WorldInfo& world) {
  for (const std::string& n : names) {
    if (const PolicyInfo* p = policies.find(n)) {
      if (p->clairvoyant && world.own_demand)
        throw InputError("policy '" + n + "' needs every request of the episode in advance; world " + world.name +
                         " learns of them as its persons ask");
      continue;
    }
    if (world.dispatcher(n)) continue;
    std::vector<std::string> where;
    for (const WorldInfo& w : worlds.worlds())
      if (w.dispatcher(n)) where.push_back(w.name);
    if (!where.empty())
      throw InputError("'" + n + "' is a dispatcher of world " + joined(where) + ", not of world " + world.name);
    std::string known = policies.names();
    for (const auto& d : world.dispatchers) known += ", " + d.name;
    throw InputError("unknown policy '" + n + "' (known: " + known + ")");
  }
}

Controller make_controller(const WorldInfo& world, const PolicyRegistry& policies, const std::string& name,
                           const Scenario& scenario, const ScenarioConfig& config, WorldSettings settings,
                           const std::function<PolicyEnv(const World&)>& policy_env) {
  Controller c;
  if (const WorldDispatcher* d = world.dispatcher(name)) {
    settings.dispatcher = d->algorithm;
    c.world = world.make(scenario, config, settings);
    c.policy = world_dispatches();
    return c;
  }
  settings.dispatcher.clear();
  c.world = world.make(scenario, config, settings);
  c.policy = policies.make(name, policy_env(*c.world));
  return c;
}

}  // namespace fleetplay
