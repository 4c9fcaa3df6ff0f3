#pragma once
// Shared helpers for the test suites: small hand-checkable graphs, paths, running programs.
#include <string>

#include "config/scenario_config.h"
#include "graph/street_graph.h"
#include "run/episode.h"
#include "scenario/build_scenario.h"

namespace fleetplay::testing {

// A rows x cols grid, 100 m blocks, every street two-way, one epoch per edge.
// Node r*cols+c is at (100 c, 100 r); ids "r_c".
StreetGraph grid_graph(int rows, int cols, const GraphOptions& options = {});
// The 3 x 3 grid (100 m two-way streets, junction r_c at (100 c, 100 r)) as the text of a
// SUMO net, with an internal lane and a footpath taxis may not use: the tests write it
// where they need a net file (none is committed: *.net.xml files read as SUMO data).
std::string grid3_net_xml();

// What scenario files may name in the core tests: the core policies and the worlds by name.
ConfigVocabulary core_vocabulary();
// A scenario file read against core_vocabulary().
ScenarioConfig load_config(const std::string& path);

std::string source_dir();  // the repository
std::string shared_dir();  // ../shared beside it
// A fresh empty folder for one test.
std::string temp_dir(const std::string& name);
void write_file(const std::string& path, const std::string& text);
std::string read_file(const std::string& path);

// One model-world episode of a core policy on the episode draw of `seed`; the exact total
// wait in epochs (the sum of the stage costs) in `wait_epochs` when given.
EpisodeResult model_episode(const Scenario& scenario, const DemandModel& demand, const std::string& policy,
                            uint64_t seed, int64_t* wait_epochs = nullptr);

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
CommandResult run_command(const std::string& command);
// The fleetplay binary under test.
std::string fleetplay_bin();
// fleetplay-mpi, and the mpirun command line that starts N ranks of it on this machine;
// empty when the build has no MPI.
std::string fleetplay_mpi_bin();
std::string mpirun(int ranks);

}  // namespace fleetplay::testing
