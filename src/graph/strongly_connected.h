#pragma once
// Strongly connected components of a directed graph (iterative Tarjan, no recursion so
// that city-sized graphs cannot overflow the stack).
#include <utility>
#include <vector>

namespace fleetplay {

// component[v] for each of n vertices; components are numbered 0..count-1.
std::vector<int> strongly_connected_components(int n, const std::vector<std::pair<int, int>>& arcs,
                                               int* count);

}  // namespace fleetplay
