#pragma once
// One episode of a scenario, as `fleetplay run` and `fleetplay dispatch` run it: the options
// and the work, shared by both commands.
#include <CLI/CLI.hpp>

#include <string>

#include "app/commands.h"

namespace fleetplay {

struct RunOptions {
  ScenarioOptions scenario;
  std::string policy;
  std::string demand;
  std::string schedule;
  std::string world;
  std::string bridge;
  std::string connect;
  bool gui = false;
  int gui_delay = 50;
  bool gui_quit = false;
  std::string screenshot;
  double screenshot_min = -1;
  bool verbose = false;
  std::string out;
  std::string replay;
  std::string replay_start;
  double utc_offset = -7;
  double replay_hours = 0;
  std::string routes;
  std::string compare = "default";  // controllers run on the same requests for comparison
  int order = 0;           // --connect to a SUMO of several clients: this one's place
  std::string tripinfo;    // --connect: where that SUMO writes its tripinfo
  CLI::Option* gui_delay_option = nullptr;   // whether --gui-delay / --utc-offset were given
  CLI::Option* utc_offset_option = nullptr;
};

// Every option of `fleetplay run` on `cmd`.
void add_run_options(CLI::App& cmd, RunOptions& o);
// Runs the episode and prints its summary; the exit code.
int run_command(RunOptions o);

}  // namespace fleetplay
