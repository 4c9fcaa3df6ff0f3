#pragma once
// World "sumo-scenario": a SUMO user's own scenario as it is, fleetplay its taxi dispatcher.
//  - The taxis are SUMO's taxi fleet (getTaxiFleet): a taxi becomes an agent when it departs
//    and stops being one when its shift ends (device.taxi.end) or it leaves the simulation.
//  - The requests are SUMO's reservations, whenever the scenario's persons ask (rides with
//    lines="taxi", personTrips with modes="taxi", person flows; a group is one request);
//    fleetplay injects nothing. A reservation SUMO cannot take a taxi to (its edge outside
//    what the fleet can reach and leave) is counted as rejected and left alone.
//  - Every epoch (the [sumo] epoch, 8 s) the fleet and the new reservations are read, the
//    policy decides on the planning model, the controls are carried out (SumoTaxis) and SUMO
//    runs to the next decision.
//  - The episode ends at the configuration's end, or once SUMO expects nothing more and every
//    taxi person of its route files has departed.
//  - The measure is SUMO's own: each taxi person's ride@waitingTime in SUMO's tripinfo (with
//    --connect and no tripinfo to read, the waits as polled every epoch).
//  - The demand the lookahead plans with is learnt from the reservations seen so far, or a
//    demand file's model of the hour (planning_demand()).
// With one of SUMO's own dispatchers (sumo:greedyClosest, ...) the world runs it at the same
// epoch and shows the controller no taxi.
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "demand/online_demand.h"
#include "run/sumo_request.h"
#include "run/sumo_session.h"
#include "run/sumo_taxis.h"
#include "run/sumo_world.h"
#include "run/world.h"
#include "sumo_files/taxi_rides.h"

namespace fleetplay {

struct SumoScenarioOptions {
  SumoWorldOptions sumo;           // bridge, gui, connect, outputs, dispatcher, street times
  bool seed_simulator = false;     // give SUMO the episode's seed (else the scenario's own)
  std::string tripinfo;            // with connect: where that SUMO writes its tripinfo ("" unknown)
};

class SumoScenarioWorld : public World {
 public:
  // Throws InputError when the configuration or its files are missing.
  SumoScenarioWorld(const Scenario& scenario, const SumoScenarioOptions& options);
  ~SumoScenarioWorld() override;
  std::string name() const override { return "sumo-scenario"; }
  const PlanningModel& planning_model() const override { return *model_; }
  const DemandModel* planning_demand() const override { return &demand_; }
  void reset(const EpisodeDraw& draw, uint64_t seed) override;
  const State& observe() override;
  void apply(const Controls& controls) override;
  const std::vector<Request>& advance() override;
  bool finished() const override { return finished_; }
  EpisodeResult finish() override;

 private:
  const StreetGraph& graph() const { return planning_model().graph(); }
  bool delegated() const { return options_.sumo.dispatcher != "traci"; }
  double now_s() const { return begin_s_ + k_ * scenario_->epoch_s; }
  void sync_fleet();          // taxis joining and leaving
  void poll_reservations();   // new ones become requests (entered_), others update their state
  void update_demand();       // the planning demand after an epoch
  int node_of_edge(const std::string& edge);                // the junction a street leads to
  int pickup_node(const std::string& edge, double pos);     // where a taxi meets a person at pos
  int ride_delta_epochs(const ReservationInfo& r, int pickup, int dropoff) const;  // PlanningModel::ride_delta

  const Scenario* scenario_;
  SumoScenarioOptions options_;
  TaxiScenarioFiles files_;
  double begin_s_ = 0, last_depart_s_ = 0;
  std::unique_ptr<StreetGraph> live_graph_;
  std::unique_ptr<PlanningModel> model_;
  SumoSession session_;
  SumoTaxis taxis_;
  SumoFleetMeter meter_;
  SumoRequests requests_;
  std::unordered_map<std::string, size_t> by_reservation_;
  std::unordered_map<std::string, int> edge_index_, node_of_edge_;
  std::vector<std::string> fleet_seen_;  // every taxi that was ever in the fleet
  OnlineDemand online_;
  DemandModel demand_;                   // what planning_demand() shows
  int k_ = 0, teleports_ = 0, shift_ends_ = 0;
  double next_refresh_s_ = 0;
  bool finished_ = false;
  State state_;
  std::vector<Request> entered_;
};

// World "sumo-scenario", with SUMO's own dispatch algorithms as "sumo:greedyClosest", ...
void register_sumo_scenario_world(WorldRegistry& registry);

}  // namespace fleetplay
