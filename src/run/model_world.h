#pragma once
// World "model": the paper's DP is the world (Sec. II-D). Waits are counted in epochs by the
// stage cost, exactly.
#include "run/world.h"
#include "run/world_registry.h"

namespace fleetplay {

class ModelWorld : public World {
 public:
  explicit ModelWorld(const Scenario& scenario)
      : scenario_(&scenario), truth_(*scenario.graph, scenario.model->dropoff_epochs(), abandonment(scenario)) {}
  std::string name() const override { return "model"; }
  const PlanningModel& planning_model() const override { return *scenario_->model; }
  void reset(const EpisodeDraw& draw, uint64_t seed) override;
  const State& observe() override { return state_; }
  void apply(const Controls& controls) override;
  const std::vector<Request>& advance() override;
  EpisodeResult finish() override;
  // The exact total wait in epochs, sum_k |r_k|, of the episode so far.
  int64_t total_wait_epochs() const { return total_wait_epochs_; }

 private:
  const Scenario* scenario_;
  // The world's own DP: the planning model's, and the maximum wait even where the planning
  // model is not told it (demand.plan_max_wait = false).
  PlanningModel truth_;
  const EpisodeDraw* draw_ = nullptr;
  State state_;
  Controls controls_;
  std::vector<PickupEvent> pickups_;
  std::vector<Request> abandoned_;
  std::vector<Request> entered_;
  std::vector<int> waits_;  // epochs, per request picked up
  std::vector<int> waits_left_;  // epochs, per request that left
  std::vector<RequestRecord> log_;
  int requests_ = 0, illegal_ = 0, left_ = 0;
  FleetMeasures fleet_;
  int64_t total_wait_epochs_ = 0;
};

// World "model", the paper's tables' world: thread-safe, no simulator, the scenario as it is.
WorldInfo model_world_info();
void register_model_world(WorldRegistry& registry);

}  // namespace fleetplay
