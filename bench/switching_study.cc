// How the switching rule (DemandSwitcher: window W, hysteresis, radius theta) behaves on the
// default map's demand levels, arrivals only (no taxis: the rule sees nothing else):
//  - stationary demand at each level for many hours: switches per hour (all false);
//  - a change low -> high: minutes until the estimate leaves low's set and until the switch,
//    and how many switches the hour after the change makes (1 is right).
// Output: a Markdown table for BENCHMARKS.md. Usage: switching_study [hours] [changes]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "demand/categorical.h"
#include "demand/demand_model.h"
#include "demand/demand_switcher.h"
#include "demand/wasserstein.h"
#include "util/rng.h"

using namespace fleetplay;

namespace {

struct Level {
  std::string name;
  std::vector<double> eta;
};

struct Stationary {
  double switches_per_hour = 0;
};

// Minutes of `demand` (one entry per minute: which level) through a fresh switcher.
int run(DemandSwitcher& switcher, const std::vector<Categorical>& levels, const std::vector<int>& minutes, int initial,
        Rng& rng, int* first_leave, int* first_switch, int from_minute) {
  switcher.reset(initial);
  int switches = 0;
  *first_leave = *first_switch = -1;
  for (int k = 0; k < static_cast<int>(minutes.size()); ++k) {
    auto s = switcher.update(k, k * 60.0);  // the decision at the start of minute k
    if (k >= from_minute) {
      if (*first_leave < 0 && switcher.distance(initial) >= switcher.radius()) *first_leave = k - from_minute;
      if (s) {
        ++switches;
        if (*first_switch < 0) *first_switch = k - from_minute;
      }
    }
    switcher.observe(k * 60.0, levels[minutes[k]].sample(rng));
  }
  return switches;
}

}  // namespace

int main(int argc, char** argv) {
  const int hours = argc > 1 ? std::atoi(argv[1]) : 500;
  const int changes = argc > 2 ? std::atoi(argv[2]) : 500;
  const int b = 6;
  const std::vector<Level> all = {{"low", truncated_poisson_with_mean(3 / 60.0, b)},
                                  {"medium", truncated_poisson_with_mean(9 / 60.0, b)},
                                  {"high", truncated_poisson_with_mean(25 / 60.0, b)}};
  std::vector<Categorical> sampler;
  for (const auto& l : all) sampler.emplace_back(l.eta);
  struct Library {
    std::string name;
    std::vector<int> members;  // into `all`
  };
  const std::vector<Library> libraries = {{"low,high", {0, 2}}, {"low,medium,high", {0, 1, 2}}};
  std::printf("| library | log | theta | W min | confirm min | hold min | false switches/h low | medium | high | "
              "low->high: leaves low (min, mean) | first switch (mean) | p90 | switches in the hour after |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& lib : libraries) {
    std::vector<std::vector<double>> centres;
    std::vector<std::string> names;
    for (int i : lib.members) centres.push_back(all[i].eta), names.push_back(all[i].name);
    for (LogBase base : {LogBase::kTen, LogBase::kE}) {
      const double theta = q_valid_radius(b, 0.54, 5000, base);
      struct Setting {
        int window;
        double confirm, hold;
      };
      std::vector<Setting> settings;
      for (int window : {10, 20, 30, 45, 60})
        for (double confirm : {0.0, 2.0, 5.0}) settings.push_back({window, confirm, 0});
      for (double hold : {15.0, 30.0}) settings.push_back({30, 2, hold});
      for (const Setting& st : settings) {
        const int window = st.window;
        const double confirm = st.confirm;
        {
          DemandSwitcher switcher(centres, names, 60.0, {window, confirm, theta, st.hold});
          Rng rng(mix_seed(1, static_cast<uint64_t>(window * 100 + confirm)));
          double per_hour[3];
          for (int level = 0; level < 3; ++level) {
            // Start on the library model nearest the level (its own where it has one).
            int initial = 0;
            double best = 1e9;
            for (size_t i = 0; i < centres.size(); ++i) {
              const double d = wasserstein1(all[level].eta, centres[i]);
              if (d < best) best = d, initial = static_cast<int>(i);
            }
            int leave, first;
            const int n = run(switcher, sampler, std::vector<int>(hours * 60, level), initial, rng, &leave, &first, window);
            per_hour[level] = n / static_cast<double>(hours);
          }
          double leave_sum = 0, switch_sum = 0, count_sum = 0;
          std::vector<int> firsts;
          int left = 0;
          for (int c = 0; c < changes; ++c) {
            std::vector<int> minutes(window + 60, 0);  // a full window of low, then an hour of high
            for (int k = window; k < window + 60; ++k) minutes[k] = 2;
            int leave, first;
            count_sum += run(switcher, sampler, minutes, 0, rng, &leave, &first, window);
            if (leave >= 0) leave_sum += leave, ++left;
            firsts.push_back(first < 0 ? 60 : first);
            switch_sum += first < 0 ? 60 : first;
          }
          std::sort(firsts.begin(), firsts.end());
          std::printf("| %s | %s | %.4f | %d | %g | %g | %.3f | %.3f | %.3f | %.1f | %.1f | %d | %.2f |\n", lib.name.c_str(),
                      log_base_name(base), theta, window, confirm, st.hold, per_hour[0], per_hour[1], per_hour[2],
                      left ? leave_sum / left : -1.0, switch_sum / changes, firsts[firsts.size() * 9 / 10],
                      count_sum / changes);
        }
      }
    }
  }
  return 0;
}
