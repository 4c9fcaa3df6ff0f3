#pragma once
// Policies by name. The registry is open: the core registers its policies
// (register_core_policies), the SUMO world its dispatchers, src/learn/ the learned ones, and
// src/app/ assembles them by explicit calls (a static library link would drop static
// initialisers). Parameters are checked here against each policy's declared keys.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "policy/policy.h"

namespace fleetplay {

struct PolicyInfo {
  std::string name;
  std::string summary;
  std::vector<PolicyParamInfo> params;
  bool base_capable = false;  // deterministic and clonable: usable as rollout.base
  bool clairvoyant = false;   // needs the episode's future requests (wants_foresight)
};

class PolicyRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Policy>(const PolicyEnv&)>;

  // Throws std::logic_error for a name registered twice.
  void add(PolicyInfo info, Factory make);
  const std::vector<PolicyInfo>& policies() const { return infos_; }
  const PolicyInfo* find(const std::string& name) const;
  // Throws InputError naming the known policies for an unknown name.
  void check(const std::vector<std::string>& names) const;
  // The registered names, comma-separated (for messages).
  std::string names() const;
  // Builds `name` with `env`; the declared parameters the caller did not set get their
  // defaults, and every set value is checked (InputError). env.registry is set to this.
  std::unique_ptr<Policy> make(const std::string& name, const PolicyEnv& env) const;
  // `params` with `name`'s declared keys that are not set filled in with their defaults, and
  // the set ones checked (InputError): what make() hands the policy.
  PolicyParams with_defaults(const std::string& name, PolicyParams params) const;
  // Checks "policy.key" = value against the declaration; throws InputError with `where`
  // ("FILE:LINE" or "--param") in front.
  void check_param(const std::string& policy, const std::string& key, const std::string& value,
                   const std::string& where) const;
  // "name: summary" lines with their parameters (not the hidden ones), for --help; `note`
  // may add to a parameter's default (e.g. "; world sumo: queue").
  using ParamNote = std::function<std::string(const std::string& policy, const PolicyParamInfo& param)>;
  std::string help(const ParamNote& note = nullptr) const;

 private:
  std::vector<PolicyInfo> infos_;
  std::vector<Factory> factories_;
};

}  // namespace fleetplay
