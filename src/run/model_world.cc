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
  log_.clear();
  requests_ = 0;
  illegal_ = 0;
  total_wait_epochs_ = 0;
}

void ModelWorld::apply(const Controls& controls) {
  controls_ = controls;
  controls_.resize(state_.agents.size());
  illegal_ += scenario_->model->illegal_controls(state_, controls_);
}

const std::vector<Request>& ModelWorld::advance() {
  const std::vector<Request>& arrivals = draw_->arrivals[state_.time];
  pickups_.clear();
  const int32_t first_id = state_.next_request_id;
  total_wait_epochs_ += scenario_->model->step(state_, controls_, arrivals, &pickups_);
  controls_.assign(controls_.size(), Control::stay());
  requests_ += static_cast<int>(arrivals.size());
  const double epoch_s = scenario_->epoch_s;
  for (const auto& p : pickups_) {
    const int wait = state_.time - 1 - p.request.arrival;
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
  r.illegal_controls = illegal_;
  std::vector<int> waits = waits_;
  for (const auto& q : state_.outstanding) waits.push_back(state_.time - q.arrival);
  const double minutes = scenario_->epoch_s / 60.0;
  r.total_wait_min = total_wait_epochs_ * minutes;
  for (int w : waits) r.waits_min.push_back(w * minutes);
  r.request_log = log_;
  for (RequestRecord& rec : r.request_log)
    if (rec.boarded_s < 0) rec.wait_min = (state_.time * scenario_->epoch_s - rec.arrival_s) / 60.0;
  return r;
}

}  // namespace fleetplay
