// The command line as a user meets it: exit code 2 and a message naming the file (and the
// line where there is one) on bad input; nothing crashes.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cctype>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "learn/gnn_model.h"
#include "test_support.h"

namespace fleetplay {
namespace {

using testing::run_command;

std::string bin() { return testing::fleetplay_bin(); }

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Cli, HelpOnEverySubcommand) {
  for (const std::string sub : {"", " run", " eval", " graph", " gen-data", " train", " models", " report", " check-routes", " sweep"}) {
    const auto r = run_command(bin() + sub + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub << r.output;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << sub << r.output;
  }
}

// The GNN pipeline as a newcomer runs it, tiny: labelled states (resumed half way give the
// same file), a model trained on them, and the gnn policy evaluated with it.
TEST(Cli, GenDataResumesToTheSameFileAndTrainWritesAUsableModel) {
  const std::string dir = testing::temp_dir("cli_gnn");
  const std::string gen = bin() + " gen-data --demand high --param rollout.samples=100 --param rollout.lookahead=4 --out ";
  auto r = run_command(gen + dir + "/whole.txt --states 40");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(gen + dir + "/resumed.txt --states 15 --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(gen + dir + "/resumed.txt --states 40");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming at state 15"), std::string::npos) << r.output;
  EXPECT_EQ(testing::read_file(dir + "/whole.txt"), testing::read_file(dir + "/resumed.txt"));
  // Resuming with other labeller settings would mix two jobs in one file: refused.
  r = run_command(bin() + " gen-data --demand high --param rollout.samples=99 --out " + dir + "/whole.txt --states 50");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("labeller"), std::string::npos) << r.output;

  r = run_command(bin() + " train --data " + dir + "/whole.txt --epochs 2 --out " + dir + "/model");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"model.toml", "pickup.net", "move.net", "learning_curves.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/model/" + f)) << f;
  // DAgger: the states the trained network meets, labelled the same way, resumable alike and
  // named in the header (another visitor cannot resume the file).
  const std::string visit = gen + dir + "/visited.txt --visit gnn --param gnn.model=" + dir + "/model";
  r = run_command(visit + " --states 6 --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(visit + " --states 12");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string visited = testing::read_file(dir + "/visited.txt");
  EXPECT_NE(visited.find("states=visited-by-gnn model=" + dir + "/model"), std::string::npos) << visited;
  r = run_command(bin() + " train --data " + dir + "/whole.txt " + dir + "/visited.txt --epochs 2 --out " + dir + "/model2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(visit + "2 --states 18");  // the states of another network: another job
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("labeller"), std::string::npos) << r.output;
  // Approximate policy iteration: the same random states labelled by online play over the
  // trained network. The header names it; each record keeps greedy's controls as the later
  // agents' base (what the gnn policy's features show), so only the chosen controls differ.
  r = run_command(bin() + " gen-data --demand high --states 40 --labeller online-play --param online-play.samples=20 "
                  "--param online-play.model=" + dir + "/model --out " + dir + "/iterated.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto lines_of = [](const std::string& path) {
    std::vector<std::string> lines;
    std::istringstream in(testing::read_file(path));
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  };
  const std::vector<std::string> rollout_lines = lines_of(dir + "/whole.txt"), iterated_lines = lines_of(dir + "/iterated.txt");
  ASSERT_EQ(rollout_lines.size(), iterated_lines.size());
  // The header names the networks by their bytes: a copy of the model resumes the file, a
  // network trained again in the same folder would not (model2 stands for it).
  const std::string model_hash = load_gnn_model(dir + "/model").info.weights_hash;
  ASSERT_EQ(model_hash.size(), 16u);
  EXPECT_NE(testing::read_file(dir + "/iterated.txt").find("labeller online-play samples=20 lookahead=10 model=" + model_hash),
            std::string::npos);
  int records = 0, other_labels = 0;
  for (size_t i = 0; i < rollout_lines.size(); ++i) {
    const size_t cut = rollout_lines[i].rfind(" | ");
    if (cut == std::string::npos) continue;  // the header
    ++records;
    EXPECT_EQ(rollout_lines[i].substr(0, cut), iterated_lines[i].substr(0, iterated_lines[i].rfind(" | "))) << i;
    other_labels += rollout_lines[i] != iterated_lines[i];
  }
  EXPECT_EQ(records, 40);
  EXPECT_GT(other_labels, 0);  // another labeller: not a copy of rollout's labels
  std::filesystem::copy(dir + "/model", dir + "/model-copy");
  const std::string iterate = bin() + " gen-data --demand high --labeller online-play --param online-play.samples=20 --out " +
                              dir + "/iterated.txt --param online-play.model=" + dir;
  r = run_command(iterate + "/model-copy --states 42");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming at state 40"), std::string::npos) << r.output;
  r = run_command(iterate + "/model2 --states 44");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("labeller"), std::string::npos) << r.output;
  r = run_command(bin() + " train --data " + dir + "/whole.txt " + dir + "/iterated.txt --epochs 2 --out " + dir + "/model3");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = run_command(bin() + " eval --world model --policies gnn,online-play --demands high --episodes 2 --param gnn.model=" +
                  dir + "/model --param online-play.model=" + dir + "/model --param online-play.samples=20 --out " + dir +
                  "/eval");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // Data of a 3-taxi fleet does not train a model for 4.
  r = run_command(bin() + " train --taxis 4 --data " + dir + "/whole.txt --out " + dir + "/model4");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("3 taxis"), std::string::npos) << r.output;
  r = run_command(bin() + " run --world model --taxis 4 --policy gnn --param gnn.model=" + dir + "/model");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("trained for 3 taxis"), std::string::npos) << r.output;
}

