#pragma once
// A one-line progress report on stderr for long runs (only when stderr is a terminal,
// or when forced): done / total, elapsed, estimated remaining. Thread-safe.
#include <chrono>
#include <mutex>
#include <string>

namespace fleetplay {

class Progress {
 public:
  Progress(std::string label, int total, bool enabled);
  ~Progress();
  void tick(int n = 1);
  void finish();
  static bool stderr_is_terminal();

 private:
  void print_locked(bool final_line);
  std::mutex mutex_;
  std::string label_;
  int total_, done_ = 0;
  bool enabled_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace fleetplay
