#pragma once
// A line per simulated hour of a long run: requests that entered in the hour, the process's
// resident memory, and the wall and CPU time so far (the CPU time, SUMO's in-process share
// included, is what other jobs on the machine do not inflate). What a person watching a day-long replay (or a
// soak test looking for leaks) needs to see.
#include <chrono>
#include <cstdio>
#include <vector>

#include "run/run_episode.h"

namespace fleetplay {

// Resident set size of this process in MiB (Linux /proc/self/statm; 0 elsewhere).
double resident_mib();
// User and system CPU seconds of this process, all its threads.
double cpu_seconds();

class HourlyReport : public EpisodeObserver {
 public:
  // epoch_s: the world's epoch; clock_s: the time of day at time 0 (seconds after midnight;
  // < 0 prints hours since the start instead).
  HourlyReport(double epoch_s, double clock_s, std::FILE* out);
  void on_arrivals(int epoch, const std::vector<Request>& entered) override;

 private:
  double epoch_s_, clock_s_;
  std::FILE* out_;
  int hour_ = 0, requests_ = 0, total_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double cpu_start_ = cpu_seconds();
};

}  // namespace fleetplay
