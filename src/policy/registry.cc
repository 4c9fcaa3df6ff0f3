#include "policy/registry.h"

#include <functional>

#include "policy/greedy.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

struct Entry {
  PolicyInfo info;
  std::function<std::unique_ptr<Policy>(const PolicyEnv&)> make;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> list = {
      {{"greedy", "each free taxi heads for its nearest request, no coordination (the paper's base policy)", {}},
       [](const PolicyEnv& env) { return std::make_unique<GreedyPolicy>(*env.model); }},
  };
  return list;
}

}  // namespace

const std::vector<PolicyInfo>& registered_policies() {
  static const std::vector<PolicyInfo> infos = [] {
    std::vector<PolicyInfo> v;
    for (const auto& e : entries()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

bool is_registered_policy(const std::string& name) {
  for (const auto& e : entries())
    if (e.info.name == name) return true;
  return false;
}

void check_policy_names(const std::vector<std::string>& names) {
  for (const auto& name : names) {
    if (is_registered_policy(name)) continue;
    std::string known;
    for (const auto& e : entries()) known += (known.empty() ? "" : ", ") + e.info.name;
    throw InputError("unknown policy '" + name + "' (known: " + known + ")");
  }
}

std::unique_ptr<Policy> make_policy(const std::string& name, const PolicyEnv& env) {
  check_policy_names({name});
  for (const auto& e : entries())
    if (e.info.name == name) return e.make(env);
  return nullptr;
}

}  // namespace fleetplay
