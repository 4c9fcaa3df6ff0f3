#include "graph/turn_graph.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <tuple>

#include "graph/strongly_connected.h"

namespace fleetplay {

TurnGraph::TurnGraph(const SumoNet& net, bool signal_delays) {
  const int n = static_cast<int>(net.edges.size());
  offset_.assign(n + 1, 0);
  for (const NetConnection& c : net.connections) ++offset_[c.from_edge + 1];
  for (int e = 0; e < n; ++e) offset_[e + 1] += offset_[e];
  to_.resize(net.connections.size());
  passage_s_.resize(net.connections.size());
  std::vector<int32_t> fill(offset_.begin(), offset_.end() - 1);
  for (const NetConnection& c : net.connections) {
    to_[fill[c.from_edge]] = c.to_edge;
    passage_s_[fill[c.from_edge]++] = c.passage_s + (signal_delays ? c.signal_s : 0.0);
  }
}

std::vector<char> TurnGraph::largest_component() const {
  const int n = num_streets();
  std::vector<std::pair<int, int>> arcs;
  arcs.reserve(to_.size());
  for (int e = 0; e < n; ++e)
    for (int k = offset_[e]; k < offset_[e + 1]; ++k) arcs.emplace_back(e, to_[k]);
  int count = 0;
  const std::vector<int> component = strongly_connected_components(n, arcs, &count);
  std::vector<int> size(count, 0);
  for (int e = 0; e < n; ++e) ++size[component[e]];
  const int largest = count == 0 ? -1 : static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<char> kept(n, 0);
  // A lone street is its own component; it is no place to drive unless it turns into itself.
  if (largest >= 0 && size[largest] > 1)
    for (int e = 0; e < n; ++e) kept[e] = component[e] == largest;
  return kept;
}

void TurnGraph::shortest_from(int source, const std::vector<double>& street_s, std::vector<double>& seconds,
                              std::vector<int32_t>& first) const {
  const int n = num_streets();
  seconds.assign(n, std::numeric_limits<double>::infinity());
  first.assign(n, -1);
  std::vector<char> done(n, 0);
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  seconds[source] = 0;
  first[source] = source;
  queue.emplace(0.0, source);
  while (!queue.empty()) {
    const auto [t, e] = queue.top();
    queue.pop();
    if (done[e]) continue;
    done[e] = 1;
    for (int k = offset_[e]; k < offset_[e + 1]; ++k) {
      const int f = to_[k];
      if (done[f]) continue;
      const double nt = t + passage_s_[k] + street_s[f];
      if (nt < seconds[f]) {
        seconds[f] = nt;
        first[f] = e == source ? f : first[e];
        queue.emplace(nt, f);
      }
    }
  }
}

}  // namespace fleetplay
