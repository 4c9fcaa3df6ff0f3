#pragma once
// Where idle taxis wait: the nested greedy k-median of the pickup distribution. Target 1
// minimises the expected travel time sum_n p(n) d(t, n) to the next request's pickup n,
// each later target the most of what is left given those before it, so the first f targets
// are a good spread for f idle taxis whatever f is. Computed once from the demand model
// (O(k * nodes * support) distance reads).
#include <cstdint>
#include <vector>

namespace fleetplay {

class Categorical;
class StreetGraph;

// Up to k distinct nodes, in greedy order; empty when the distribution has no support.
std::vector<int32_t> cover_targets(const StreetGraph& g, const Categorical& pickup, int k);

}  // namespace fleetplay
