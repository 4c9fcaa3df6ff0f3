#pragma once
// What the fuzz targets share: the input as a file (most readers take a path, as the
// program does), and a small street graph to read map-bound files against.
//
// A reader passes when it returns or throws InputError (the program's "exit 2 with the
// file, line and reason"); any other exception escapes and libFuzzer reports it as a crash,
// as it does for sanitizer findings.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "graph/street_graph.h"
#include "util/input_error.h"
#include "util/temporary_folder.h"

namespace fleetplay::fuzz {

// A folder of this process under $TMPDIR, made once, removed when the process exits.
inline const std::string& scratch_dir() {
  static const TemporaryFolder dir("fleetplay-fuzz");
  return dir.path();
}

// Writes the input to scratch_dir()/name and returns the path.
inline std::string input_file(const uint8_t* data, size_t size, const std::string& name) {
  const std::string path = scratch_dir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// A 3 x 3 grid of 100 m blocks, two-way streets, node r*3+c at (100c, 100r), ids "r_c":
// the ids the seed demand files and trips use.
inline const StreetGraph& grid3() {
  static const StreetGraph graph = [] {
    std::vector<GraphNode> nodes;
    std::vector<GraphEdge> edges;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) nodes.push_back({std::to_string(r) + "_" + std::to_string(c), 100.0 * c, 100.0 * r});
    auto add = [&](int a, int b) {
      edges.push_back({nodes[a].id + ">" + nodes[b].id, a, b, 100.0, 10.0, 1});
      edges.push_back({nodes[b].id + ">" + nodes[a].id, b, a, 100.0, 10.0, 1});
    };
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        if (c + 1 < 3) add(r * 3 + c, r * 3 + c + 1);
        if (r + 1 < 3) add(r * 3 + c, (r + 1) * 3 + c);
      }
    return StreetGraph(std::move(nodes), std::move(edges), GraphOptions{}, "grid3");
  }();
  return graph;
}

}  // namespace fleetplay::fuzz
