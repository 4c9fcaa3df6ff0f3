#pragma once
// Running another program (netconvert, sumo) by posix_spawn, never fork(): forking a process
// that has started threads (libtorch's, our pools) can deadlock the child.
#include <string>
#include <vector>

namespace fleetplay {

struct SubprocessResult {
  bool started = false;   // false when the program could not be executed at all
  int exit_code = -1;     // -1 when killed by a signal
  std::string output;     // stdout and stderr together
};

// Runs argv[0] (looked up in PATH) with the arguments and waits for it.
SubprocessResult run_subprocess(const std::vector<std::string>& argv);

// Starts argv[0] sharing our stdout/stderr, with our environment and the "KEY=VALUE"
// entries of `env` in place of ours of the same keys; returns its pid, or -1.
int spawn_subprocess(const std::vector<std::string>& argv, const std::vector<std::string>& env = {});
// Waits for a spawned process; its exit code, -1 when killed by a signal.
int wait_subprocess(int pid);
// Without waiting: true (and the exit code, -1 when killed by a signal) once it has ended.
bool poll_subprocess(int pid, int* exit_code);
// Waits up to grace_ms for it to end by itself, then asks it to stop (SIGTERM) and reaps it.
void stop_subprocess(int pid, int grace_ms);
// This program's own path (for worker processes).
std::string self_executable();

}  // namespace fleetplay