// The size-independent family (issue 35) from the command line, as a tiny DAgger round: data
// of two maps and fleets (the default grid with 3 taxis, a 3x3 grid with 2) in one training
// set, the states that network meets labelled, a second round resumed from its weights, and
// the model run on a fleet size and a map of its own and on others (allowed, and said).
TEST(Cli, ACityModelTrainsOnTwoMapsInADaggerRoundAndRunsOnAnyFleet) {
  const std::string dir = testing::temp_dir("cli_city");
  testing::write_file(dir + "/grid3.net.xml", testing::grid3_net_xml());
  testing::write_file(dir + "/grid3.toml",
                      "[scenario]\nname = \"grid3\"\nnet = \"grid3.net.xml\"\ntaxis = 2\nhorizon = 20\n"
                      "[demand]\nmax_per_epoch = 3\n[demand.requests_per_hour]\nhigh = 20\n");
  const std::string gen = bin() + " gen-data --demand high --param rollout.samples=20 --param rollout.lookahead=4 --states 30 --out ";
  auto r = run_command(gen + dir + "/a.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(gen + dir + "/grid3.txt --config " + dir + "/grid3.toml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(bin() + " train --family city --hidden 8 --head 8 --epochs 2 --data " + dir + "/a.txt --map-data " + dir +
                  "/grid3.toml=" + dir + "/grid3.txt --out " + dir + "/m1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const GnnModel m1 = load_gnn_model(dir + "/m1");
  ASSERT_TRUE(m1.is_city());
  EXPECT_NE(m1.info.trained_on.find("downtown:"), std::string::npos) << m1.info.trained_on;
  EXPECT_NE(m1.info.trained_on.find("grid3:"), std::string::npos) << m1.info.trained_on;
  r = run_command(gen + dir + "/visited.txt --visit gnn --param gnn.model=" + dir + "/m1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(bin() + " train --family city --resume " + dir + "/m1 --epochs 2 --data " + dir + "/a.txt " + dir +
                  "/visited.txt --out " + dir + "/m2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming from"), std::string::npos) << r.output;
  EXPECT_EQ(load_gnn_model(dir + "/m2").city.architecture().hidden, 8);
  // Another fleet size on its map, and a map it never saw.
  r = run_command(bin() + " run --world model --taxis 5 --horizon 10 --policy gnn --param gnn.model=" + dir + "/m2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("not on this map"), std::string::npos) << r.output;
  r = run_command(bin() + " train --family city --epochs 1 --config " + dir + "/grid3.toml --data " + dir + "/grid3.txt --out " +
                  dir + "/m3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(bin() + " eval --world model --policies gnn,online-play --demands high --episodes 1 --param gnn.model=" + dir +
                  "/m3 --param online-play.model=" + dir + "/m3 --param online-play.samples=10 --out " + dir + "/eval");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("trained on grid3:"), std::string::npos) << r.output;
  // Labels of another expert (rollout-ce over auction-cover): the city family learns from them,
  // the paper's networks (which see the later taxis' greedy controls) refuse them.
  r = run_command(bin() + " gen-data --demand high --states 10 --labeller rollout-ce --param rollout-ce.base=auction-cover "
                  "--param rollout-ce.samples=10 --out " + dir + "/cover.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(testing::read_file(dir + "/cover.txt").find("base=auction-cover"), std::string::npos);
  r = run_command(bin() + " train --family city --epochs 1 --data " + dir + "/cover.txt --out " + dir + "/m5");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = run_command(bin() + " train --epochs 1 --data " + dir + "/cover.txt --out " + dir + "/m6");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("rollout over greedy only"), std::string::npos) << r.output;
  // The paper's options are not the city family's, and the other way round.
  r = run_command(bin() + " train --resume " + dir + "/m1 --data " + dir + "/a.txt --out " + dir + "/m4");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run_command(bin() + " train --family city --resume " + dir + "/eval --data " + dir + "/a.txt --out " + dir + "/m4");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

// Every fleetplay command the README shows (outside shell loops) still parses: no renamed or
// removed option, no value out of range (FLEETPLAY_PARSE_ONLY stops each after the parse);
// run and eval also pass their checks (FLEETPLAY_CHECK_ONLY).
TEST(Cli, TheReadmesCommandsParse) {
  const std::string readme = testing::read_file(testing::source_dir() + "/README.md");
  std::vector<std::string> commands;
  for (size_t at = readme.find("```sh\n"); at != std::string::npos; at = readme.find("```sh\n", at)) {
    const size_t end = readme.find("```", at + 6);
    std::string block = readme.substr(at + 6, end - at - 6);
    for (size_t c = block.find("\\\n"); c != std::string::npos; c = block.find("\\\n")) block.replace(c, 2, " ");
    std::istringstream lines(block);
    for (std::string line; std::getline(lines, line);) {
      const size_t first = line.find_first_not_of(' ');
      if (first == std::string::npos || line.compare(first, 15, "build/fleetplay") != 0) continue;
      if (line.find('$') != std::string::npos) continue;  // inside a shell loop
      commands.push_back(line.substr(first + 15));
    }
    at = end + 3;
  }
  ASSERT_GE(commands.size(), 10u);
  for (const std::string& c : commands) {
    auto r = run_command("cd " + testing::source_dir() + " && FLEETPLAY_PARSE_ONLY=1 " + bin() + c);
    EXPECT_EQ(r.exit_code, 0) << "README: build/fleetplay" << c << "\n" << r.output;
    // run and eval also check what parsing cannot (parameters of policies not run, the
    // scenario, the models), stopping before the work; a scenario whose data is built
    // by a script (build/sf/) or lies outside the repository may be absent here.
    const std::string sub = c.substr(1, c.find(' ', 1) - 1);
    if (sub != "run" && sub != "eval") continue;
    r = run_command("cd " + testing::source_dir() + " && FLEETPLAY_CHECK_ONLY=1 " + bin() + c);
    // ... or a model an earlier command of the tour trains into out/.
    if (r.exit_code == 2 && (r.output.find("cannot open the SUMO network file") != std::string::npos ||
                             r.output.find("cannot open the scenario file") != std::string::npos ||
                             r.output.find("out/tour-model/model.toml: no model here") != std::string::npos))
      continue;
    EXPECT_EQ(r.exit_code, 0) << "README: build/fleetplay" << c << "\n" << r.output;
  }
}

TEST(Cli, RunWithoutArgumentsRunsTheDefault) {
  const auto r = run_command(bin());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("downtown-grid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("requests"), std::string::npos) << r.output;
}

TEST(Cli, GraphPrintsCounts) {
  const auto r = run_command(bin() + " graph --net " + testing::source_dir() + "/nets/downtown.net.xml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("42 nodes, 125 directed edges (17 one-way)"), std::string::npos) << r.output;
}

TEST(Cli, EvalWritesResultsAndTable) {
  const std::string dir = testing::temp_dir("cli_eval");
  const auto r = run_command(bin() + " eval --policies greedy --demands low,high --episodes 3 --jobs 2 --out " + dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = testing::read_file(dir + "/results.csv");
  EXPECT_EQ(csv.rfind("scenario,world,demand,policy,episode,seed,requests,served,total_wait_min,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  EXPECT_NE(testing::read_file(dir + "/table.md").find("Min/Max"), std::string::npos);
}

TEST(Cli, MissingNetFile) {
  const auto r = run_command(bin() + " graph --net /nonexistent/city.net.xml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/city.net.xml"), std::string::npos) << r.output;
}

TEST(Cli, TruncatedNet) {
  const std::string dir = testing::temp_dir("cli_truncated");
  std::string xml = testing::read_file(testing::source_dir() + "/nets/downtown.net.xml");
  testing::write_file(dir + "/cut.net.xml", xml.substr(0, xml.size() / 3));
  const auto r = run_command(bin() + " graph --net " + dir + "/cut.net.xml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cut.net.xml:"), std::string::npos) << r.output;
}

TEST(Cli, NetWithoutDrivableEdge) {
  const std::string dir = testing::temp_dir("cli_walk");
  testing::write_file(dir + "/walk.net.xml",
                      "<net>\n<edge id=\"e\" from=\"a\" to=\"b\"><lane id=\"e_0\" speed=\"2\" length=\"10\" allow=\"pedestrian\"/></edge>\n"
                      "<junction id=\"a\" x=\"0\" y=\"0\"/><junction id=\"b\" x=\"10\" y=\"0\"/>\n</net>\n");
  const auto r = run_command(bin() + " graph --net " + dir + "/walk.net.xml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no edge a taxi may drive"), std::string::npos) << r.output;
}

TEST(Cli, DisconnectedNet) {
  const std::string dir = testing::temp_dir("cli_islands");
  // Three separate two-way segments: the largest keeps a third of the junctions.
  std::string xml = "<net>\n";
  for (int k = 0; k < 3; ++k) {
    const std::string a = "a" + std::to_string(k), b = "b" + std::to_string(k);
    xml += "<edge id=\"" + a + b + "\" from=\"" + a + "\" to=\"" + b + "\"><lane id=\"x" + a + "\" speed=\"10\" length=\"10\"/></edge>\n";
    xml += "<edge id=\"" + b + a + "\" from=\"" + b + "\" to=\"" + a + "\"><lane id=\"y" + a + "\" speed=\"10\" length=\"10\"/></edge>\n";
    xml += "<junction id=\"" + a + "\" x=\"" + std::to_string(1000 * k) + "\" y=\"0\"/><junction id=\"" + b + "\" x=\"" +
           std::to_string(1000 * k + 10) + "\" y=\"0\"/>\n";
  }
  testing::write_file(dir + "/islands.net.xml", xml + "</net>\n");
  const auto r = run_command(bin() + " graph --net " + dir + "/islands.net.xml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("islands.net.xml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("disconnected"), std::string::npos) << r.output;
}

TEST(Cli, UnknownPolicy) {
  const std::string dir = testing::temp_dir("cli_unknown_policy");
  auto r = run_command(bin() + " eval --policies greedy,clairvoyance --episodes 1 --out " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("clairvoyance"), std::string::npos) << r.output;
  r = run_command(bin() + " run --policy clairvoyance");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(Cli, MalformedConfig) {
  const std::string dir = testing::temp_dir("cli_config");
  testing::write_file(dir + "/bad.toml", "[scenario]\nnet = \"x.net.xml\"\ntaxis = -4\n");
  auto r = run_command(bin() + " run --config " + dir + "/bad.toml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.toml:3"), std::string::npos) << r.output;
  testing::write_file(dir + "/broken.toml", "[scenario\n");
  r = run_command(bin() + " run --config " + dir + "/broken.toml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("broken.toml:1"), std::string::npos) << r.output;
  r = run_command(bin() + " run --config " + dir + "/absent.toml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("absent.toml"), std::string::npos) << r.output;
}

TEST(Cli, BadOptionValues) {
  EXPECT_EQ(run_command(bin() + " eval --jobs 0 --out /tmp/x").exit_code, 2);
  EXPECT_EQ(run_command(bin() + " run --demand extreme").exit_code, 2);
  EXPECT_EQ(run_command(bin() + " run --param greedy.speed=2").exit_code, 2);
  EXPECT_EQ(run_command(bin() + " frobnicate").exit_code, 2);
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

TEST(CliImport, BadInputExitsWithTwo) {
  const std::string bin = testing::fleetplay_bin();
  const std::string dir = testing::temp_dir("cli_import");
  auto r = testing::run_command(bin + " import-map --osm /nonexistent/x.osm --bbox=-122.5,37.7,-122.4,37.8 --out " + dir + "/x.net.xml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/x.osm"), std::string::npos) << r.output;
  r = testing::run_command(bin + " import-map --osm /nonexistent/x.osm --bbox=1,2 --out " + dir + "/x.net.xml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  // The default grid has no geographic reference: GPS points cannot be placed on it.
  r = testing::run_command(bin + " import-trips --cabspotting " + dir + " --net " + testing::source_dir() +
                           "/nets/downtown.net.xml --out " + dir + "/t.csv");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("geographic reference"), std::string::npos) << r.output;
  testing::write_file(dir + "/trips.csv", "not,a,trips,file\n");
  r = testing::run_command(bin + " demand --trips " + dir + "/trips.csv --net " + testing::source_dir() +
                           "/nets/downtown.net.xml --out " + dir + "/d.txt");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("trips.csv:1"), std::string::npos) << r.output;
  for (const std::string sub : {"import-map", "import-trips", "demand"})
    EXPECT_EQ(testing::run_command(bin + " " + sub + " --help").exit_code, 0) << sub;
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// results.csv without the two timing columns, which measure this machine, not the policy.
std::string without_timings(const std::string& csv) {
  std::string out;
  std::stringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    for (int k = 0; k < 2; ++k) line = line.substr(0, line.rfind(','));
    out += line + "\n";
  }
  return out;
}

TEST(CliSumo, RunInSumoIsTheDefaultAndEvalIsTheSameForAnyJobs) {
  const std::string bin = testing::fleetplay_bin();
  const std::string dir = testing::temp_dir("cli_sumo");
  auto r = testing::run_command(bin + " run --horizon 10 --out " + dir + "/run");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("world sumo through libsumo"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/run/tripinfo.xml"));
  r = testing::run_command(bin + " run --bridge traci --horizon 10");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string common = " eval --world sumo --policies greedy,sumo:greedyClosest --demands high --episodes 3 --horizon 10 ";
  r = testing::run_command(bin + common + "--jobs 1 --out " + dir + "/j1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = testing::run_command(bin + common + "--jobs 2 --out " + dir + "/j2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string a = testing::read_file(dir + "/j1/results.csv"), b = testing::read_file(dir + "/j2/results.csv");
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 7);
  EXPECT_EQ(without_timings(a), without_timings(b));
  // SUMO's dispatchers exist only in world sumo.
  EXPECT_EQ(testing::run_command(bin + " run --world model --policy sumo:greedyClosest").exit_code, 2);
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// The switching done-when, with gnn for speed: in SUMO the low -> high schedule switches the
// network once, says so, and writes switches.csv; eval writes its switches too.
TEST(CliSumo, ScheduledDemandSwitchesTheNetworkOnceAndSaysSo) {
  const std::string bin = testing::fleetplay_bin();
  const std::string dir = testing::temp_dir("cli_switching");
  const std::string library = " --param switching.library=" + testing::source_dir() + "/models/default";
  auto r = testing::run_command(bin + " run --demand-schedule 0:low,30:high --policy gnn" + library + " --out " + dir + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("world sumo"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("demand     schedule low from minute 0"), std::string::npos) << r.output;
  EXPECT_EQ(count_of(r.output, "switch at "), 1) << r.output;
  EXPECT_NE(r.output.find("low -> high"), std::string::npos) << r.output;
  const std::string csv = testing::read_file(dir + "/run/switches.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << csv;
  EXPECT_NE(csv.find("0:low 30:high,gnn,0,"), std::string::npos) << csv;
  // Eval: the schedule is a demand column and each episode's switches are kept.
  r = testing::run_command(bin + " eval --world model --policies gnn,greedy --demand-schedule 0:low,30:high --episodes 3" +
                           library + " --out " + dir + "/eval");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string results = testing::read_file(dir + "/eval/results.csv");
  EXPECT_EQ(count_of(results, ",0:low 30:high,"), 6) << results;
  const std::string switches = testing::read_file(dir + "/eval/switches.csv");
  EXPECT_GE(count_of(switches, ",gnn,"), 1) << switches;
  // In task order whatever order the episodes finished in: the same file for any --jobs.
  r = testing::run_command(bin + " eval --world model --policies gnn,greedy --demand-schedule 0:low,30:high --episodes 3" +
                           library + " --jobs 2 --out " + dir + "/eval2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(testing::read_file(dir + "/eval2/switches.csv"), switches);
  // A library that is not one, and a schedule that cannot be read, are refused by name.
  r = testing::run_command(bin + " run --world model --policy gnn --param switching.library=" + dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("holds no model"), std::string::npos) << r.output;
  r = testing::run_command(bin + " run --world model --policy greedy" + library);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("greedy would ignore it"), std::string::npos) << r.output;
  r = testing::run_command(bin + " run --world model --demand-schedule 0:low,10:nope");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("piece '10:nope'"), std::string::npos) << r.output;
  r = testing::run_command(bin + " models --library " + testing::source_dir() + "/models/downtown-3taxis");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("theta = 0.1113"), std::string::npos) << r.output;
  r = testing::run_command(bin + " models --from low");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("high               25.0     0.3667  outside"), std::string::npos) << r.output;
  EXPECT_EQ(testing::run_command(bin + " models").exit_code, 2);
}

// --write-routes: a well-formed route file (ids escaped by pugixml) that SUMO alone serves.
TEST(CliSumo, WrittenRoutesAreServedBySumoAlone) {
  const std::string dir = testing::temp_dir("cli_routes");
  auto r = testing::run_command(testing::fleetplay_bin() + " run --world model --demand high --horizon 20 --write-routes " +
                                dir + "/episode.rou.xml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string xml = testing::read_file(dir + "/episode.rou.xml");
  EXPECT_EQ(count_of(xml, "<vehicle "), 3) << xml;
  EXPECT_NE(xml.find("<ride from="), std::string::npos) << xml;
  const std::string src = testing::source_dir();
  r = testing::run_command("sumo --no-step-log -n " + src + "/nets/downtown.net.xml -a " + src +
                           "/sumo_scenarios/taxi.vtype.xml -r " + dir + "/episode.rou.xml --device.taxi.dispatch-algorithm "
                           "greedyClosest --end 3600 --tripinfo-output " + dir + "/tripinfo.xml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GE(count_of(testing::read_file(dir + "/tripinfo.xml"), "<personinfo "), 1);
}

TEST(CliSumo, GuiRunsInSumoGui) {
  if (testing::run_command("command -v xvfb-run && command -v sumo-gui").exit_code != 0)
    GTEST_SKIP() << "xvfb-run or sumo-gui is not installed (tools/setup.sh installs them)";
  const std::string dir = testing::temp_dir("cli_gui");
  const auto r = testing::run_command("xvfb-run -a -s '-screen 0 1280x900x24' " + testing::fleetplay_bin() +
                                      " run --gui --gui-quit --gui-delay 0 --policy greedy --demand high --horizon 10 --gui-screenshot " +
                                      dir + "/view.png --gui-screenshot-at 5 --out " + dir + "/run");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("through traci + sumo-gui"), std::string::npos) << r.output;
  // The view settings loaded (for a bad file SUMO only logs an error) and the screenshot was
  // written: a PNG.
  const std::string log = testing::read_file(dir + "/run/sumo-log.txt");
  EXPECT_EQ(log.find("Error"), std::string::npos) << log;
  const std::string png = testing::read_file(dir + "/view.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // The screenshot needs sumo-gui.
  EXPECT_EQ(testing::run_command(testing::fleetplay_bin() + " run --gui-screenshot x.png").exit_code, 2);
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

TEST(CliPolicies, TextParametersAndWorldsAreCheckedAndListed) {
  const std::string bin = testing::fleetplay_bin();
  const auto help = testing::run_command(bin + " run --help");
  EXPECT_NE(help.output.find("rollout.base"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("sumo:greedyClosest"), std::string::npos) << help.output;
  const auto ok = testing::run_command(bin + " run --world model --policy rollout --param rollout.base=auction "
                                       "--param rollout.samples=50 --horizon 10");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  const auto bad = testing::run_command(bin + " run --world model --policy rollout --param rollout.base=tss");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("cannot serve as a base policy"), std::string::npos) << bad.output;
  const auto model = testing::run_command(bin + " run --world model --policy sumo:greedyClosest");
  EXPECT_EQ(model.exit_code, 2) << model.output;
  EXPECT_NE(model.output.find("is a dispatcher of world sumo, sumo-scenario, not of world model"), std::string::npos) << model.output;
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// A worker process killed mid-evaluation: the others' rows are kept, the episode it ran is
// a failure (exit code 1), and --resume runs just that one, ending with the rows of a
// fresh evaluation. Nothing is left in $TMPDIR, not even the killed worker's SUMO outputs.
TEST(CliSumo, KilledWorkerKeepsTheRestAndResumeCompletes) {
  const std::string bin = testing::fleetplay_bin();
  const std::string dir = testing::temp_dir("cli_killed_worker");
  const std::string tmp = testing::temp_dir("cli_killed_worker_tmpdir");
  const std::string common = "TMPDIR=" + tmp + " " + bin +
                             " eval --world sumo --policies greedy,rollout --param rollout.samples=300 "
                             "--demands high --episodes 6 --horizon 20 --jobs 2 --out ";
  const std::string out = dir + "/killed";
  std::thread killer([&] {
    // Once a few rows are on disk, kill worker 1 (one of this test's own processes).
    for (int i = 0; i < 600; ++i) {
      const std::string csv = std::filesystem::exists(out + "/results.csv") ? testing::read_file(out + "/results.csv") : "";
      if (std::count(csv.begin(), csv.end(), '\n') >= 4) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    testing::run_command("pkill -9 -f -- '--out " + out + " --shard 1/2'");
  });
  auto r = testing::run_command(common + out);
  killer.join();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("failures.csv"), std::string::npos) << r.output;
  const std::string failures = testing::read_file(out + "/failures.csv");
  EXPECT_EQ(std::count(failures.begin(), failures.end(), '\n'), 2) << failures;
  EXPECT_NE(failures.find("worker process"), std::string::npos) << failures;
  std::string csv = testing::read_file(out + "/results.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 12) << csv;  // header + 11 rows
  EXPECT_TRUE(std::filesystem::is_empty(tmp))
      << "left in " << tmp << ": " << std::filesystem::directory_iterator(tmp)->path();

  r = testing::run_command(common + out + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/failures.csv"));
  r = testing::run_command(common + dir + "/fresh");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(without_timings(testing::read_file(out + "/results.csv")),
            without_timings(testing::read_file(dir + "/fresh/results.csv")));
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// SUMO's outputs go to a temporary folder under $TMPDIR, removed when it is done.
TEST(CliSumo, CheckRoutesComparesPlannedAndSumoTimes) {
  const std::string tmp = testing::temp_dir("check_routes_tmpdir");
  const auto r = testing::run_command("TMPDIR=" + tmp + " " + testing::fleetplay_bin() + " check-routes --pairs 200");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("pairs        200: 0 SUMO cannot route"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("planned epochs x epoch vs SUMO: median"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_empty(tmp)) << "left in " << tmp;
  const auto bad = testing::run_command("TMPDIR=/nonexistent/tmp " + testing::fleetplay_bin() + " check-routes --pairs 5");
  EXPECT_NE(bad.exit_code, 0) << bad.output;
  EXPECT_NE(bad.output.find("TMPDIR=/nonexistent/tmp is not a folder"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// An option that would do nothing is refused with the reason; --gui and --connect imply
// world sumo; the seed shown is the one typed.
TEST(CliOptions, OptionsThatWouldDoNothingAreRefused) {
  const std::string bin = testing::fleetplay_bin();
  for (const std::string opts : {"--world model --gui", "--world model --connect 127.0.0.1:1",
                                 "--world model --bridge traci", "--world model --verbose", "--gui-quit",
                                 "--gui-delay 10", "--replay-start \"2008-05-20 21:00\"",
                                 "--replay trips.csv", "--gui-screenshot x.png", "--world model --gui-screenshot x.png",
                                 "--replay-hours 24", "--demand-schedule 0:low,30:high --demand high",
                                 "--demand-schedule 0:low --replay t.csv --replay-start \"2008-05-20 21:00\"",
                                 "--policy greedy --param switching.library=models/default"}) {
    const auto r = testing::run_command(bin + " run " + opts);
    EXPECT_EQ(r.exit_code, 2) << opts << "\n" << r.output;
    EXPECT_NE(r.output.find("fleetplay: "), std::string::npos) << opts << "\n" << r.output;
  }
  const auto eval_bridge = testing::run_command(bin + " eval --bridge traci --out " + testing::temp_dir("cli_refused"));
  EXPECT_EQ(eval_bridge.exit_code, 2) << eval_bridge.output;
  EXPECT_NE(eval_bridge.output.find("needs a world with a simulator, not --world model"), std::string::npos) << eval_bridge.output;
  const auto seeded = testing::run_command(bin + " run --world model --seed 3 --horizon 5");
  EXPECT_EQ(seeded.exit_code, 0) << seeded.output;
  EXPECT_NE(seeded.output.find("seed 3 (episode seed "), std::string::npos) << seeded.output;
  // --connect without --world means world sumo (here: nobody listens, so SUMO fails to start).
  const auto connect = testing::run_command(bin + " run --connect 127.0.0.1:1 --horizon 5");
  EXPECT_EQ(connect.exit_code, 2) << connect.output;
  EXPECT_NE(connect.output.find("SUMO failed to start"), std::string::npos) << connect.output;
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// Lines of a file (0 while it does not exist).
long lines_of(const std::string& path) {
  if (!std::filesystem::exists(path)) return 0;
  const std::string text = testing::read_file(path);
  return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

// Sends `signal` (a pkill name) to the processes whose command line ends with `tail`
// once `path` has `lines` lines: this test's own fleetplay, not the shell around it.
std::thread signal_when(const std::string& path, long lines, const std::string& signal, const std::string& tail) {
  return std::thread([=] {
    for (int i = 0; i < 1200 && lines_of(path) < lines; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    testing::run_command("pkill -" + signal + " -f -- '" + tail + "$'");
  });
}

std::string results_without_timings(const std::string& dir) {
  std::string out;
  std::stringstream in(testing::read_file(dir + "/results.csv"));
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',', line.rfind(',') - 1)) + "\n";
  return out;
}

// Ctrl-C during an evaluation: the episodes that finished stay in results.csv, it says so
// and exits with 130; --resume runs only the rest, and the result is the uninterrupted one.
TEST(CliFaults, InterruptedEvalKeepsFinishedRowsAndResumes) {
  const std::string dir = testing::temp_dir("cli_sigint_eval");
  const std::string common = bin() + " eval --world model --policies rollout --param rollout.samples=3000 --demands high "
                                     "--episodes 6 --jobs 1 --out ";
  const std::string out = dir + "/stopped";
  std::thread interrupter = signal_when(out + "/results.csv", 3, "INT", "--out " + out);
  auto r = run_command(common + out);
  interrupter.join();
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  const long kept = lines_of(out + "/results.csv") - 1;
  EXPECT_GE(kept, 2);
  EXPECT_LT(kept, 6);
  r = run_command(common + out + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming: " + std::to_string(kept) + " of 6"), std::string::npos) << r.output;
  r = run_command(common + dir + "/fresh");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(results_without_timings(out), results_without_timings(dir + "/fresh"));
}

// SIGTERM during gen-data: every labelled state written is whole, exit 143, and the same
// command completes the file with each state once, in order.
TEST(CliFaults, TerminatedGenDataResumes) {
  const std::string dir = testing::temp_dir("cli_sigterm_gen");
  const std::string path = dir + "/labels.txt";
  const std::string command = bin() + " gen-data --demand high --states 3000 --param rollout.samples=1000 --out " + path;
  std::thread terminator = signal_when(path, 100, "TERM", "--out " + path);
  auto r = run_command(command);
  terminator.join();
  EXPECT_EQ(r.exit_code, 143) << r.output;
  EXPECT_NE(r.output.find("the same command resumes it"), std::string::npos) << r.output;
  const long header = 6, kept = lines_of(path) - header;
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, 3000);
  r = run_command(command);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming at state " + std::to_string(kept)), std::string::npos) << r.output;
  std::stringstream in(testing::read_file(path));
  std::string line;
  for (int i = 0; i < header; ++i) std::getline(in, line);
  long expected = 0;
  for (; std::getline(in, line); ++expected) ASSERT_EQ(line.rfind(std::to_string(expected) + " ", 0), 0u) << line;
  EXPECT_EQ(expected, 3000);
}

// Outputs that cannot be written: a clear message and exit 2, before any work is done.
TEST(CliFaults, UnwritableOutputIsAnInputError) {
  const std::string dir = testing::temp_dir("cli_unwritable");
  testing::write_file(dir + "/a-file", "x");
  auto r = run_command(bin() + " eval --world model --policies greedy --episodes 1 --out " + dir + "/a-file/eval");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(dir + "/a-file/eval"), std::string::npos) << r.output;
  r = run_command(bin() + " eval --world model --policies greedy --episodes 1 --out " + dir + "/a-file");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot create the output folder"), std::string::npos) << r.output;
  // A full disk: /dev/full takes no byte.
  r = run_command(bin() + " gen-data --demand high --states 5 --param rollout.samples=50 --out /dev/full");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/dev/full: cannot write the training data: No space left on device"), std::string::npos) << r.output;
  testing::write_file(dir + "/grid3.net.xml", testing::grid3_net_xml());
  r = run_command(bin() + " demand --trips " + testing::source_dir() + "/tests/fuzz/seeds/fuzz_trips_csv/grid3-trips.csv --net " +
                  dir + "/grid3.net.xml --hours 3-4 --out /dev/full");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/dev/full: error while writing"), std::string::npos) << r.output;
}

TEST(CliFaults, ConnectToAPortNobodyListensOn) {
  auto r = run_command(bin() + " run --connect 127.0.0.1:1 --horizon 5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no SUMO answers at 127.0.0.1:1"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("tripinfo"), std::string::npos) << r.output;  // no noise about files of a run that never was
  r = run_command(bin() + " run --connect localhost:http --horizon 5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("port 1-65535"), std::string::npos) << r.output;
}

// SIGTERM to an evaluation in world sumo (a batch system stopping it): it stops its worker
// processes, none is left running, finished rows stay, and --resume completes the table.
TEST(CliSumo, TerminatedEvalStopsItsWorkersAndResumes) {
  const std::string dir = testing::temp_dir("cli_sigterm_sumo");
  const std::string out = dir + "/stopped";
  const std::string common = bin() + " eval --world sumo --policies greedy --demands high --episodes 8 --horizon 30 --jobs 2 --out ";
  std::thread terminator = signal_when(out + "/results.csv", 3, "TERM", "--out " + out);
  auto r = run_command(common + out);
  terminator.join();
  EXPECT_EQ(r.exit_code, 143) << r.output;
  EXPECT_NE(r.output.find("interrupted"), std::string::npos) << r.output;
  // [d]: the pattern does not match the shell that runs pgrep.
  EXPECT_NE(run_command("pgrep -f -- '--out " + out + " --shar[d]'").exit_code, 0) << "a worker is still running";
  const long kept = lines_of(out + "/results.csv") - 1;
  EXPECT_GE(kept, 2);
  EXPECT_LT(kept, 8);
  EXPECT_FALSE(std::filesystem::exists(out + "/failures.csv")) << testing::read_file(out + "/failures.csv");
  r = run_command(common + out + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(lines_of(out + "/results.csv"), 9);
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// The report of a small evaluation: every section, and its pictures when gnuplot is there.
TEST(CliReport, AnEvaluationBecomesOnePageWithPictures) {
  const std::string dir = testing::temp_dir("cli_report");
  auto r = run_command(bin() + " eval --world model --policies greedy,rollout --param rollout.samples=200 --demands low,high "
                               "--episodes 2 --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(bin() + " report --results " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = testing::read_file(dir + "/report.md");
  for (const char* section : {"## Total wait", "## Wait per request", "## Where requests waited longest", "## The fleet",
                              "| Empty km |", "## Decision time", "| high | rollout |"})
    EXPECT_NE(page.find(section), std::string::npos) << section << "\n" << page;
  EXPECT_EQ(page.find("## Wait by hour"), std::string::npos) << "one-hour episodes have no hourly section";
  if (r.output.find("gnuplot not found") == std::string::npos)
    for (const char* png : {"chart", "waits", "map", "fleet", "decisions"}) {
      EXPECT_TRUE(std::filesystem::exists(dir + "/report/" + png + ".png")) << png;
      EXPECT_NE(page.find(std::string("(report/") + png + ".png)"), std::string::npos) << png;
    }
  // A map that is not the run's: the page says so instead of drawing nonsense.
  const std::string other_map = testing::temp_dir("report_other_map") + "/grid3.net.xml";
  testing::write_file(other_map, testing::grid3_net_xml());
  r = run_command(bin() + " report --results " + dir + " --net " + other_map);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no request's pickup junction is in the map"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// What a command printed, without the lines that measure this machine.
std::string without_timing_lines(const std::string& output) {
  std::string out;
  std::stringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("decisions", 0) == 0 || line.rfind("timing", 0) == 0) continue;
    // A table row: its last cell is the decision time (raw figures) or needs no comparing.
    out += (line.rfind("| ", 0) == 0 ? line.substr(0, line.rfind(" | ")) : line) + "\n";
  }
  return out;
}

std::vector<std::string> options_in_help(const std::string& help) {
  std::vector<std::string> names;
  std::stringstream in(help);
  for (std::string line; std::getline(in, line);) {
    const size_t at = line.find("--");
    if (at == std::string::npos || line.find_first_not_of(" ,-h") < at) continue;  // an option's own line only
    size_t end = at + 2;
    while (end < line.size() && (std::isalnum(static_cast<unsigned char>(line[end])) || line[end] == '-')) ++end;
    const std::string name = line.substr(at, end - at);
    if (name != "--help") names.push_back(name);
  }
  return names;
}

// Every option of run and eval, in each world, either changes what the command does (what
// it prints, or files it writes) or is refused with exit 2 and a message. The options come
// from --help: a new option fails here until it is given a case.
class EveryOption : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryOption, ActsOrIsRefused) {
  const std::string world = GetParam(), other = world == "model" ? "sumo" : "model";
  const std::string src = testing::source_dir();
  // {tmp}: a fresh folder of the case; "covered: WHY" for what needs more than a short run.
  const std::map<std::string, std::map<std::string, std::string>> cases = {
      {"run",
       {{"--config", "--config " + src + "/configs/table2-downtown.toml"},
        {"--seed", "--seed 7"},
        {"--taxis", "--taxis 2"},
        {"--horizon", "--horizon 7"},
        {"--max-wait", "--max-wait 0.5"},
        {"--unplanned-max-wait", "--unplanned-max-wait"},
        {"--set", "--set scenario.taxis=2"},
        {"--param", "--param rollout.samples=50"},
        {"--replay", "--replay {tmp}/trips.csv"},
        {"--replay-start", "--replay-start \"2008-05-23 04:00\""},
        {"--replay-hours", "--replay-hours 2"},
        {"--utc-offset", "--utc-offset -8"},
        {"--write-routes", "--write-routes {tmp}/taxis.rou.xml"},
        {"--policy", "--policy auction"},
        {"--demand", "--demand high"},
        {"--demand-schedule", "--demand-schedule 0:low,2:high"},
        {"--world", "--world " + other},
        {"--bridge", "--bridge traci"},
        {"--gui", "covered: CliSumo.GuiRunsInSumoGui (needs a display)"},
        {"--gui-delay", "--gui-delay 10"},
        {"--gui-quit", "--gui-quit"},
        {"--gui-screenshot", "--gui-screenshot {tmp}/x.png"},
        {"--gui-screenshot-at", "--gui-screenshot-at 1"},
        {"--connect", "--connect 127.0.0.1:1"},
        {"--verbose", "--verbose"},
        {"--sumocfg", "--sumocfg " + src + "/sumo_scenarios/downtown.sumocfg"},
        {"--compare", "--compare auction"},
        {"--out", "--out {tmp}/out"}}},
      {"eval",
       {{"--config", "--config " + src + "/configs/table2-downtown.toml"},
        {"--seed", "--seed 7"},
        {"--taxis", "--taxis 2"},
        {"--horizon", "--horizon 7"},
        {"--max-wait", "--max-wait 0.5"},
        {"--unplanned-max-wait", "--unplanned-max-wait"},
        {"--set", "--set scenario.taxis=2"},
        {"--param", "--param rollout.samples=50"},
        {"--policies", "--policies auction"},
        {"--demands", "--demands high"},
        {"--demand-schedule", "--demand-schedule 0:low,2:high"},
        {"--episodes", "--episodes 2"},
        {"--jobs", "covered: CliSumo.RunInSumoIsTheDefaultAndEvalIsTheSameForAnyJobs (results must not change)"},
        {"--world", "--world " + other},
        {"--bridge", "--bridge traci"},
        {"--out", "covered: every case writes its results there"},
        {"--progress", "--progress"},
        {"--sumocfg", "--sumocfg " + src + "/sumo_scenarios/downtown.sumocfg"},
        {"--resume", "--resume"}}}};
  for (const auto& [sub, options] : cases) {
    const auto help = run_command(bin() + " " + sub + " --help");
    for (const std::string& name : options_in_help(help.output))
      EXPECT_TRUE(options.count(name)) << sub << " " << name << " has no case in this test";
    const std::string tmp = testing::temp_dir("cli_options_" + sub + "_" + world);
    // The base command; a case's option takes the place of the base's own.
    const std::map<std::string, std::string> base_options = {
        {"--world", world}, {"--horizon", "5"}, {"--policies", "greedy"}, {"--episodes", "1"}, {"--out", tmp + "/eval"}};
    auto command = [&](const std::string& replaced, const std::string& args) {
      std::string c = bin() + " " + sub;
      for (const auto& [option, value] : base_options)
        if (option != replaced && (sub == "eval" || (option != "--policies" && option != "--episodes" && option != "--out")))
          c += " " + option + " " + value;
      return c + " " + args;
    };
    const std::string plain = without_timing_lines(run_command(command("", "")).output);
    for (const auto& [name, args] : options) {
      if (args.rfind("covered:", 0) == 0) continue;
      const std::string dir = testing::temp_dir("cli_options_case_" + world);
      std::string a = args;
      for (size_t at; (at = a.find("{tmp}")) != std::string::npos;) a.replace(at, 5, dir);
      testing::write_file(dir + "/trips.csv", "request_time_s,dropoff_time_s,pickup_node,dropoff_node,pickup_lat,pickup_lon,"
                                              "dropoff_lat,dropoff_lon\n1211522640,1211523000,3,7,0,0,0,0\n");
      const auto r = run_command(command(name, a));
      const bool wrote = std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) > 1;
      const bool refused = r.exit_code == 2 && r.output.find("fleetplay: ") != std::string::npos;
      const bool acted = r.exit_code == 0 && (without_timing_lines(r.output) != plain || wrote);
      EXPECT_TRUE(refused || acted) << sub << " in world " << world << ": " << a << " was ignored (exit " << r.exit_code
                                    << ")\n" << r.output;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, EveryOption, ::testing::Values("model", "sumo"));

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// Under mpirun (fleetplay-mpi): the same files as one process, timings aside, for any number
// of ranks, in both worlds, and gen-data byte for byte.
TEST(CliMpi, EvalAndGenDataOnRanksEqualOneProcess) {
  if (testing::mpirun(2).empty()) GTEST_SKIP() << "built without MPI";
  const std::string dir = testing::temp_dir("cli_mpi_same");
  for (const std::string world : {"model", "sumo"}) {
    const std::string args = " eval --world " + world + " --policies greedy,rollout --param rollout.samples=300 --demands low,high "
                             "--episodes 3 --horizon 20 --out ";
    auto r = run_command(bin() + args + dir + "/one-" + world);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (int ranks : {2, 3}) {
      const std::string out = dir + "/" + world + "-" + std::to_string(ranks);
      r = run_command(testing::mpirun(ranks) + args + out);
      ASSERT_EQ(r.exit_code, 0) << r.output;
      EXPECT_EQ(results_without_timings(out), results_without_timings(dir + "/one-" + world)) << world << " " << ranks;
      EXPECT_EQ(testing::read_file(out + "/requests.csv"), testing::read_file(dir + "/one-" + world + "/requests.csv"));
    }
  }
  const std::string gen = " gen-data --demand high --states 120 --param rollout.samples=200 --out ";
  ASSERT_EQ(run_command(bin() + gen + dir + "/one.txt").exit_code, 0);
  auto r = run_command(testing::mpirun(3) + gen + dir + "/ranks.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(testing::read_file(dir + "/ranks.txt"), testing::read_file(dir + "/one.txt"));
}

// A rank killed mid-run takes the run down (mpirun ends them all), but every finished row is
// on disk, and the same command with --resume does only the rest: nothing lost or twice.
TEST(CliMpi, AKilledRankLosesNothingAndResumeCompletes) {
  if (testing::mpirun(3).empty()) GTEST_SKIP() << "built without MPI";
  const std::string dir = testing::temp_dir("cli_mpi_killed");
  const std::string out = dir + "/killed";
  const std::string args = " eval --world model --policies rollout --param rollout.samples=3000 --demands high --episodes 9 --out ";
  std::thread killer([&] {
    for (int i = 0; i < 1200 && lines_of(out + "/results.csv") < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    // The newest rank ([m]: not this shell's own command line).
    testing::run_command("pkill -9 -n -f -- 'fleetplay-mp[i] eval .*--out " + out + "$'");
  });
  auto r = run_command(testing::mpirun(3) + args + out);
  killer.join();
  EXPECT_NE(r.exit_code, 0) << r.output;
  const long kept = lines_of(out + "/results.csv") - 1;
  EXPECT_GE(kept, 2);
  EXPECT_LT(kept, 9);
  r = run_command(testing::mpirun(3) + args + out + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming: "), std::string::npos) << r.output;
  r = run_command(bin() + args + dir + "/fresh");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(results_without_timings(out), results_without_timings(dir + "/fresh"));
  // gen-data the same way: the file keeps its whole blocks, the rerun completes it exactly.
  const std::string labels = dir + "/labels.txt";
  const std::string gen = " gen-data --demand high --states 3000 --param rollout.samples=1000 --out ";
  std::thread gen_killer([&] {
    for (int i = 0; i < 1200 && lines_of(labels) < 200; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    testing::run_command("pkill -9 -n -f -- 'fleetplay-mp[i] gen-data .*--out " + labels + "$'");
  });
  r = run_command(testing::mpirun(3) + gen + labels);
  gen_killer.join();
  EXPECT_NE(r.exit_code, 0) << r.output;
  r = run_command(testing::mpirun(3) + gen + labels);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming at state"), std::string::npos) << r.output;
  ASSERT_EQ(run_command(bin() + gen + dir + "/labels-one.txt").exit_code, 0);
  EXPECT_EQ(testing::read_file(labels), testing::read_file(dir + "/labels-one.txt"));
}

// SIGTERM to mpirun (a batch system ending the job): the ranks stop, none is left running,
// the finished rows stay, and --resume completes the evaluation without duplicates.
TEST(CliMpi, TerminatedMpirunKeepsTheRowsAndResumeCompletes) {
  if (testing::mpirun(2).empty()) GTEST_SKIP() << "built without MPI";
  const std::string out = testing::temp_dir("cli_mpi_terminated") + "/eval";
  const std::string args = " eval --world model --policies rollout --param rollout.samples=3000 --demands high --episodes 9 --out ";
  std::thread terminator([&] {
    for (int i = 0; i < 1200 && lines_of(out + "/results.csv") < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    testing::run_command("pkill -TERM -f -- '^mpirun .*--out " + out + "$'");
  });
  auto r = run_command(testing::mpirun(2) + args + out);
  terminator.join();
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("interrupted"), std::string::npos) << r.output;
  EXPECT_NE(run_command("pgrep -f -- 'fleetplay-mp[i] eval .*--out " + out + "$'").exit_code, 0) << "a rank is still running";
  const long kept = lines_of(out + "/results.csv") - 1;
  EXPECT_GE(kept, 2);
  EXPECT_LT(kept, 9);
  r = run_command(testing::mpirun(2) + args + out + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(lines_of(out + "/results.csv"), 10);
}

TEST(CliMpi, BadUsageIsSaid) {
  if (testing::mpirun(2).empty()) GTEST_SKIP() << "built without MPI";
  const std::string dir = testing::temp_dir("cli_mpi_usage");
  auto r = run_command(testing::mpirun(2) + " eval --world model --policies greedy --episodes 2 --jobs 2 --out " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the ranks are the jobs"), std::string::npos) << r.output;
  r = run_command(testing::mpirun(2) + " gen-data --demand high --states 5 --jobs 2 --out " + dir + "/x.txt");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string eval = " eval --world model --policies greedy --episodes 1 --out " + dir + "/e";
  ASSERT_EQ(run_command(testing::mpirun(2) + eval).exit_code, 0);
  r = run_command(testing::mpirun(3) + eval + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("nothing to run"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// sweep: each grid point is the eval with that point's parameters, in OUT/POINT; sweep.md
// compares them; --resume reaches every point; under mpirun the ranks share each point.
TEST(CliSweep, EveryPointIsItsEvalAndTheSummaryComparesThem) {
  const std::string dir = testing::temp_dir("cli_sweep");
  const std::string common = " --world model --policies greedy,rollout --demands high --episodes 2";
  auto r = run_command(bin() + " sweep" + common + " --grid 'rollout.samples=100,300;rollout.lookahead=4' --out " + dir + "/s");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = testing::read_file(dir + "/s/sweep.md");
  for (const char* point : {"rollout.samples=100+rollout.lookahead=4", "rollout.samples=300+rollout.lookahead=4"})
    EXPECT_NE(summary.find(std::string("| [") + point + "]"), std::string::npos) << point << "\n" << summary;
  EXPECT_EQ(lines_of(dir + "/s/sweep.csv"), 5);  // header + 2 points x 2 policies
  r = run_command(bin() + " eval" + common + " --param rollout.samples=300 --param rollout.lookahead=4 --out " + dir + "/direct");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(results_without_timings(dir + "/s/rollout.samples=300+rollout.lookahead=4"), results_without_timings(dir + "/direct"));
  r = run_command(bin() + " sweep" + common + " --grid 'rollout.samples=100,300;rollout.lookahead=4' --out " + dir + "/s --resume");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(count_of(r.output, "resuming: 4 of 4"), 2) << r.output;
  if (!testing::mpirun(2).empty()) {
    r = run_command(testing::mpirun(2) + " sweep" + common + " --grid 'rollout.samples=100,300;rollout.lookahead=4' --out " + dir + "/m");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* point : {"rollout.samples=100+rollout.lookahead=4", "rollout.samples=300+rollout.lookahead=4"})
      EXPECT_EQ(results_without_timings(dir + "/m/" + point), results_without_timings(dir + "/s/" + point)) << point;
  }
  for (const std::string bad : {"rollout.samples", "samples=1,2", "rollout.samples=1;rollout.samples=2", ""}) {
    r = run_command(bin() + " sweep" + common + " --grid '" + bad + "' --out " + dir + "/bad");
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
  }
}

// A scenario-file key as an axis (the fleet-size question): each point is eval --set KEY=V,
// and along one numeric axis sweep.md shows the curve of waits against it.
TEST(CliSweep, AScenarioKeyIsAnAxisWithItsCurve) {
  const std::string dir = testing::temp_dir("cli_sweep_taxis");
  const std::string common = " --world model --policies greedy,auction --demands high --episodes 2";
  auto r = run_command(bin() + " sweep" + common + " --grid scenario.taxis=2,5 --out " + dir + "/s");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(bin() + " eval" + common + " --set scenario.taxis=5 --out " + dir + "/direct");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(results_without_timings(dir + "/s/scenario.taxis=5"), results_without_timings(dir + "/direct"));
  r = run_command(bin() + " eval" + common + " --taxis 5 --out " + dir + "/flag");
  EXPECT_EQ(results_without_timings(dir + "/flag"), results_without_timings(dir + "/direct"));
  const std::string summary = testing::read_file(dir + "/s/sweep.md");
  EXPECT_NE(summary.find("| p90 wait (min) | served |"), std::string::npos) << summary;
  if (summary.find("gnuplot") == std::string::npos) {
    EXPECT_NE(summary.find("(sweep.png)"), std::string::npos) << summary;
    EXPECT_TRUE(std::filesystem::exists(dir + "/s/sweep.png"));
  }
  // --set's value is checked as the file's own would be, and named.
  for (const std::string bad : {"scenario.taxis=0", "scenario.taxi=3", "taxis=3", "scenario.taxis"}) {
    r = run_command(bin() + " run --world model --set " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
    EXPECT_NE(r.output.find("taxi"), std::string::npos) << bad << "\n" << r.output;
  }
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// A user's SUMO dispatched over TraCI by `fleetplay dispatch` gives the in-process run's
// waits, person by person (both read SUMO's tripinfo).
TEST(CliSumoScenario, DispatchOverTraciGivesTheInProcessResult) {
  const std::string cfg = testing::shared_dir() + "/data/scenarios/sumo-taxi-tests/2taxis_10persons/run.sumocfg";
  if (!std::filesystem::exists(cfg)) GTEST_SKIP() << "SUMO's taxi tests are not at " << cfg;
  const std::string dir = testing::temp_dir("cli_dispatch");
  const int port = 21000 + static_cast<int>(getpid() % 20000);
  const std::string server = "SUMO_HOME=/usr/share/sumo sumo -c " + cfg + " --device.taxi.dispatch-algorithm traci " +
                             "--remote-port " + std::to_string(port) + " --tripinfo-output " + dir +
                             "/sumo-tripinfo.xml --tripinfo-output.write-unfinished true --no-step-log true > " + dir +
                             "/sumo.log 2>&1 &";
  ASSERT_EQ(std::system(server.c_str()), 0);
  testing::CommandResult d;
  for (int attempt = 0; attempt < 50; ++attempt) {  // until SUMO listens
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    d = testing::run_command(bin() + " dispatch --connect 127.0.0.1:" + std::to_string(port) + " --sumocfg " + cfg +
                             " --policy greedy --tripinfo " + dir + "/sumo-tripinfo.xml --out " + dir + "/dispatch");
    if (d.output.find("no SUMO answers") == std::string::npos) break;
  }
  ASSERT_EQ(d.exit_code, 0) << d.output;
  // No --policy: a user's scenario runs greedy unless told otherwise (the embedded default's
  // switching has no networks for this map).
  const auto run = testing::run_command(bin() + " run --sumocfg " + cfg + " --out " + dir + "/run");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  auto rows = [](const std::string& path) {
    std::istringstream in(testing::read_file(path));
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  };
  const std::vector<std::string> a = rows(dir + "/dispatch/requests.csv"), b = rows(dir + "/run/requests.csv");
  ASSERT_EQ(a.size(), 11u);  // the header and the ten persons
  EXPECT_EQ(a, b);
  EXPECT_NE(run.output.find("served 10"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// docs/configuration.md cannot go stale: its reference part is `fleetplay reference` (the
// registries' own declarations), and every key the scenario file's loader accepts (as its
// "unknown key" message lists them) is documented.
TEST(CliDocs, TheConfigurationPageIsTheRegistriesOwnAndHasEveryKey) {
  const std::string page = testing::read_file(testing::source_dir() + "/docs/configuration.md");
  const auto reference = run_command(bin() + " reference");
  ASSERT_EQ(reference.exit_code, 0) << reference.output;
  const size_t at = page.find("## Policies and their options");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(page.substr(at), reference.output)
      << "docs/configuration.md is stale: regenerate its reference part with `build/fleetplay reference`";
  const std::string dir = testing::temp_dir("cli_docs");
  const std::string net = "net = \"" + testing::source_dir() + "/nets/downtown.net.xml\"\n";
  for (const std::string table : {"scenario", "demand", "sumo", "run", "eval"}) {
    std::string toml = "[scenario]\n" + net + "[demand.requests_per_hour]\nlow = 3\n[" + table + "]\nno_such_key = 1\n";
    if (table == "scenario") toml = "[scenario]\n" + net + "no_such_key = 1\n[demand.requests_per_hour]\nlow = 3\n";
    if (table == "demand") toml = "[scenario]\n" + net + "[demand]\nno_such_key = 1\n[demand.requests_per_hour]\nlow = 3\n";
    testing::write_file(dir + "/c.toml", toml);
    const auto r = run_command(bin() + " run --config " + dir + "/c.toml");
    const size_t open = r.output.find("(expected "), close = r.output.find(')', open);
    ASSERT_NE(open, std::string::npos) << r.output;
    std::istringstream keys(r.output.substr(open + 10, close - open - 10));
    for (std::string key; std::getline(keys, key, ',');) {
      key.erase(0, key.find_first_not_of(' '));
      if (key == "no_such_key") continue;
      EXPECT_NE(page.find(table + "." + key), std::string::npos)
          << "docs/configuration.md does not document " << table << "." << key;
    }
  }
}

}  // namespace
}  // namespace fleetplay

namespace fleetplay {
namespace {

// The README's tour runs as written (its outputs into a scratch folder, sumo-gui under
// xvfb-run at full speed), so the guide cannot go stale. Commands on ../shared's data are
// skipped where it is absent.
TEST(CliTour, TheReadmesTourRuns) {
  const std::string readme = testing::read_file(testing::source_dir() + "/README.md");
  const size_t begin = readme.find("## A tour"), end = readme.find("\n## ", begin + 1);
  ASSERT_NE(begin, std::string::npos);
  const std::string tour = readme.substr(begin, end - begin);
  const std::string dir = testing::temp_dir("cli_tour");
  const bool shared = std::filesystem::exists(testing::shared_dir() + "/data");
  const bool display = testing::run_command("command -v xvfb-run && command -v sumo-gui").exit_code == 0;
  int ran = 0;
  for (size_t at = tour.find("```sh\n"); at != std::string::npos; at = tour.find("```sh\n", at)) {
    const size_t close = tour.find("```", at + 6);
    std::istringstream lines(tour.substr(at + 6, close - at - 6));
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("build/fleetplay ", 0) != 0) continue;
      if (line.find("../shared") != std::string::npos && !shared) continue;
      std::string c = line;
      for (size_t o; (o = c.find(" out/")) != std::string::npos;) c.replace(o, 5, " " + dir + "/");
      for (size_t o; (o = c.find("=out/")) != std::string::npos;) c.replace(o, 5, "=" + dir + "/");
      c.replace(0, 15, bin());
      if (c.find(" --gui") != std::string::npos) {
        if (!display) continue;
        c = "xvfb-run -a -s '-screen 0 1280x900x24' " + c + " --gui-delay 0";
      }
      const auto r = run_command("cd " + testing::source_dir() + " && " + c);
      EXPECT_EQ(r.exit_code, 0) << "README tour: " << line << "\n" << r.output;
      ++ran;
    }
    at = close + 3;
  }
  EXPECT_GE(ran, shared ? 9 : 5);
}

}  // namespace
}  // namespace fleetplay
