#include "run/hourly_report.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>

namespace fleetplay {

double resident_mib() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  long size = 0, resident = 0;
  const int n = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  return n == 2 ? resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0) : 0;
}

double cpu_seconds() {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0;
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

HourlyReport::HourlyReport(double epoch_s, double clock_s, std::FILE* out)
    : epoch_s_(epoch_s), clock_s_(clock_s), out_(out) {}

void HourlyReport::on_arrivals(int epoch, const std::vector<Request>& entered) {
  requests_ += static_cast<int>(entered.size());
  total_ += static_cast<int>(entered.size());
  const int hour_after = static_cast<int>(std::floor((epoch + 1) * epoch_s_ / 3600.0 + 1e-9));
  if (hour_after <= hour_) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double cpu = cpu_seconds() - cpu_start_;
  if (clock_s_ >= 0) {
    const int h = static_cast<int>(std::floor(clock_s_ / 3600.0)) + hour_;
    std::fprintf(out_, "hour       %02d:00-%02d:00  %4d requests (%d so far)  RSS %.1f MiB  %.1f s wall  %.1f s CPU\n",
                 h % 24, (h + 1) % 24, requests_, total_, resident_mib(), wall, cpu);
  } else {
    std::fprintf(out_, "hour       %3d  %4d requests (%d so far)  RSS %.1f MiB  %.1f s wall  %.1f s CPU\n", hour_ + 1,
                 requests_, total_, resident_mib(), wall, cpu);
  }
  std::fflush(out_);
  hour_ = hour_after;
  requests_ = 0;
}

}  // namespace fleetplay
