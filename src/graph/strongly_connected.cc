#include "graph/strongly_connected.h"

#include <algorithm>

namespace fleetplay {

std::vector<int> strongly_connected_components(int n, const std::vector<std::pair<int, int>>& arcs,
                                               int* count) {
  std::vector<int> offset(n + 1, 0), target(arcs.size());
  for (const auto& a : arcs) ++offset[a.first + 1];
  for (int v = 0; v < n; ++v) offset[v + 1] += offset[v];
  {
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (const auto& a : arcs) target[fill[a.first]++] = a.second;
  }
  std::vector<int> index(n, -1), low(n, 0), component(n, -1), stack, call;
  std::vector<int> next_arc(n, 0);
  std::vector<char> on_stack(n, 0);
  int counter = 0, components = 0;
  for (int root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    call.push_back(root);
    while (!call.empty()) {
      const int v = call.back();
      if (index[v] < 0) {
        index[v] = low[v] = counter++;
        next_arc[v] = offset[v];
        stack.push_back(v);
        on_stack[v] = 1;
      }
      if (next_arc[v] < offset[v + 1]) {
        const int w = target[next_arc[v]++];
        if (index[w] < 0) {
          call.push_back(w);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      call.pop_back();
      if (!call.empty()) low[call.back()] = std::min(low[call.back()], low[v]);
      if (low[v] == index[v]) {
        int w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          component[w] = components;
        } while (w != v);
        ++components;
      }
    }
  }
  if (count) *count = components;
  return component;
}

}  // namespace fleetplay
