#include "run/switches_writer.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "util/input_error.h"

namespace fleetplay {

std::string format_switch_rows(const std::string& demand, const std::string& policy, int episode,
                               const std::vector<ModelSwitch>& switches) {
  std::string out;
  char line[512];
  for (const ModelSwitch& s : switches) {
    std::snprintf(line, sizeof line, "%s,%s,%d,%d,%.4f,%s,%s,%.6f,%.6f,%.6f\n", demand.c_str(), policy.c_str(), episode,
                  s.epoch, s.time_s / 60.0, s.from.c_str(), s.to.c_str(), s.distance_from, s.distance_to, s.radius);
    out += line;
  }
  return out;
}

void write_switches_csv(const std::string& path, const std::string& demand, const std::string& policy, int episode,
                        const std::vector<ModelSwitch>& switches) {
  std::ofstream out(path);
  out << kSwitchesHeader << "\n" << format_switch_rows(demand, policy, episode, switches);
  out.flush();  // a full disk shows here, not in the destructor
  if (!out) throw InputError(path, 0, "cannot write the switches");
}

std::string describe_switch(const ModelSwitch& s) {
  const int seconds = static_cast<int>(std::lround(s.time_s));
  char line[512];
  std::snprintf(line, sizeof line, "switch at %d:%02d (epoch %d): %s -> %s, W1 to %s %.3f >= theta %.3f, to %s %.3f",
                seconds / 60, seconds % 60, s.epoch, s.from.c_str(), s.to.c_str(), s.from.c_str(), s.distance_from,
                s.radius, s.to.c_str(), s.distance_to);
  return line;
}

}  // namespace fleetplay
