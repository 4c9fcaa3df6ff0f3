// The TraCI bridge: libtraci talking to a separate sumo / sumo-gui. We start the server
// ourselves on a free loopback port and connect with Simulation::init, which avoids
// libtraci's ~1 s retry sleep in Simulation::start.
#include <libsumo/libtraci.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <thread>

#include "sumo/sumo_bridge.h"
#include "util/subprocess.h"


namespace API = libtraci;
#define BRIDGE_CLASS TraciBridge
#define BRIDGE_NAME "traci"
#include "sumo/bridge_impl.inc"

namespace fleetplay {
namespace {

int free_loopback_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  int port = -1;
  if (bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 && getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  ::close(s);
  return port;
}

}  // namespace

void TraciBridge::start(const SumoLaunch& launch) {
  // A write to a SUMO that died must fail with an error we report, not kill us.
  signal(SIGPIPE, SIG_IGN);
  std::string host = "127.0.0.1";
  int port = -1;
  if (!launch.connect.empty()) {
    const auto colon = launch.connect.rfind(':');
    if (colon == std::string::npos) throw SumoError("--connect expects host:port, got '" + launch.connect + "'");
    host = launch.connect.substr(0, colon);
    char* end = nullptr;
    const long p = std::strtol(launch.connect.c_str() + colon + 1, &end, 10);
    if (host.empty() || *end != '\0' || p < 1 || p > 65535)
      throw SumoError("--connect expects host:port with a port 1-65535, got '" + launch.connect + "'");
    port = static_cast<int>(p);
  } else {
    port = free_loopback_port();
    if (port <= 0) throw SumoError("no free loopback port for TraCI");
    std::vector<std::string> argv = {launch.gui ? "sumo-gui" : "sumo", "--remote-port", std::to_string(port)};
    if (launch.gui) {
      argv.insert(argv.end(), {"--start", "true", "--delay", std::to_string(launch.gui_delay_ms)});
      if (!launch.gui_settings.empty()) argv.insert(argv.end(), {"--gui-settings-file", launch.gui_settings});
      argv.insert(argv.end(), {"--window-size", "1100,800"});
      if (launch.gui_quit) argv.insert(argv.end(), {"--quit-on-end", "true"});
      wait_for_window_ = !launch.gui_quit;
    }
    argv.insert(argv.end(), launch.args.begin(), launch.args.end());
    const int pid = spawn_subprocess(argv);  // posix_spawn: never fork a threaded process
    if (pid < 0) throw SumoError("cannot run " + argv[0] + ": is SUMO installed?");
    server_pid_ = pid;
    // Wait for the server to listen, or to die on bad input.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    for (;;) {
      int code = 0;
      if (poll_subprocess(pid, &code)) {
        server_pid_ = -1;
        throw SumoError("sumo exited before accepting TraCI (exit code " + std::to_string(code) + "); see its message above");
      }
      if (port_listening(port)) break;
      if (std::chrono::steady_clock::now() > deadline) throw SumoError("sumo did not open TraCI port " + std::to_string(port));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  try {
    guarded("connecting to SUMO over TraCI", [&] {
      API::Simulation::init(port, 1, host);
      if (launch.order > 0) API::Simulation::setOrder(launch.order);  // before any other command
    });
  } catch (const SumoError& e) {
    if (launch.connect.empty()) throw;
    throw SumoError("no SUMO answers at " + launch.connect + " (start one with `sumo -c SCENARIO.sumocfg --remote-port " +
                    std::to_string(port) + "`): " + e.what());
  }
  running_ = true;
}

void TraciBridge::after_close() {
  if (server_pid_ > 0 && wait_for_window_) {
    // sumo-gui stays open for a look at the end state until the user closes it.
    std::fprintf(stderr, "fleetplay: the episode is over; close the sumo-gui window to finish\n");
    wait_subprocess(server_pid_);
    server_pid_ = -1;
  }
  if (server_pid_ > 0) {
    stop_subprocess(server_pid_, 2000);  // it ends on its own after the close; else SIGTERM
    server_pid_ = -1;
  }
}

bool port_listening(int port) {
  char wanted[8];
  std::snprintf(wanted, sizeof wanted, "%04X", port);
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    FILE* f = std::fopen(table, "r");
    if (!f) continue;
    char line[512];
    bool found = false;
    while (!found && std::fgets(line, sizeof line, f)) {
      char local[128], remote[128], state[8];
      if (std::sscanf(line, " %*d: %127s %127s %7s", local, remote, state) != 3) continue;
      const char* colon = std::strrchr(local, ':');
      found = colon && std::strcmp(colon + 1, wanted) == 0 && std::strcmp(state, "0A") == 0;
    }
    std::fclose(f);
    if (found) return true;
  }
  return false;
}

std::unique_ptr<SumoBridge> make_traci_bridge() { return std::make_unique<TraciBridge>(); }

}  // namespace fleetplay
