#include "learn/gcn_adjacency.h"

#include <algorithm>
#include <cmath>

#include "graph/street_graph.h"

namespace fleetplay {

GcnAdjacency gcn_adjacency(const StreetGraph& g) {
  const int n = g.num_nodes();
  std::vector<std::vector<int32_t>> links(n);
  for (int i = 0; i < n; ++i) {
    links[i].push_back(i);  // self loop
    for (const int32_t* j = g.neighbours_begin(i); j != g.neighbours_end(i); ++j) {
      links[i].push_back(*j);
      links[*j].push_back(i);
    }
  }
  GcnAdjacency a;
  a.nodes = n;
  a.offset.assign(1, 0);
  std::vector<float> degree(n);
  for (int i = 0; i < n; ++i) {
    std::sort(links[i].begin(), links[i].end());
    links[i].erase(std::unique(links[i].begin(), links[i].end()), links[i].end());
    degree[i] = static_cast<float>(links[i].size());
  }
  for (int i = 0; i < n; ++i) {
    for (int32_t j : links[i]) {
      a.index.push_back(j);
      a.value.push_back(1.0f / std::sqrt(degree[i] * degree[j]));
    }
    a.offset.push_back(static_cast<int32_t>(a.index.size()));
  }
  return a;
}

}  // namespace fleetplay
