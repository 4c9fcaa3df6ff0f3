#include "app/policies.h"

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

std::unique_ptr<World> make_world(const std::string& name, const Scenario& scenario, const SumoWorldOptions& sumo) {
  if (name == "model") return std::make_unique<ModelWorld>(scenario);
  if (name == "sumo") return std::make_unique<SumoWorld>(scenario, sumo);
  throw InputError("unknown world '" + name + "' (expected model or sumo)");
}

}  // namespace fleetplay
