#pragma once
#include <string>

namespace fleetplay {

// A change of the network an adaptive policy decides with (Sec. III-C): the demand estimate
// left the active model's ambiguity set and `to` was nearest (a row of switches.csv).
struct ModelSwitch {
  int epoch = 0;          // the decision epoch that used `to` first
  double time_s = 0;      // its simulated time
  std::string from, to;   // model names (their demand levels)
  double distance_from = 0, distance_to = 0;  // W1 of the estimate to each centre
  double radius = 0;      // theta
};

}  // namespace fleetplay
