#include "run/demand_schedule.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "model/arrivals.h"
#include "util/input_error.h"

namespace fleetplay {

const DemandModel& DemandSchedule::at(double minute) const {
  const Piece* piece = &pieces.front();
  for (const Piece& p : pieces)
    if (p.start_min <= minute + 1e-9) piece = &p;
  return *piece->demand;
}

DemandSchedule parse_demand_schedule(const std::string& text, const Scenario& scenario) {
  DemandSchedule s;
  if (text.find(':') == std::string::npos) {
    s.label = text;
    s.pieces.push_back({0, &scenario.demand(text)});
    return s;
  }
  std::string spaced = text;
  for (char& c : spaced)
    if (c == ',') c = ' ';
  std::istringstream in(spaced);
  for (std::string piece; in >> piece;) {
    const size_t colon = piece.find(':');
    const std::string where = "demand schedule '" + text + "', piece '" + piece + "': ";
    if (colon == std::string::npos) throw InputError(where + "expected MINUTE:LEVEL");
    const std::string minute = piece.substr(0, colon), level = piece.substr(colon + 1);
    char* end = nullptr;
    const double start = std::strtod(minute.c_str(), &end);
    if (minute.empty() || *end != '\0' || !std::isfinite(start) || start < 0)
      throw InputError(where + "expected a minute >= 0 before ':'");
    if (s.pieces.empty() && start != 0) throw InputError(where + "the first piece must start at minute 0");
    if (!s.pieces.empty() && start <= s.pieces.back().start_min)
      throw InputError(where + "pieces must start at increasing minutes");
    try {
      s.pieces.push_back({start, &scenario.demand(level)});
    } catch (const InputError& e) {
      throw InputError(where + e.what());
    }
    s.label += (s.label.empty() ? "" : " ") + piece;
  }
  if (s.pieces.empty()) throw InputError("demand schedule '" + text + "': no pieces (expected MINUTE:LEVEL,...)");
  return s;
}

EpisodeDraw draw_episode(const Scenario& scenario, const DemandSchedule& schedule, uint64_t seed) {
  Rng world(mix_seed(seed, 0x776f726c64ull));  // "world"
  EpisodeDraw draw;
  const int n = scenario.graph->num_nodes();
  for (int l = 0; l < scenario.taxis; ++l) draw.taxi_nodes.push_back(static_cast<int32_t>(world.below(n)));
  draw.arrivals.resize(scenario.horizon);
  int32_t next_id = 0;
  for (int k = 0; k < scenario.horizon; ++k) {
    sample_arrivals(schedule.at(k * scenario.epoch_s / 60.0), world, draw.arrivals[k]);
    for (auto& r : draw.arrivals[k]) {
      r.id = next_id++;
      r.arrival = k;
    }
  }
  return draw;
}

}  // namespace fleetplay
