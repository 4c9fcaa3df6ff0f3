#pragma once
// Ctrl-C (SIGINT) and SIGTERM (a batch system, `kill`) during a long command: the first
// one asks the work to stop at the next safe point (an episode's next epoch, the next
// labelled state), so that what is finished is written and the command says where it
// stopped; the same signal again ends the program at once (the default action).
#include <stdexcept>

namespace fleetplay {

// Installs the handlers; commands that do not check interrupted() keep the default action.
void handle_interrupts();
// True once a handled SIGINT or SIGTERM has arrived.
bool interrupted();
// The shell's exit status for it: 128 + the signal number (130 for SIGINT, 143 for SIGTERM).
int interrupted_exit_code();

// Thrown at a safe point after interrupted(): not a failure of the work that was running.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};
inline void throw_if_interrupted() {
  if (interrupted()) throw Interrupted();
}

}  // namespace fleetplay
