#include "util/progress.h"

#include <unistd.h>

#include <cstdio>

namespace fleetplay {

Progress::Progress(std::string label, int total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled),
      start_(std::chrono::steady_clock::now()), last_print_(start_) {}

Progress::~Progress() { finish(); }

bool Progress::stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

void Progress::tick(int n) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  const auto now = std::chrono::steady_clock::now();
  if (enabled_ && (now - last_print_ > std::chrono::milliseconds(200) || done_ == total_)) {
    last_print_ = now;
    print_locked(false);
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (enabled_) print_locked(true);
}

void Progress::print_locked(bool final_line) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double remaining = done_ > 0 ? elapsed * (total_ - done_) / done_ : 0;
  const double rate = elapsed > 0 ? done_ / elapsed : 0;
  std::fprintf(stderr, "\r%s: %d/%d done, %.1f/s, %.1f s elapsed, ~%.1f s left   %s", label_.c_str(), done_,
               total_, rate, elapsed, remaining, final_line ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace fleetplay
