// The bad-input corpus (tests/bad_inputs/cases.txt): each broken file, run through the
// command that reads it, ends with exit code 2 and a message naming the file, the line
// and the reason; never a crash, a hang or a partial output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "test_support.h"

namespace fleetplay {
namespace {

struct BadInput {
  std::string file, command, expected;
  int line = 0;  // in cases.txt
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << "cases.txt:" << c.line << " " << c.file; }

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::string folder() { return testing::source_dir() + "/tests/bad_inputs"; }

// The broken SUMO nets are made here, from that grid and a few lines of XML, not committed:
// files named *.net.xml in the repository read as SUMO data.
// Inputs the test writes (not kept as files: they look like the shared data).
std::map<std::string, std::string> broken_nets() {
  const std::string grid = testing::grid3_net_xml();
  std::string binary;
  for (int k = 0; k < 1024; ++k) binary += static_cast<char>(k % 256);
  std::string bad_length = grid;
  bad_length.replace(bad_length.find("length=\"100.00\""), 16, "length=\"long\"");
  std::string three_parts = "<net>\n";
  for (int k = 0; k < 3; ++k) {
    const std::string a = "a" + std::to_string(k), b = "b" + std::to_string(k);
    three_parts += "<edge id=\"" + a + b + "\" from=\"" + a + "\" to=\"" + b + "\"><lane id=\"x" + a + "\" speed=\"10\" length=\"10\"/></edge>\n";
    three_parts += "<edge id=\"" + b + a + "\" from=\"" + b + "\" to=\"" + a + "\"><lane id=\"y" + a + "\" speed=\"10\" length=\"10\"/></edge>\n";
    three_parts += "<junction id=\"" + a + "\" x=\"" + std::to_string(1000 * k) + "\" y=\"0\"/><junction id=\"" + b + "\" x=\"" +
                   std::to_string(1000 * k + 10) + "\" y=\"0\"/>\n";
  }
  // Two junctions, a street each way, u-turns between them; the broken ones below damage
  // one connection.
  const std::string two_way =
      "<net>\n<edge id=\":a_0\" function=\"internal\"><lane id=\":a_0_0\" index=\"0\" speed=\"5\" length=\"3\"/></edge>\n"
      "<edge id=\"ab\" from=\"a\" to=\"b\"><lane id=\"ab_0\" index=\"0\" speed=\"10\" length=\"100\"/></edge>\n"
      "<edge id=\"ba\" from=\"b\" to=\"a\"><lane id=\"ba_0\" index=\"0\" speed=\"10\" length=\"100\"/></edge>\n"
      "<junction id=\"a\" x=\"0\" y=\"0\"/><junction id=\"b\" x=\"100\" y=\"0\"/>\n"
      "<connection from=\"ba\" to=\"ab\" fromLane=\"0\" toLane=\"0\" via=\":a_0_0\"/>\n"
      "<connection from=\"ab\" to=\"ba\" fromLane=\"0\" toLane=\"LANE\"/>\n</net>\n";
  std::string bad_lane = two_way, bad_via = two_way;
  bad_lane.replace(bad_lane.find("LANE"), 4, "2");
  bad_via.replace(bad_via.find("LANE"), 4, "0\" via=\":nowhere_0");
  // The 3 x 3 grid placed in San Francisco (UTM zone 10), for the commands that need a real
  // projection (trace and report cases: {gen}/sf-grid3.net.xml).
  std::string sf_grid = grid;
  const std::string plain_location = "netOffset=\"0.00,0.00\"";
  sf_grid.replace(sf_grid.find(plain_location), plain_location.size(), "netOffset=\"-551000.00,-4180000.00\"");
  sf_grid.replace(sf_grid.find("projParameter=\"!\""), 17,
                  "projParameter=\"+proj=utm +zone=10 +ellps=WGS84 +datum=WGS84 +units=m +no_defs\"");
  return {
      {"sf-grid3.net.xml", sf_grid},
      {"osm-not-xml.osm", "this is not OpenStreetMap\n"},
      {"osm-truncated.osm",
       "<?xml version=\"1.0\"?>\n<osm version=\"0.6\">\n<node id=\"1\" lat=\"37.7\" lon=\"-122.4\"/>\n"
       "<way id=\"2\"><nd ref=\"1\"/><nd ref=\"9\"/><tag k=\"highway\" v=\"residential\"/></way>\n"},
      {"traces-bad-values/new_bad.txt",
       "37.77 nan 0 1211018400\n1e308 -122.42 1 1211018340\n-95.0 -122.42 0 1211018280\n37.77 -122.42 7 1211018220\n"
       "37.77 -122.42 1 -5\n37.77 -122.42\n \n"},
      {"net-empty.net.xml", ""},
      {"net-connection-lane.net.xml", bad_lane},
      {"net-connection-via.net.xml", bad_via},
      {"net-truncated.net.xml", grid.substr(0, grid.size() / 2)},
      {"net-binary.net.xml", binary},
      {"net-not-a-net.net.xml", "<?xml version=\"1.0\"?>\n<routes>\n  <vehicle id=\"v\" depart=\"0\"/>\n</routes>\n"},
      {"net-bad-length.net.xml", bad_length},
      {"net-no-drivable-edge.net.xml",
       "<net>\n<edge id=\"e\" from=\"a\" to=\"b\"><lane id=\"e_0\" speed=\"2\" length=\"10\" allow=\"pedestrian\"/></edge>\n"
       "<junction id=\"a\" x=\"0\" y=\"0\"/><junction id=\"b\" x=\"10\" y=\"0\"/>\n</net>\n"},
      {"net-three-parts.net.xml", three_parts + "</net>\n"},
      {"net-unknown-junction.net.xml",
       "<net>\n<edge id=\"e\" from=\"a\" to=\"nowhere\"><lane id=\"e_0\" speed=\"10\" length=\"10\"/></edge>\n"
       "<junction id=\"a\" x=\"0\" y=\"0\"/>\n</net>\n"},
  };
}

std::vector<BadInput> load_cases() {
  std::ifstream in(folder() + "/cases.txt");
  std::vector<BadInput> cases;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const size_t a = line.find('|'), b = line.rfind('|');
    if (a == std::string::npos || a == b) throw std::runtime_error("cases.txt:" + std::to_string(n) + ": expected FILE | COMMAND | MESSAGE");
    cases.push_back({trim(line.substr(0, a)), trim(line.substr(a + 1, b - a - 1)), trim(line.substr(b + 1)), n});
  }
  return cases;
}

void replace_all(std::string& s, const std::string& what, const std::string& with) {
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + with.size())) s.replace(at, what.size(), with);
}

