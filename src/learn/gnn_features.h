#pragma once
// The GNN input F(x_k, l) of Sec. III-B: the state x_k and the other agents' controls at the
// moment agent l is decided, (u~^1..u~^(l-1) chosen, mu^(l+1)..mu^m base), as
//   node features, n x (m+2), node-major:
//     channels 0..m-1  presence of the agents at the node (an agent on an edge is present at
//                      the node it is heading to). The agent being decided is channel 0, the
//                      others follow in their index order (l's own index is skipped): so one
//                      network serves every agent, and agent l is identifiable;
//     channel m        how many other agents' controls move to this node or board here;
//     channel m+1      the number of outstanding requests waiting here;
//   global features, m: the agents' remaining passenger-trip times tau (same order as the
//                      presence channels), divided by the graph's largest travel time.
// Only free agents (Agent::available) are decided; busy ones' controls are ignored.
// compute() writes into caller buffers and allocates nothing.
#include <cstdint>

#include "graph/street_graph.h"
#include "model/state.h"

namespace fleetplay {

// Version of the feature layout above; model and data files carry it.
constexpr int kFeatureLayoutVersion = 1;

struct FeatureShape {
  int nodes = 0;   // n
  int agents = 0;  // m
  int node_channels() const { return agents + 2; }
  int global() const { return agents; }
  int node_values() const { return nodes * node_channels(); }
};

class GnnFeatures {
 public:
  GnnFeatures(const StreetGraph& graph, int agents);
  const FeatureShape& shape() const { return shape_; }
  // context[j] for j != agent: the other agents' controls (context[agent] is not read).
  // node_out: shape().node_values() floats; global_out: shape().global() floats.
  void compute(const State& x, int agent, const Control* context, float* node_out, float* global_out) const;

 private:
  FeatureShape shape_;
  float tau_scale_;
};

}  // namespace fleetplay
