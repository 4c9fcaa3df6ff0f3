#include "policy/policy_params.h"

#include "policy/option_table.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace fleetplay {

std::string format_param_number(double v) {
  char buf[32];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {  // whole numbers as written: 5000, not 5e+03
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.17g", v);
  // The shortest text that reads back to the same double, for messages and --help.
  for (int precision = 1; precision < 17; ++precision) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", precision, v);
    if (std::strtod(shorter, nullptr) == v) return shorter;
  }
  return buf;
}

namespace {

std::string format_number(double v) { return format_param_number(v); }

PolicyParamInfo declared(std::string key, ParamKind kind, std::string default_value, std::string help) {
  PolicyParamInfo p;
  p.key = std::move(key);
  p.kind = kind;
  p.default_value = std::move(default_value);
  p.help = std::move(help);
  return p;
}

}  // namespace

PolicyParamInfo PolicyParamInfo::number(std::string key, double default_value, double min_value, double max_value,
                                        std::string help) {
  PolicyParamInfo p = declared(std::move(key), ParamKind::kNumber, format_number(default_value), std::move(help));
  p.min_value = min_value;
  p.max_value = max_value;
  return p;
}

PolicyParamInfo PolicyParamInfo::number_or(std::string key, std::string word, std::string default_value,
                                           double min_value, double max_value, std::string help) {
  PolicyParamInfo p = number(std::move(key), 0, min_value, max_value, std::move(help));
  p.default_value = std::move(default_value);
  p.choices = {std::move(word)};
  return p;
}

PolicyParamInfo PolicyParamInfo::choice(std::string key, std::string default_value, std::vector<std::string> choices,
                                        std::string help) {
  PolicyParamInfo p = declared(std::move(key), ParamKind::kChoice, std::move(default_value), std::move(help));
  p.choices = std::move(choices);
  return p;
}

PolicyParamInfo PolicyParamInfo::base_policy(std::string key, std::string default_value, std::string help) {
  return declared(std::move(key), ParamKind::kBasePolicy, std::move(default_value), std::move(help));
}

PolicyParamInfo PolicyParamInfo::text(std::string key, std::string default_value, std::string help) {
  return declared(std::move(key), ParamKind::kText, std::move(default_value), std::move(help));
}

std::string PolicyParamInfo::expected() const {
  switch (kind) {
    case ParamKind::kNumber: {
      std::string s = "a number in [" + format_number(min_value) + ", " + format_number(max_value) + "]";
      for (const std::string& w : choices) s += " or " + w;
      return s;
    }
    case ParamKind::kChoice: {
      std::string s = "one of ";
      for (size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
      return s;
    }
    case ParamKind::kBasePolicy:
      return "a policy that can serve as a base policy";
    case ParamKind::kText:
      return "text";
  }
  return "";
}

void PolicyParams::set(const std::string& key, double value) { values[key] = format_number(value); }

const std::string& PolicyParams::text(const std::string& key) const {
  const auto it = values.find(key);
  if (it == values.end()) throw std::logic_error("policy parameter '" + key + "' read but not declared");
  return it->second;
}

double PolicyParams::number(const std::string& key) const {
  const std::string& v = text(key);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0') throw std::logic_error("policy parameter '" + key + "' is not a number: " + v);
  return x;
}

}  // namespace fleetplay
