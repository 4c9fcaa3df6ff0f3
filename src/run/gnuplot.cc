#include "run/gnuplot.h"

#include "util/subprocess.h"

namespace fleetplay {

std::string gp_single(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gp_double(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool run_gnuplot(const std::string& script, std::string* message) {
  const SubprocessResult r = run_subprocess({"gnuplot", script});
  if (!r.started) {
    if (message) *message = "gnuplot not found: wrote " + script + " but no picture";
    return false;
  }
  if (r.exit_code != 0) {
    if (message) *message = "gnuplot failed on " + script + ": " + r.output;
    return false;
  }
  return true;
}

}  // namespace fleetplay
