#include "run/model_world.h"

#include <algorithm>

#include "util/input_error.h"

namespace fleetplay {

WorldInfo model_world_info() {
  WorldInfo w;
  w.name = "model";
  w.summary = "the paper's DP is the world (Sec. II-D): waits counted in epochs, exactly; the paper's tables";
  w.make = [](const Scenario& scenario, const ScenarioConfig&, const WorldSettings&) -> std::unique_ptr<World> {
    return std::make_unique<ModelWorld>(scenario);
  };
  return w;
}

void register_model_world(WorldRegistry& registry) { registry.add(model_world_info()); }

void ModelWorld::reset(const EpisodeDraw& draw, uint64_t /*seed*/) {
  draw_ = &draw;
  state_ = initial_state(draw.taxi_nodes);
  controls_.assign(draw.taxi_nodes.size(), Control::stay());
  waits_.clear();
  waits_left_.clear();
  log_.clear();
  requests_ = 0;
  illegal_ = 0;
  left_ = 0;
  fleet_ = FleetMeasures();
  total_wait_epochs_ = 0;
}

void ModelWorld::apply(const Controls& controls) {
  controls_ = controls;
  controls_.resize(state_.agents.size());
  illegal_ += scenario_->model->illegal_controls(state_, controls_);
}

namespace {

// Metres along the graph's shortest path from a to b.
double path_m(const StreetGraph& g, int a, int b) {
  double m = 0;
  for (int v = a, guard = 0; v != b && guard < g.num_nodes(); ++guard) {
    const int next = g.next_hop(v, b);
    const int e = g.edge_between(v, next);
    if (e < 0) break;
    m += g.edge(e).length_m;
    v = next;
  }
  return m;
}

}  // namespace

const std::vector<Request>& ModelWorld::advance() {
  const std::vector<Request>& arrivals = draw_->arrivals[state_.time];
  // The fleet this epoch: each taxi idle, driving empty (its move, or one under way) or
  // occupied (boarding, or its trip until the dropoff's end); a move's street and a trip's
  // shortest path in metres.
  const StreetGraph& g = scenario_->model->graph();
  for (size_t l = 0; l < state_.agents.size(); ++l) {
    const Agent& a = state_.agents[l];
    const Control& c = controls_[l];
    if (a.tau > 0 || (a.available() && (c.type == ControlType::kPickup || c.type == ControlType::kDispatch))) {
      // A dispatched taxi's drive to its request counts as occupied time (its busy epochs
      // are one count), its kilometres as empty ones.
      fleet_.occupied_epochs += 1;
      if (a.available() && c.type == ControlType::kDispatch) {
        const int i = PlanningModel::request_index(state_, c.target);
        if (i >= 0) fleet_.empty_km += path_m(g, a.node, state_.outstanding[i].pickup) / 1000.0;
      }
    } else if (a.transit > 0 || (a.available() && c.type == ControlType::kMove)) {
      fleet_.empty_epochs += 1;
      const int e = a.available() ? g.edge_between(a.node, c.target) : -1;
      if (e >= 0) fleet_.empty_km += g.edge(e).length_m / 1000.0;
    } else {
      fleet_.idle_epochs += 1;
    }
  }
  pickups_.clear();
  abandoned_.clear();
  const int32_t first_id = state_.next_request_id;
  // The stage cost is the waits, and what leaving costs the plan: the measure counts the waits.
  total_wait_epochs_ += truth_.step(state_, controls_, arrivals, &pickups_, &abandoned_) -
                        static_cast<int>(abandoned_.size()) * truth_.abandonment().cost;
  for (const Request& q : abandoned_) {
    const int wait = truth_.abandonment().max_wait;
    waits_left_.push_back(wait);
    RequestRecord& rec = log_[q.id];
    rec.abandoned = true;
    rec.wait_min = wait * scenario_->epoch_s / 60.0;
    ++left_;
  }
  controls_.assign(controls_.size(), Control::stay());
  requests_ += static_cast<int>(arrivals.size());
  const double epoch_s = scenario_->epoch_s;
  for (const auto& p : pickups_) {
    fleet_.occupied_km += path_m(g, p.request.pickup, p.request.dropoff) / 1000.0;
    const int wait = state_.time - 1 + p.delay - p.request.arrival;
    waits_.push_back(wait);
    RequestRecord& rec = log_[p.request.id];
    rec.boarded_s = (p.request.arrival + wait) * epoch_s;
    rec.wait_min = wait * epoch_s / 60.0;
    rec.taxi = "taxi" + std::to_string(p.agent);
  }
  // The entered requests as the step numbered them: the last ones of the outstanding list.
  entered_.assign(arrivals.begin(), arrivals.end());
  for (size_t i = 0; i < entered_.size(); ++i) {
    entered_[i].id = first_id + static_cast<int32_t>(i);
    entered_[i].arrival = state_.time - 1;
    RequestRecord rec;
    rec.id = entered_[i].id;
    rec.arrival_s = entered_[i].arrival * scenario_->epoch_s;
    rec.pickup = entered_[i].pickup;
    rec.dropoff = entered_[i].dropoff;
    log_.push_back(rec);
  }
  return entered_;
}

EpisodeResult ModelWorld::finish() {
  EpisodeResult r;
  r.requests = requests_;
  r.served = static_cast<int>(waits_.size());
  r.abandoned = left_;
  r.illegal_controls = illegal_;
  std::vector<int> waits = waits_;
  waits.insert(waits.end(), waits_left_.begin(), waits_left_.end());
  for (const auto& q : state_.outstanding) waits.push_back(state_.time - q.arrival);
  const double minutes = scenario_->epoch_s / 60.0;
  r.total_wait_min = total_wait_epochs_ * minutes;
  for (int w : waits) r.waits_min.push_back(w * minutes);
  r.fleet = fleet_;
  r.fleet.pickup_km = -1;  // the planning model has no drive to a pickup of its own
  r.fleet.finish_shares();
  r.request_log = log_;
  for (RequestRecord& rec : r.request_log)
    if (rec.boarded_s < 0 && !rec.abandoned) rec.wait_min = (state_.time * scenario_->epoch_s - rec.arrival_s) / 60.0;
  return r;
}

}  // namespace fleetplay
