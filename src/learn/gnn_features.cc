#include "learn/gnn_features.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace fleetplay {

GnnFeatures::GnnFeatures(const StreetGraph& graph, int agents) {
  shape_.nodes = graph.num_nodes();
  shape_.agents = agents;
  int32_t longest = 1;
  for (int i = 0; i < graph.num_nodes(); ++i) {
    const int32_t* row = graph.distance_row(i);
    longest = std::max(longest, *std::max_element(row, row + graph.num_nodes()));
  }
  tau_scale_ = 1.0f / static_cast<float>(longest);
}

void GnnFeatures::compute(const State& x, int agent, const Control* context, float* node_out,
                          float* global_out) const {
  const int m = shape_.agents, c = shape_.node_channels();
  if (static_cast<int>(x.agents.size()) != m)
    throw std::invalid_argument("GNN features for " + std::to_string(m) + " agents given a state with " +
                                std::to_string(x.agents.size()));
  std::fill(node_out, node_out + shape_.node_values(), 0.0f);
  for (int j = 0; j < m; ++j) {
    // Channel of agent j: the decided agent first, then the others in index order.
    const int channel = j == agent ? 0 : (j < agent ? j + 1 : j);
    const Agent& a = x.agents[j];
    node_out[a.node * c + channel] += 1.0f;
    global_out[channel] = static_cast<float>(a.tau) * tau_scale_;
    if (j == agent || !a.available()) continue;
    const Control& u = context[j];
    if (u.type == ControlType::kMove) node_out[u.target * c + m] += 1.0f;
    if (u.type == ControlType::kPickup) node_out[a.node * c + m] += 1.0f;
  }
  for (const Request& r : x.outstanding) node_out[r.pickup * c + m + 1] += 1.0f;
}

}  // namespace fleetplay
