#pragma once
// switches.csv: one row per model switch of an adaptive policy (Sec. III-C), in the order
// they happened within each episode:
//   demand,policy,episode,epoch,time_min,from,to,distance_from,distance_to,radius
#include <string>
#include <vector>

#include "policy/policy.h"

namespace fleetplay {

inline constexpr const char* kSwitchesHeader =
    "demand,policy,episode,epoch,time_min,from,to,distance_from,distance_to,radius";

std::string format_switch_rows(const std::string& demand, const std::string& policy, int episode,
                               const std::vector<ModelSwitch>& switches);
// Writes the header and the rows (a fresh file).
void write_switches_csv(const std::string& path, const std::string& demand, const std::string& policy, int episode,
                        const std::vector<ModelSwitch>& switches);
// "switch at 31:04 (epoch 233): low -> high, W1 to low 0.127 >= theta 0.111, to high 0.041"
std::string describe_switch(const ModelSwitch& s);

}  // namespace fleetplay
