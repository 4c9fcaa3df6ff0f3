#include "learn/city_samples.h"

#include "graph/street_graph.h"
#include "model/planning_model.h"

namespace fleetplay {

void append_city_samples(const StreetGraph& g, const DemandModel& demand, double epoch_s, int hops,
                         const std::vector<LabelledState>& states, int32_t first_state, std::vector<CitySample>& out) {
  CityFeatures features(g, demand, epoch_s, hops);
  Controls context;
  for (size_t si = 0; si < states.size(); ++si) {
    const LabelledState& s = states[si];
    const State& x = s.state;
    const int m = static_cast<int>(x.agents.size());
    for (int l = 0; l < m; ++l) {
      if (!x.agents[l].available()) continue;
      context = s.chosen;
      for (int j = l + 1; j < m; ++j) context[j] = s.base[j];
      CitySample sample;
      sample.state = first_state + static_cast<int32_t>(si);
      features.compute(x, l, context.data(), sample.input);
      const Control& u = s.chosen[l];
      const bool boards = u.type == ControlType::kPickup;
      if (sample.input.can_board) sample.pickup_label = boards ? 1 : 0;
      if (!boards) {
        const int32_t target = u.type == ControlType::kMove ? u.target : x.agents[l].node;
        for (int c = 0; c < sample.input.candidates(); ++c)
          if (sample.input.junction[sample.input.candidate[c]] == target) sample.move_label = c;
      }
      if (sample.pickup_label >= 0 || sample.move_label >= 0) out.push_back(std::move(sample));
    }
  }
}

}  // namespace fleetplay
