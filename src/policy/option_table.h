#pragma once
// One typed declaration per option of a policy: its key (the name users give, and the name of
// the field in the policy's options struct), its type and range or choices, its help, and
// whether --help shows it. The defaults are a preset instance of the struct (rollout and
// rollout-ce: one table, two presets). The registry's parameter list (checking, --help, the
// configuration page) and the struct a factory reads both come from the table, so the two
// cannot disagree.
//   OptionTable<TssOptions> t(TssOptions{});
//   t.integer("samples", &TssOptions::samples, 0, 1e6, "sampled next-epoch request sets");
//   registry.add({"tss", ..., t.params()}, [t](const PolicyEnv& env) { ... t.read(env.params, "tss") ... });
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "policy/policy_params.h"

namespace fleetplay {

// The text of a number as --help and the tables show it (5000, 0.54, 1e+12).
std::string format_param_number(double v);

template <class Options>
class OptionTable {
 public:
  explicit OptionTable(Options defaults) : defaults_(std::move(defaults)) {}

  OptionTable& integer(std::string key, int Options::*field, double lo, double hi, std::string help) {
    return add(PolicyParamInfo::number(std::move(key), defaults_.*field, lo, hi, std::move(help)),
               [field](Options& o, const std::string& v) { o.*field = static_cast<int>(as_number(v)); });
  }
  OptionTable& number(std::string key, double Options::*field, double lo, double hi, std::string help) {
    return add(PolicyParamInfo::number(std::move(key), defaults_.*field, lo, hi, std::move(help)),
               [field](Options& o, const std::string& v) { o.*field = as_number(v); });
  }
  // An integer, or `word` standing for `word_value` in the field (online-play.gnn_steps = all: -1).
  OptionTable& integer_or(std::string key, int Options::*field, std::string word, int word_value, double lo, double hi,
                          std::string help) {
    const std::string def = defaults_.*field == word_value ? word : format_param_number(defaults_.*field);
    return add(PolicyParamInfo::number_or(std::move(key), word, def, lo, hi, std::move(help)),
               [field, word, word_value](Options& o, const std::string& v) {
                 o.*field = v == word ? word_value : static_cast<int>(as_number(v));
               });
  }
  // One of `names`, each naming a value of the field's type (an enum, a bool).
  template <class E>
  OptionTable& choice(std::string key, E Options::*field, std::vector<std::pair<std::string, E>> names, std::string help) {
    std::vector<std::string> words;
    std::string def;
    for (const auto& [w, e] : names) {
      words.push_back(w);
      if (def.empty() && e == defaults_.*field) def = w;
    }
    if (def.empty()) throw std::logic_error("option " + key + ": its default has no name");
    return add(PolicyParamInfo::choice(std::move(key), def, std::move(words), std::move(help)),
               [field, names](Options& o, const std::string& v) {
                 for (const auto& [w, e] : names)
                   if (w == v) o.*field = e;
               });
  }
  OptionTable& base_policy(std::string key, std::string Options::*field, std::string help) {
    return add(PolicyParamInfo::base_policy(std::move(key), defaults_.*field, std::move(help)),
               [field](Options& o, const std::string& v) { o.*field = v; });
  }
  OptionTable& text(std::string key, std::string Options::*field, std::string help) {
    return add(PolicyParamInfo::text(std::move(key), defaults_.*field, std::move(help)),
               [field](Options& o, const std::string& v) { o.*field = v; });
  }
  // The option declared last is accepted and checked but left out of --help: it changes
  // only the speed, or it is kept to reproduce older tables.
  OptionTable& hidden() {
    entries_.back().info.hidden = true;
    return *this;
  }

  std::vector<PolicyParamInfo> params() const {
    std::vector<PolicyParamInfo> p;
    for (const Entry& e : entries_) p.push_back(e.info);
    return p;
  }
  // `policy`'s values in `params`; a key not there keeps its default (a hand-made env).
  Options read(const PolicyParams& params, const std::string& policy) const {
    Options o = defaults_;
    for (const Entry& e : entries_) {
      const std::string key = policy + "." + e.info.key;
      e.set(o, params.has(key) ? params.text(key) : e.info.default_value);
    }
    return o;
  }
  const Options& defaults() const { return defaults_; }

 private:
  struct Entry {
    PolicyParamInfo info;
    std::function<void(Options&, const std::string&)> set;
  };
  static double as_number(const std::string& v) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0') throw std::logic_error("option value is not a number: " + v);
    return x;
  }
  OptionTable& add(PolicyParamInfo info, std::function<void(Options&, const std::string&)> set) {
    for (const Entry& e : entries_)
      if (e.info.key == info.key) throw std::logic_error("option " + info.key + " declared twice");
    entries_.push_back({std::move(info), std::move(set)});
    return *this;
  }

  Options defaults_;
  std::vector<Entry> entries_;
};

}  // namespace fleetplay
