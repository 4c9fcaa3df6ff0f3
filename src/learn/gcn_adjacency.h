#pragma once
// The graph convolutions' normalised adjacency A_hat = D^-1/2 (A + I) D^-1/2 (Kipf & Welling),
// with A the street graph made undirected: a street i->j links i and j both ways.
#include <cstdint>
#include <vector>

namespace fleetplay {

class StreetGraph;

struct GcnAdjacency {  // CSR, symmetric
  int nodes = 0;
  std::vector<int32_t> offset, index;
  std::vector<float> value;
};
GcnAdjacency gcn_adjacency(const StreetGraph& graph);

}  // namespace fleetplay
