#include "app/registries.h"

#include <set>

#include "learn/gnn_policy.h"
#include "policy/core_policies.h"
#include "run/model_world.h"
#include "run/sumo_scenario_world.h"
#include "run/sumo_world.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

const char kSwitching[] = "switching";

// Whether `policy` switches networks when switching.* is set: the switching policy, or one
// that declares a `switching` option not set to off.
bool switches(const PolicyRegistry& registry, const PolicyParams& params, const std::string& policy) {
  if (policy == kSwitching) return true;
  const PolicyInfo* info = registry.find(policy);
  if (!info) return false;
  for (const PolicyParamInfo& k : info->params)
    if (k.key == kSwitching) {
      const std::string key = policy + "." + kSwitching;
      return (params.has(key) ? params.text(key) : k.default_value) != "off";
    }
  return false;
}

}  // namespace

const PolicyRegistry& fleetplay_policies() {
  static const PolicyRegistry registry = [] {
    PolicyRegistry r;
    register_core_policies(r);
    register_learned_policies(r);
    return r;
  }();
  return registry;
}

const WorldRegistry& fleetplay_worlds() {
  static const WorldRegistry registry = [] {
    WorldRegistry r;
    register_model_world(r);
    register_sumo_world(r);
    register_sumo_scenario_world(r);
    return r;
  }();
  return registry;
}

ConfigVocabulary fleetplay_vocabulary() {
  return {&fleetplay_policies(), fleetplay_worlds().names(), fleetplay_worlds().dispatcher_names(), {}};
}

void refuse_unused_switching_params(const PolicyParams& params, const std::vector<std::string>& policies) {
  std::string key;
  for (const auto& [k, v] : params.values)
    if (k.rfind(std::string(kSwitching) + ".", 0) == 0) key = k;
  if (key.empty()) return;
  for (const auto& p : policies)
    if (switches(fleetplay_policies(), params, p)) return;
  std::string list, switchable;
  for (const auto& p : policies) list += (list.empty() ? "" : ", ") + p;
  for (const PolicyInfo& p : fleetplay_policies().policies())
    if (switches(fleetplay_policies(), PolicyParams(), p.name)) switchable += (switchable.empty() ? "" : ", ") + p.name;
  throw InputError(key + " switches the network of " + switchable + "; " + list +
                   " would ignore it (choose one of those policies, or drop the parameter)");
}

void refuse_unused_params(const std::vector<std::string>& assignments, const PolicyParams& params,
                          const std::vector<std::string>& policies) {
  const PolicyRegistry& registry = fleetplay_policies();
  // The policies whose parameters the run reads: those asked for and, transitively, the base
  // policies their base-policy parameters name (set or default).
  std::set<std::string> used;
  std::vector<std::string> todo = policies;
  while (!todo.empty()) {
    const std::string p = todo.back();
    todo.pop_back();
    if (!used.insert(p).second) continue;
    if (const PolicyInfo* info = registry.find(p))
      for (const PolicyParamInfo& k : info->params)
        if (k.kind == ParamKind::kBasePolicy) todo.push_back(params.has(p + "." + k.key) ? params.text(p + "." + k.key) : k.default_value);
  }
  for (const std::string& a : assignments) {
    const std::string policy = a.substr(0, a.find('.'));
    if (policy == kSwitching || used.count(policy)) continue;  // switching.*: refuse_unused_switching_params
    std::string list;
    for (const auto& p : used) list += (list.empty() ? "" : ", ") + p;
    throw InputError("--param " + a + ": the run uses " + list + ", not " + policy + ", so it would do nothing");
  }
}

}  // namespace fleetplay
