#pragma once
// Scenario-file keys set from the command line (`--set scenario.taxis=250`): each SECTION.KEY
// = a TOML value replaces (or adds) that key before the file is read, so it is checked like
// the file's own keys.
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace fleetplay {

// Applies each "TABLE.KEY=VALUE" (TABLE may be dotted: "policies.rollout.samples"); VALUE is
// TOML (5, 2.5, true, "text", ["a", "b"]), a bare word is taken as a string. Throws
// InputError naming the override that is not of that form.
void apply_toml_overrides(toml::table& root, const std::vector<std::string>& sets);

}  // namespace fleetplay
