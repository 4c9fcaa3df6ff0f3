// `fleetplay reference`: every policy's options and every world, in Markdown, from the
// registries' own declarations: docs/configuration.md holds its output (a test keeps the two
// the same).
#include <cstdio>

#include "app/commands.h"
#include "app/registries.h"

namespace fleetplay {
namespace {

std::string escaped(std::string s) {
  for (size_t at = 0; (at = s.find('|', at)) != std::string::npos; at += 2) s.replace(at, 1, "\\|");
  return s;
}

}  // namespace

std::string configuration_reference() {
  std::string out = "## Policies and their options\n\n"
                    "Set as `--param POLICY.KEY=VALUE` or in a `[policies.POLICY]` table of a scenario file. Hidden "
                    "options change only the speed or reproduce older tables; `--help` leaves them out.\n";
  const WorldRegistry& worlds = fleetplay_worlds();
  for (const PolicyInfo& p : fleetplay_policies().policies()) {
    out += "\n### " + p.name + "\n\n" + escaped(p.summary) + "." + (p.base_capable ? " Can be a base policy." : "") + "\n";
    if (p.params.empty()) {
      out += "\nNo options.\n";
      continue;
    }
    out += "\n| key | value | default | |\n|---|---|---|---|\n";
    for (const PolicyParamInfo& k : p.params) {
      std::string def = k.default_value;
      for (const WorldInfo& w : worlds.worlds()) {
        const auto it = w.policy_defaults.find(k.key);
        if (it != w.policy_defaults.end() && it->second != k.default_value) def += "; world " + w.name + ": " + it->second;
      }
      out += "| `" + k.key + "`" + (k.hidden ? " (hidden)" : "") + " | " + escaped(k.expected()) + " | " + escaped(def) +
             " | " + escaped(k.help) + " |\n";
    }
  }
  out += "\n## Worlds\n\nChosen with `--world` or `run.world`.\n";
  for (const WorldInfo& w : worlds.worlds()) {
    out += "\n### " + w.name + "\n\n" + escaped(w.summary) + ".";
    if (w.simulator) out += " Drives a simulator: takes `--bridge`, `--gui`, `--connect`, `--verbose`.";
    if (!w.thread_safe) out += " Its episodes run in worker processes.";
    if (w.own_demand) out += " Brings its own taxis and requests.";
    out += "\n";
    if (!w.dispatchers.empty()) {
      out += "\nIts own dispatchers, named like policies:";
      for (const WorldDispatcher& d : w.dispatchers) out += " `" + d.name + "`";
      out += ".\n";
    }
    if (!w.policy_defaults.empty()) {
      out += "\nIts defaults for the policies' options:";
      for (const auto& [key, value] : w.policy_defaults) out += " `" + key + " = " + value + "`";
      out += ".\n";
    }
  }
  return out;
}

Command add_reference_command(CLI::App& app) {
  app.add_subcommand("reference",
                     "Print every policy's options and every world, in Markdown, from their declarations (what "
                     "docs/configuration.md holds)");
  return [] {
    std::fputs(configuration_reference().c_str(), stdout);
    return 0;
  };
}

}  // namespace fleetplay
