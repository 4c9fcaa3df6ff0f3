#pragma once
// Drawing with gnuplot: quoting for its string literals, and running a script through
// util/subprocess (never a shell). The charts and the report share it.
#include <string>

namespace fleetplay {

// Gnuplot string literals: '' inside '...'; \\ and \" inside "...".
std::string gp_single(const std::string& s);
std::string gp_double(const std::string& s);

// Runs gnuplot on the script; false with the reason in `message` when it is not installed
// or fails.
bool run_gnuplot(const std::string& script, std::string* message);

}  // namespace fleetplay
