#include "config/toml_table_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "util/input_error.h"

namespace fleetplay {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string joined(const std::vector<std::string>& items, const std::string& quote = "") {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + quote + i + quote;
  return s;
}

}  // namespace

TomlTableReader::TomlTableReader(const toml::table& table, std::string file, std::string where)
    : table_(table), file_(std::move(file)), where_(std::move(where)) {}

long TomlTableReader::line_of(const toml::node& n) const { return static_cast<long>(n.source().begin.line); }

std::string TomlTableReader::qualified(const std::string& key) const {
  return where_.empty() ? key : where_ + "." + key;
}

void TomlTableReader::fail(const toml::node& n, const std::string& key, const std::string& what) const {
  throw InputError(file_, line_of(n), "key '" + qualified(key) + "': " + what);
}

const toml::node* TomlTableReader::get(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  return table_.get(key);
}

void TomlTableReader::string(const std::string& key, std::string& out) {
  if (const toml::node* n = get(key)) {
    if (!n->is_string()) fail(*n, key, "expected a string");
    out = n->as_string()->get();
  }
}

void TomlTableReader::choice(const std::string& key, std::string& out, const std::vector<std::string>& choices) {
  std::string v = out;
  string(key, v);
  if (std::find(choices.begin(), choices.end(), v) == choices.end())
    fail(*table_.get(key), key, "expected " + joined(choices, "\"") + ", got \"" + v + "\"");
  out = v;
}

void TomlTableReader::integer(const std::string& key, int& out, long lo, long hi) {
  if (const toml::node* n = get(key)) {
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!n->is_integer()) fail(*n, key, "expected an integer in " + range);
    const int64_t v = n->as_integer()->get();
    if (v < lo || v > hi) fail(*n, key, "expected an integer in " + range + ", got " + std::to_string(v));
    out = static_cast<int>(v);
  }
}

void TomlTableReader::boolean(const std::string& key, bool& out) {
  if (const toml::node* n = get(key)) {
    if (!n->is_boolean()) fail(*n, key, "expected true or false");
    out = n->as_boolean()->get();
  }
}

void TomlTableReader::number(const std::string& key, double& out, double lo, double hi) {
  if (const toml::node* n = get(key)) {
    double v;
    if (n->is_integer()) v = static_cast<double>(n->as_integer()->get());
    else if (n->is_floating_point()) v = n->as_floating_point()->get();
    else fail(*n, key, "expected a number");
    if (!(v >= lo && v <= hi)) fail(*n, key, "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
    out = v;
  }
}

void TomlTableReader::whole_number(const std::string& key, double& out, double lo, double hi) {
  number(key, out, lo, hi);
  if (const toml::node* n = get(key); n && out != std::floor(out))
    fail(*n, key, "expected a whole number in [" + fmt(lo) + ", " + fmt(hi) + "] (SUMO steps 1 s), got " + fmt(out));
}

void TomlTableReader::strings(const std::string& key, std::vector<std::string>& out) {
  if (const toml::node* n = get(key)) {
    const toml::array* a = n->as_array();
    if (!a) fail(*n, key, "expected an array of strings");
    out.clear();
    for (const toml::node& item : *a) {
      if (!item.is_string()) fail(item, key, "expected an array of strings");
      out.push_back(item.as_string()->get());
    }
  }
}

const toml::table* TomlTableReader::table(const std::string& key) {
  if (const toml::node* n = get(key)) {
    if (!n->is_table()) fail(*n, key, "expected a table");
    return n->as_table();
  }
  return nullptr;
}

void TomlTableReader::finish() const {
  for (const auto& [key, node] : table_)
    if (std::find(known_.begin(), known_.end(), std::string(key.str())) == known_.end())
      throw InputError(file_, line_of(node), "unknown key '" + qualified(std::string(key.str())) + "' (expected " +
                                                 (known_.empty() ? std::string("no keys") : joined(known_)) + ")");
}

}  // namespace fleetplay
