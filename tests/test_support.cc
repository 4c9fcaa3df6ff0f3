#include "test_support.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "policy/core_policies.h"
#include "run/model_world.h"
#include "run/run_episode.h"

namespace fleetplay::testing {
namespace fs = std::filesystem;

ConfigVocabulary core_vocabulary() {
  // The embedded default runs a learned policy, which the core tests do not link.
  return {&core_policies(), {"model", "sumo", "sumo-scenario"}, {}, {"gnn", "online-play", "switching"}};
}

ScenarioConfig load_config(const std::string& path) { return load_scenario_config(path, core_vocabulary()); }

EpisodeResult model_episode(const Scenario& scenario, const DemandModel& demand, const std::string& policy,
                            uint64_t seed, int64_t* wait_epochs) {
  ModelWorld world(scenario);
  const std::unique_ptr<Policy> p = core_policies().make(policy, policy_env(scenario, world, demand, 1));
  EpisodeOptions options;
  options.seed = seed;
  const EpisodeResult r = run_episode(world, *p, draw_episode(scenario, demand, seed), options);
  if (wait_epochs) *wait_epochs = world.total_wait_epochs();
  return r;
}

StreetGraph grid_graph(int rows, int cols, const GraphOptions& options) {
  std::vector<GraphNode> nodes;
  std::vector<GraphEdge> edges;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) nodes.push_back({std::to_string(r) + "_" + std::to_string(c), 100.0 * c, 100.0 * r});
  auto add = [&](int a, int b) {
    edges.push_back({nodes[a].id + ">" + nodes[b].id, a, b, 100.0, 10.0, 1});
    edges.push_back({nodes[b].id + ">" + nodes[a].id, b, a, 100.0, 10.0, 1});
  };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if (c + 1 < cols) add(r * cols + c, r * cols + c + 1);
      if (r + 1 < rows) add(r * cols + c, (r + 1) * cols + c);
    }
  return StreetGraph(std::move(nodes), std::move(edges), options, "grid");
}

static std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

std::string source_dir() { return env_or("FLEETPLAY_SOURCE_DIR", FLEETPLAY_TEST_SOURCE_DIR); }
std::string shared_dir() { return env_or("FLEETPLAY_SHARED_DIR", FLEETPLAY_TEST_SHARED_DIR); }
std::string fleetplay_bin() { return env_or("FLEETPLAY_BIN", FLEETPLAY_TEST_BIN); }
std::string fleetplay_mpi_bin() { return env_or("FLEETPLAY_MPI_BIN", FLEETPLAY_TEST_MPI_BIN); }
std::string mpirun(int ranks) {
  if (fleetplay_mpi_bin().empty()) return "";
  // Root in containers and CI: Open MPI refuses root unless told twice.
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np " + std::to_string(ranks) + " " +
         fleetplay_mpi_bin();
}

std::string temp_dir(const std::string& name) {
  const fs::path dir = fs::path(env_or("FLEETPLAY_TEST_TMP", FLEETPLAY_TEST_TMP_DIR)) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << text;
}

std::string grid3_net_xml() {
  std::string net =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<net version=\"1.9\" junctionCornerDetail=\"5\" "
      "limitTurnSpeed=\"5.50\">\n"
      "    <location netOffset=\"0.00,0.00\" convBoundary=\"0.00,0.00,200.00,200.00\" "
      "origBoundary=\"0.00,0.00,200.00,200.00\" projParameter=\"!\"/>\n"
      "    <edge id=\":1_1_0\" function=\"internal\"><lane id=\":1_1_0_0\" index=\"0\" speed=\"5\" length=\"3\" "
      "shape=\"0,0 1,1\"/></edge>\n";
  auto street = [&](const std::string& a, const std::string& b) {
    net += "    <edge id=\"" + a + ">" + b + "\" from=\"" + a + "\" to=\"" + b + "\" priority=\"1\">\n        <lane id=\"" + a +
           ">" + b + "_0\" index=\"0\" speed=\"10.00\" length=\"100.00\" shape=\"0,0 100,0\"/>\n    </edge>\n";
  };
  auto id = [](int r, int c) { return std::to_string(r) + "_" + std::to_string(c); };
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      if (r + 1 < 3) street(id(r, c), id(r + 1, c)), street(id(r + 1, c), id(r, c));
      if (c + 1 < 3) street(id(r, c), id(r, c + 1)), street(id(r, c + 1), id(r, c));
    }
  net += "    <edge id=\"walk\" from=\"0_0\" to=\"2_2\"><lane id=\"walk_0\" index=\"0\" allow=\"pedestrian\" speed=\"2\" "
         "length=\"300\" shape=\"0,0 200,200\"/></edge>\n";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      net += "    <junction id=\"" + id(r, c) + "\" type=\"priority\" x=\"" + std::to_string(100 * c) + ".00\" y=\"" +
             std::to_string(100 * r) + ".00\" incLanes=\"\" intLanes=\"\" shape=\"\"/>\n";
  net += "    <junction id=\":1_1_0\" type=\"internal\" x=\"100\" y=\"100\"/>\n</net>\n";
  return net;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CommandResult run_command(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) result.output.append(buf.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace fleetplay::testing
