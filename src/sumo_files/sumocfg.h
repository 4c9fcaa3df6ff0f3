#pragma once
// What a user's SUMO configuration (.sumocfg) loads, as far as fleetplay needs to know it
// before SUMO starts: its route and additional files.
#include <string>
#include <vector>

namespace fleetplay {

// The files the configuration's <input> option lists ("a.xml,b.xml" or space-separated),
// resolved against the configuration's folder, in the order SUMO loads them. Empty when the
// option is absent; InputError when the configuration is missing or not readable XML.
std::vector<std::string> sumocfg_files(const std::string& sumocfg, const std::string& option);

// The value of `option` wherever the configuration sets it (any section), "" when unset.
std::string sumocfg_option(const std::string& sumocfg, const std::string& option);
// A time option (begin, end) in seconds; `fallback` when unset. InputError for a value that
// is not a number of seconds.
double sumocfg_seconds(const std::string& sumocfg, const std::string& option, double fallback);
// Its net file (absolute), which must exist.
std::string sumocfg_net_file(const std::string& sumocfg);

// Its additional files, each of which must exist (InputError naming the configuration and
// the missing file): what SUMO and the plan's light programs load.
std::vector<std::string> sumocfg_additional_files(const std::string& sumocfg);

}  // namespace fleetplay
