#include "run/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "run/gnuplot.h"
#include "run/results_writer.h"

namespace fleetplay {

bool write_chart(const std::vector<ResultRow>& rows, const std::string& dir, const std::string& title,
                 std::string* message) {
  const std::vector<PolicySummary> sums = summarise(rows);
  std::vector<std::string> demands, policies;
  for (const auto& s : sums) {
    if (std::find(demands.begin(), demands.end(), s.demand) == demands.end()) demands.push_back(s.demand);
    if (std::find(policies.begin(), policies.end(), s.policy) == policies.end()) policies.push_back(s.policy);
  }
  // One row per demand level, one column per policy: normalised wait (raw mean in a comment).
  std::ofstream dat(dir + "/chart.dat");
  dat << "demand";
  for (const auto& p : policies) dat << ' ' << p;
  dat << '\n';
  for (const auto& d : demands) {
    double lo = 1e300, hi = -1e300;
    for (const auto& s : sums)
      if (s.demand == d) lo = std::min(lo, s.mean_total_wait_min), hi = std::max(hi, s.mean_total_wait_min);
    char label[128];
    std::snprintf(label, sizeof label, "\"%s\\n(%.1f / %.1f min)\"", d.c_str(), lo, hi);
    dat << label;
    for (const auto& p : policies)
      for (const auto& s : sums)
        if (s.demand == d && s.policy == p) dat << ' ' << (std::isnan(s.normalised) ? 0.0 : s.normalised);
    dat << '\n';
  }
  dat.close();
  std::ofstream gp(dir + "/chart.gp");
  gp << "set terminal pngcairo size 900,520 font 'sans,11'\n"
     << "set output " << gp_single(dir + "/chart.png") << "\n"
     << "set title " << gp_double(title) << " noenhanced\n"
     << "set ylabel 'normalised total wait (0 = best, 1 = worst)'\n"
     << "set xlabel 'demand level (min / max mean total wait)'\n"
     << "set yrange [0:1.15]\nset style data histograms\nset style histogram clustered gap 1\n"
     << "set style fill solid 0.85 border -1\nset boxwidth 0.9\nset key outside right top noenhanced\n"
     << "set grid ytics\nset xtics noenhanced\n"
     << "plot for [i=2:" << policies.size() + 1 << "] " << gp_single(dir + "/chart.dat") << " using i:xtic(1) title columnheader(i)\n";
  gp.close();
  return run_gnuplot(dir + "/chart.gp", message);
}

}  // namespace fleetplay