class BadInputCorpus : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputCorpus, ExitsWithTwoNamingFileLineAndReason) {
  const BadInput& c = GetParam();
  const std::string out = testing::temp_dir("bad_input_" + std::to_string(c.line)) + "/out";
  std::string command = c.command;
  std::string input = folder() + "/" + c.file;
  // The generated inputs, all in one folder ({gen}); a case's file may be one of them or a
  // folder of them.
  const std::string gen = testing::temp_dir("bad_input_gen_" + std::to_string(c.line));
  for (const auto& [name, text] : broken_nets()) {
    std::filesystem::create_directories(std::filesystem::path(gen + "/" + name).parent_path());
    testing::write_file(gen + "/" + name, text);
    if (name == c.file || name.rfind(c.file + "/", 0) == 0) input = gen + "/" + c.file;
  }
  replace_all(command, "{gen}", gen);
  replace_all(command, "{bin}", testing::fleetplay_bin());
  replace_all(command, "{in}", input);
  replace_all(command, "{dir}", folder());
  replace_all(command, "{src}", testing::source_dir());
  replace_all(command, "{out}", out);
  // A hang is a failure too: timeout's 124 is not 2.
  const auto r = testing::run_command("timeout 120 " + command);
  EXPECT_EQ(r.exit_code, 2) << "cases.txt:" << c.line << ": " << command << "\n" << r.output;
  if (c.file != "-") {
    EXPECT_NE(r.output.find(c.file), std::string::npos) << "the message does not name " << c.file << ":\n" << r.output;
  }
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in:\n" << r.output;
  EXPECT_EQ(r.output.find("error:"), std::string::npos) << "an internal error, not an input error:\n" << r.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << "left a partial output " << out;
}

std::string case_name(const ::testing::TestParamInfo<BadInput>& info) { return "line" + std::to_string(info.param.line); }

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputCorpus, ::testing::ValuesIn(load_cases()), case_name);

// Every file of the folder is named in cases.txt (a file nobody runs tests nothing): as a
// case's input, or in what a case's message must say (a demand file a config names).
TEST(BadInputCorpusFolder, EveryFileHasACase) {
  const std::string manifest = testing::read_file(folder() + "/cases.txt");
  for (const auto& e : std::filesystem::directory_iterator(folder())) {
    const std::string name = e.path().filename().string();
    if (name == "cases.txt") continue;
    EXPECT_NE(manifest.find(name), std::string::npos) << name << " has no case in cases.txt";
  }
  for (const auto& [name, text] : broken_nets()) {
    if (name == "sf-grid3.net.xml") continue;  // a net the cases run on, not a broken one
    EXPECT_NE(manifest.find(name.substr(0, name.find('/')) + " |"), std::string::npos)
        << name << " has no case in cases.txt";
  }
}

}  // namespace
}  // namespace fleetplay
