#pragma once
// The taxis of a co-simulation as the planning state sees them, for every SUMO world: each
// SUMO taxi an agent, at the junction its route ends at, free or busy with the time left;
// the controls carried out through the bridge (a pickup dispatches SUMO's reservation, a move
// drives to the neighbouring junction and parks there). Which taxis there are is the
// world's: a fleet fleetplay placed, or the scenario's own.
#include <string>
#include <unordered_map>
#include <vector>

#include "model/planning_model.h"
#include "run/sumo_fleet_meter.h"
#include "run/sumo_request.h"

namespace fleetplay {

class SumoBridge;
struct TaxiSnapshot;

struct SumoTaxiCounts {
  int unhonoured = 0;  // controls SUMO could not carry out as given
  int detoured = 0;    // moves SUMO drove by a longer way than the street asked for
  int illegal = 0;     // controls the planning model does not allow
  int drift = 0;       // taxi-epochs where SUMO's taxi and the planning state disagreed
};

class SumoTaxis {
 public:
  // A new simulation on `graph`: its parking streets, the streets into each junction, the hub
  // SUMO's reachability is judged from; no taxi yet. `vtype` routes the reachability checks.
  void begin(SumoBridge& sumo, const StreetGraph& graph, const std::string& vtype);
  // Taxi `id` joins as the last agent, last seen at `node`. `own_route`: it drives a route of
  // its scenario's (to its first stop, say) until fleetplay first sends it somewhere; a taxi
  // fleetplay placed is parked where it was put.
  void add(const std::string& id, int node, bool own_route = false);
  // Agent l leaves (its shift ended, it left the simulation); the later agents move up.
  void remove(size_t l);
  size_t size() const { return ids_.size(); }
  const std::vector<std::string>& ids() const { return ids_; }
  int last_node(size_t l) const { return track_[l].last_node; }
  // A taxi SUMO removed and the world put back at `node`: it carries nobody any more.
  void put_back(size_t l, int node);

  // The street taxis park on at `node`, and every street into it (that one first).
  int parking_edge(int node) const { return in_edge_[node]; }
  const std::vector<int>& parking_edges() const { return in_edge_; }
  // Whether SUMO can drive from the hub to `edge` and back (cached per simulation).
  bool can_reach(const std::string& edge);
  // `node`, or where its parking street is one the fleet cannot reach and leave, the nearest
  // junction whose parking street is.
  int junction_to_hold_at(const StreetGraph& graph, int node);

  // (a) Each taxi's agent from SUMO at `now_s`: its junction, the street it arrives by, and
  // tau (to its dropoff and the stop there) or transit (to its move target). `show`: colour
  // them for sumo-gui by state.
  void read(const StreetGraph& graph, double epoch_s, double dropoff_s, double now_s, const SumoRequests& requests,
            bool show, std::vector<Agent>& agents);
  // (c) Carries out the controls of the agents available in `state`: a boarded request
  // leaves state.outstanding, so later agents cannot board it too.
  void apply(const PlanningModel& model, State& state, const Controls& controls, SumoRequests& requests,
             double now_s, bool verbose);

  const SumoTaxiCounts& counts() const { return counts_; }
  // Where read() reports every taxi it looks at (the fleet measures), if anywhere.
  void set_meter(SumoFleetMeter* meter) { meter_ = meter; }

 private:
  bool detoured(const StreetGraph& graph, const Agent& a, const std::vector<std::string>& before,
                const std::vector<std::string>& after) const;
  void show_state(size_t l, const TaxiSnapshot& s);

  SumoBridge* sumo_ = nullptr;
  std::string vtype_;
  std::vector<int> in_edge_;                            // per node the street taxis park on
  std::vector<std::vector<std::string>> streets_into_;  // per node its streets in, parking street first
  std::unordered_map<std::string, int> edge_index_;
  double mean_speed_ = 0;
  std::string hub_edge_;
  std::unordered_map<std::string, bool> reachable_;
  // What fleetplay remembers of a taxi between epochs.
  struct Track {
    int last_node = 0;
    int carrying = -1;               // the request dispatched to it, -1
    double dropping_since_s = -1;    // when it was first seen stopped at its dropoff, -1
    int shown_colour = -1;           // what sumo-gui draws (-1: not set yet)
    bool own_route = false;          // still on its scenario's route: fleetplay has not sent it yet
  };
  std::vector<std::string> ids_;  // per agent, in the agents' order
  std::vector<Track> track_;      // per agent, beside ids_
  SumoTaxiCounts counts_;
  SumoFleetMeter* meter_ = nullptr;
};

}  // namespace fleetplay
