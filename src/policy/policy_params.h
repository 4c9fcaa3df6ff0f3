#pragma once
// Named parameters of policies ("rollout.samples" = 5000, "rollout.base" = "auction"), from
// the config file and the command line, as text. Each policy declares its keys with a kind
// (PolicyParamInfo, made by an OptionTable); the registry checks values against them and
// fills in the defaults, so a policy reads every declared key and never guesses a fallback.
#include <map>
#include <string>
#include <vector>

namespace fleetplay {

enum class ParamKind {
  kNumber,      // a number within [min_value, max_value], or one of `choices` (words such as "auto")
  kChoice,      // one of `choices`
  kBasePolicy,  // the name of a registered policy that can serve as a base policy
  kText,        // free text (a path, ...)
};

struct PolicyParamInfo {
  std::string key;  // read by the policy as "<policy>.<key>"
  ParamKind kind = ParamKind::kNumber;
  std::string default_value;
  double min_value = 0, max_value = 0;  // kNumber
  std::vector<std::string> choices;     // kChoice; kNumber: words it takes beside numbers
  std::string help;
  // Accepted and checked, but not in --help: speed-only, or kept to reproduce older tables.
  bool hidden = false;

  static PolicyParamInfo number(std::string key, double default_value, double min_value, double max_value,
                                std::string help);
  // A number, or `word` (e.g. "auto": the policy decides from the scenario).
  static PolicyParamInfo number_or(std::string key, std::string word, std::string default_value, double min_value,
                                   double max_value, std::string help);
  static PolicyParamInfo choice(std::string key, std::string default_value, std::vector<std::string> choices,
                                std::string help);
  static PolicyParamInfo base_policy(std::string key, std::string default_value, std::string help);
  static PolicyParamInfo text(std::string key, std::string default_value, std::string help);
  // "number in [1, 1e7]", "one of stochastic, certainty-equivalent", ... for messages and --help.
  std::string expected() const;
};

struct PolicyParams {
  std::map<std::string, std::string> values;  // "policy.key" -> value

  void set(const std::string& key, const std::string& value) { values[key] = value; }
  void set(const std::string& key, double value);
  bool has(const std::string& key) const { return values.count(key) != 0; }
  // The value of a key the registry has filled in; throws std::logic_error when absent
  // (a policy reading a key it did not declare).
  const std::string& text(const std::string& key) const;
  double number(const std::string& key) const;
  int integer(const std::string& key) const { return static_cast<int>(number(key)); }
};

}  // namespace fleetplay
