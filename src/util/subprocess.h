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

}  // namespace fleetplay
