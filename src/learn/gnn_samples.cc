#include "learn/gnn_samples.h"

#include "graph/street_graph.h"
#include "model/planning_model.h"

namespace fleetplay {

GnnSamples gnn_samples(const StreetGraph& g, const std::vector<LabelledState>& states, int agents) {
  const GnnFeatures features(g, agents);
  const FeatureShape& shape = features.shape();
  GnnSamples out;
  out.pickup.shape = out.move.shape = shape;
  Controls context;
  auto add = [&](SampleSet& set, const State& x, int l, int32_t label, int32_t state) {
    const size_t at = set.label.size();
    set.node.resize((at + 1) * shape.node_values());
    set.global.resize((at + 1) * shape.global());
    features.compute(x, l, context.data(), set.node.data() + at * shape.node_values(), set.global.data() + at * shape.global());
    set.label.push_back(label);
    set.state.push_back(state);
  };
  for (size_t si = 0; si < states.size(); ++si) {
    const LabelledState& s = states[si];
    const State& x = s.state;
    for (int l = 0; l < agents; ++l) {
      const Agent& a = x.agents[l];
      if (!a.available()) continue;
      context = s.chosen;
      for (int j = l + 1; j < agents; ++j) context[j] = s.base[j];
      const Control& u = s.chosen[l];
      const bool boards = u.type == ControlType::kPickup;
      if (PlanningModel::can_board(x, l, s.chosen.data())) add(out.pickup, x, l, boards ? 1 : 0, static_cast<int32_t>(si));
      if (boards) continue;
      add(out.move, x, l, u.type == ControlType::kMove ? u.target : a.node, static_cast<int32_t>(si));
      const size_t at = out.move.legal.size();
      out.move.legal.resize(at + shape.nodes, 0);
      out.move.legal[at + a.node] = 1;
      for (const int32_t* j = g.neighbours_begin(a.node); j != g.neighbours_end(a.node); ++j) out.move.legal[at + *j] = 1;
    }
  }
  return out;
}

}  // namespace fleetplay
