#include "config/toml_overrides.h"

#include "util/input_error.h"

namespace fleetplay {

void apply_toml_overrides(toml::table& root, const std::vector<std::string>& sets) {
  for (const std::string& set : sets) {
    const size_t eq = set.find('=');
    const std::string path = set.substr(0, eq);
    const size_t dot = path.rfind('.');
    if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == path.size())
      throw InputError("--set expects TABLE.KEY=VALUE (e.g. scenario.taxis=250), got '" + set + "'");
    const std::string text = set.substr(eq + 1);
    toml::table value;
    try {
      value = toml::parse("v = " + text, "--set " + set);
    } catch (const toml::parse_error&) {
      // A bare word ("sumo", a file name) is meant as a string.
      value = toml::parse("v = \"\"", "--set " + set);
      value.insert_or_assign("v", text);
    }
    toml::table* table = &root;
    size_t begin = 0;
    for (size_t end; (end = path.find('.', begin)) != std::string::npos && end <= dot; begin = end + 1) {
      const std::string part = path.substr(begin, end - begin);
      toml::node* next = table->get(part);
      if (!next) next = &table->insert(part, toml::table{}).first->second;
      if (!next->is_table())
        throw InputError("--set " + set + ": '" + part + "' is a value in the scenario file, not a table");
      table = next->as_table();
    }
    table->insert_or_assign(path.substr(dot + 1), *value.get("v"));
  }
}

}  // namespace fleetplay
