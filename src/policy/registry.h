#pragma once
// Policies by name: the one place that lists them all.
#include <memory>
#include <string>
#include <vector>

#include "policy/policy.h"

namespace fleetplay {

struct PolicyParamInfo {
  std::string key;  // read by the policy as "<policy>.<key>"
  double default_value, min_value, max_value;
  std::string help;
};

struct PolicyInfo {
  std::string name;
  std::string summary;
  std::vector<PolicyParamInfo> params;
};

const std::vector<PolicyInfo>& registered_policies();
bool is_registered_policy(const std::string& name);
// Throws InputError naming the known policies for an unknown name.
std::unique_ptr<Policy> make_policy(const std::string& name, const PolicyEnv& env);
// Checks each name; throws InputError for the first unknown one.
void check_policy_names(const std::vector<std::string>& names);

}  // namespace fleetplay
