#include "app/policies.h"

#include <set>

#include "learn/gnn_policy.h"
#include "policy/core_policies.h"
#include "run/model_world.h"
#include "util/input_error.h"

namespace fleetplay {

const PolicyRegistry& fleetplay_policies() {
  static const PolicyRegistry registry = [] {
    PolicyRegistry r;
    register_core_policies(r);
    register_sumo_dispatchers(r);
    register_learned_policies(r);
    return r;
  }();
  return registry;
}

void refuse_unused_switching_params(const PolicyParams& params, const std::vector<std::string>& policies) {
  std::string key;
  for (const auto& [k, v] : params.values)
    if (k.rfind("switching.", 0) == 0) key = k;
  if (key.empty()) return;
  for (const auto& p : policies) {
    const bool off = params.has(p + ".switching") && params.text(p + ".switching") == "off";
    if (p == "switching" || ((p == "gnn" || p == "online-play") && !off)) return;
  }
  std::string list;
  for (const auto& p : policies) list += (list.empty() ? "" : ", ") + p;
  throw InputError(key + " switches the network of gnn, online-play or switching; " + list +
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
    if (policy == "switching" || used.count(policy)) continue;  // switching.*: refuse_unused_switching_params
    std::string list;
    for (const auto& p : used) list += (list.empty() ? "" : ", ") + p;
    throw InputError("--param " + a + ": the run uses " + list + ", not " + policy + ", so it would do nothing");
  }
}

std::unique_ptr<World> make_world(const std::string& name, const Scenario& scenario, const SumoWorldOptions& sumo) {
  if (name == "model") return std::make_unique<ModelWorld>(scenario);
  if (name == "sumo") return std::make_unique<SumoWorld>(scenario, sumo);
  throw InputError("unknown world '" + name + "' (expected model or sumo)");
}

}  // namespace fleetplay
