#include "policy/registry.h"

#include <cstdlib>
#include <stdexcept>

#include "util/input_error.h"

namespace fleetplay {

void PolicyRegistry::add(PolicyInfo info, Factory make) {
  if (find(info.name)) throw std::logic_error("policy '" + info.name + "' registered twice");
  infos_.push_back(std::move(info));
  factories_.push_back(std::move(make));
}

const PolicyInfo* PolicyRegistry::find(const std::string& name) const {
  for (const auto& p : infos_)
    if (p.name == name) return &p;
  return nullptr;
}

void PolicyRegistry::check(const std::vector<std::string>& names) const {
  for (const auto& name : names)
    if (!find(name)) throw InputError("unknown policy '" + name + "' (known: " + this->names() + ")");
}

std::string PolicyRegistry::names() const {
  std::string known;
  for (const auto& p : infos_) known += (known.empty() ? "" : ", ") + p.name;
  return known;
}

void PolicyRegistry::check_param(const std::string& policy, const std::string& key, const std::string& value,
                                 const std::string& where) const {
  const std::string prefix = where.empty() ? "" : where + ": ";
  const PolicyInfo* info = find(policy);
  if (!info) throw InputError(prefix + "unknown policy '" + policy + "'");
  for (const auto& p : info->params) {
    if (p.key != key) continue;
    bool ok = false;
    switch (p.kind) {
      case ParamKind::kNumber: {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        ok = end != value.c_str() && *end == '\0' && v >= p.min_value && v <= p.max_value;
        for (const auto& w : p.choices) ok = ok || w == value;
        break;
      }
      case ParamKind::kChoice:
        for (const auto& c : p.choices) ok = ok || c == value;
        break;
      case ParamKind::kBasePolicy: {
        const PolicyInfo* base = find(value);
        ok = base && base->base_capable;
        if (!ok) {
          std::string bases;
          for (const auto& b : infos_)
            if (b.base_capable) bases += (bases.empty() ? "" : ", ") + b.name;
          throw InputError(prefix + policy + "." + key + ": '" + value +
                           (base ? "' cannot serve as a base policy" : "' is not a registered policy") +
                           " (base policies: " + bases + ")");
        }
        break;
      }
      case ParamKind::kText:
        ok = true;
        break;
    }
    if (!ok) throw InputError(prefix + policy + "." + key + ": expected " + p.expected() + ", got '" + value + "'");
    return;
  }
  std::string known;
  for (const auto& p : info->params) known += (known.empty() ? "" : ", ") + p.key;
  throw InputError(prefix + "policy '" + policy + "' has no parameter '" + key + "' (known: " +
                   (known.empty() ? "none" : known) + ")");
}

std::unique_ptr<Policy> PolicyRegistry::make(const std::string& name, const PolicyEnv& env) const {
  check({name});
  size_t i = 0;
  while (infos_[i].name != name) ++i;
  PolicyEnv e = env;
  e.registry = this;
  e.params = with_defaults(name, env.params);
  return factories_[i](e);
}

PolicyParams PolicyRegistry::with_defaults(const std::string& name, PolicyParams params) const {
  check({name});
  for (const auto& p : find(name)->params) {
    const std::string key = name + "." + p.key;
    if (params.has(key)) check_param(name, p.key, params.text(key), "");
    else params.set(key, p.default_value);
  }
  return params;
}

std::string PolicyRegistry::help(const ParamNote& note) const {
  std::string text;
  for (const auto& p : infos_) {
    text += "\n  " + p.name + ": " + p.summary;
    for (const auto& k : p.params)
      if (!k.hidden)
        text += "\n      " + p.name + "." + k.key + " (" + k.expected() + ", default " + k.default_value +
                (note ? note(p.name, k) : std::string()) + "): " + k.help;
  }
  return text;
}

}  // namespace fleetplay
