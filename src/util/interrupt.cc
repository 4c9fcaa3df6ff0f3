#include "util/interrupt.h"

#include <signal.h>

#include <atomic>

namespace fleetplay {
namespace {

std::atomic<int> g_signal{0};

extern "C" void on_interrupt(int sig) {
  // The same signal twice: stop now. Another one after the first (a worker's SIGTERM from
  // its parent after the terminal's SIGINT reached both) is the same request again.
  int none = 0;
  if (!g_signal.compare_exchange_strong(none, sig) && none == sig) {
    signal(sig, SIG_DFL);
    raise(sig);
  }
}

}  // namespace

void handle_interrupts() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // blocking calls go on; the work polls interrupted()
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupted() { return g_signal.load(std::memory_order_relaxed) != 0; }

int interrupted_exit_code() { return 128 + g_signal.load(); }

}  // namespace fleetplay
