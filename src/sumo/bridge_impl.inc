// The bridge over SUMO's C++ API, compiled twice: once with API = libsumo (libsumo_bridge.cc)
// and once with API = libtraci (traci_bridge.cc). Both APIs share one header set and signature.
// Include after defining namespace API and BRIDGE_CLASS.
#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace fleetplay {
namespace {

template <class F>
auto guarded(const char* what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const libsumo::TraCIException& e) {
    throw SumoError(std::string(what) + ": " + e.what());
  } catch (const libsumo::FatalTraCIError& e) {
    throw SumoError(std::string(what) + ": the connection to SUMO was lost (" + e.what() + ")");
  } catch (const std::exception& e) {  // libtraci's socket errors (tcpip::SocketException)
    throw SumoError(std::string(what) + ": the connection to SUMO was lost (" + e.what() + ")");
  }
}

}  // namespace

class BRIDGE_CLASS : public SumoBridge {
 public:
  ~BRIDGE_CLASS() override {
    try {
      close();
    } catch (...) {
    }
  }
  std::string name() const override { return BRIDGE_NAME; }
  void start(const SumoLaunch& launch) override;
  void close() override {
    if (!running_) return;
    running_ = false;
    try {
      API::Simulation::close();
    } catch (...) {
    }
    after_close();
  }
  double time() override {
    return guarded("reading the simulation time", [] { return API::Simulation::getTime(); });
  }
  void step_to(double t) override {
    guarded("advancing the simulation", [t] { API::Simulation::step(t); });
  }
  void add_taxi(const std::string& id, const std::string& vtype, const std::string& edge, double stop_pos) override {
    guarded(("adding taxi " + id).c_str(), [&] {
      if (vehicle_class_.empty()) vehicle_class_ = API::VehicleType::getVehicleClass(vtype);
      const std::string route = "route_" + id + "_" + std::to_string(routes_added_++);
      API::Route::add(route, std::vector<std::string>{edge});
      const int lane = taxi_lane(edge);
      API::Vehicle::add(id, route, vtype, "now", lane >= 0 ? std::to_string(lane) : "first", "base", "0");
      if (!try_hold(id, edge, stop_pos) && !hold_ahead(id, edge))
        throw libsumo::TraCIException("no street near " + edge + " where a taxi can park");
    });
  }
  void add_request(const std::string& person, const std::string& from_edge, double pos,
                   const std::string& to_edge) override {
    guarded(("adding request " + person).c_str(), [&] {
      API::Person::add(person, from_edge, pos, libsumo::DEPARTFLAG_NOW);
      API::Person::appendDrivingStage(person, to_edge, "taxi");
    });
  }
  bool route_exists(const std::string& from_edge, const std::string& to_edge, const std::string& vtype) override {
    return guarded("finding a route", [&] {
      if (from_edge == to_edge) return true;
      return !API::Simulation::findRoute(from_edge, to_edge, vtype).edges.empty();
    });
  }
  double route_time(const std::string& from_edge, const std::string& to_edge, const std::string& vtype) override {
    return guarded("finding a route", [&] {
      const libsumo::TraCIStage r = API::Simulation::findRoute(from_edge, to_edge, vtype);
      return r.edges.empty() ? -1.0 : r.travelTime;
    });
  }
  std::vector<ReservationInfo> reservations() override {
    return guarded("reading taxi reservations", [] {
      std::vector<ReservationInfo> out;
      // Only new and retrieved ones: SUMO 1.15 can keep a running (assigned / on board)
      // reservation whose person it has deleted, and reading that one crashes it (seen on
      // the SF cut). Which requests are assigned the controller knows (it dispatched them);
      // which are on board, boarded() tells.
      for (const auto& r : API::Person::getTaxiReservations(1 | 2)) {
        ReservationInfo info;
        info.id = r.id;
        info.person = r.persons.empty() ? std::string() : r.persons[0];
        info.state = r.state;
        info.persons = r.persons;
        info.from_edge = r.fromEdge;
        info.to_edge = r.toEdge;
        info.depart_pos = r.departPos;
        info.reservation_s = r.reservationTime;
        out.push_back(info);
      }
      return out;
    });
  }
  void remove_person(const std::string& person) override {
    guarded(("removing person " + person).c_str(), [&] { API::Person::remove(person); });
  }
  int person_count() override {
    return guarded("counting persons", [] { return API::Person::getIDCount(); });
  }
  std::vector<std::string> taxi_fleet() override {
    return guarded("reading the taxi fleet", [] { return API::Vehicle::getTaxiFleet(-1); });
  }
  bool edge_end(const std::string& edge, double& x, double& y) override {
    try {
      const libsumo::TraCIPositionVector shape = API::Lane::getShape(edge + "_0");
      if (shape.value.empty()) return false;
      x = shape.value.back().x, y = shape.value.back().y;
      return true;
    } catch (const libsumo::TraCIException&) {
      return false;
    }
  }
  std::string vehicle_type(const std::string& vehicle) override {
    return guarded("reading a vehicle type", [&] { return API::Vehicle::getTypeID(vehicle); });
  }
  std::string vehicle_parameter(const std::string& vehicle, const std::string& key) override {
    return guarded("reading a vehicle parameter", [&] { return API::Vehicle::getParameter(vehicle, key); });
  }
  int expected_number() override {
    return guarded("reading the expected number of vehicles", [] { return API::Simulation::getMinExpectedNumber(); });
  }
  std::vector<std::string> boarded(const std::vector<std::string>& persons) override {
    return guarded("reading persons", [&] {
      const std::vector<std::string> present = API::Person::getIDList();
      const std::unordered_set<std::string> in_simulation(present.begin(), present.end());
      std::vector<std::string> out;
      for (const std::string& p : persons)
        if (!in_simulation.count(p) || !API::Person::getVehicle(p).empty()) out.push_back(p);
      return out;
    });
  }
  std::vector<std::string> missing(const std::vector<std::string>& vehicles) override {
    return guarded("reading vehicles", [&] {
      // SUMO knows a vehicle from its loading until it leaves (waiting to be inserted,
      // parked off the road and teleporting included), and then no more.
      std::vector<std::string> out;
      for (const std::string& v : vehicles) {
        try {
          API::Vehicle::getTypeID(v);
        } catch (const libsumo::TraCIException&) {
          out.push_back(v);
        }
      }
      return out;
    });
  }
  TaxiSnapshot taxi(const std::string& id) override {
    return guarded(("reading taxi " + id).c_str(), [&] {
      TaxiSnapshot s;
      s.stopped = (API::Vehicle::getStopState(id) & 1) != 0;
      s.taxi_state = std::atoi(API::Vehicle::getParameter(id, "device.taxi.state").c_str());
      const std::vector<std::string> route = API::Vehicle::getRoute(id);
      const int index = API::Vehicle::getRouteIndex(id);
      const std::string road = API::Vehicle::getRoadID(id);
      if (index >= 0 && index < static_cast<int>(route.size())) s.edge = route[index];
      if (!route.empty()) s.target_edge = route.back();
      const bool internal = !road.empty() && road[0] == ':';
      const double pos = API::Vehicle::getLanePosition(id);
      s.lane_position = (!internal && pos > -1e6) ? pos : 0;
      // Remaining length of the route from the current edge on.
      double remaining = 0;
      for (int k = std::max(index, 0); k < static_cast<int>(route.size()); ++k)
        remaining += API::Lane::getLength(route[k] + "_0");
      s.remaining_route_m = std::max(0.0, remaining - s.lane_position);
      const double odometer = API::Vehicle::getDistance(id);  // INVALID_DOUBLE_VALUE while parked
      s.odometer_m = odometer > -1e6 ? odometer : -1;
      s.occupied_m = std::atof(API::Vehicle::getParameter(id, "device.taxi.occupiedDistance").c_str());
      return s;
    });
  }
  bool dispatch(const std::string& taxi, const std::string& reservation) override {
    return guarded(("dispatching " + taxi).c_str(), [&] {
      if (!on_the_road(taxi)) return false;
      learn_vehicle_class(taxi);
      release_hold(taxi);
      try {
        API::Vehicle::dispatchTaxi(taxi, {reservation});
        return true;
      } catch (const libsumo::TraCIException&) {
        // SUMO refused (e.g. no route to the person): park the taxi again where it is.
        const std::string road = API::Vehicle::getRoadID(taxi);
        if (!road.empty() && road[0] != ':' && !try_hold(taxi, road, API::Lane::getLength(road + "_0") - 1.0))
          hold_ahead(taxi, road);
        return false;
      }
    });
  }
  bool move_and_hold(const std::string& taxi, const std::string& edge, double stop_pos,
                     const std::vector<std::string>& same_junction) override {
    return guarded(("moving " + taxi + " to " + edge).c_str(), [&] {
      if (!on_the_road(taxi)) return false;
      learn_vehicle_class(taxi);
      release_hold(taxi);
      bool routed = false;
      try {
        routed = routed_to(taxi, edge);
        if (routed && try_hold(taxi, edge, stop_pos)) return true;
        // SUMO cannot drive there from where the taxi is (a forbidden turn): another street
        // into the same junction, by whatever way SUMO can drive.
        if (!routed)
          for (const std::string& other : same_junction)
            if (other != edge && routed_to(taxi, other) &&
                try_hold(taxi, other, API::Lane::getLength(other + "_0") - 1.0))
              return false;
      } catch (const libsumo::TraCIException&) {
        // No route to it from where the taxi is: hold it ahead instead.
      }
      // Too close to brake there, a street too short or without a lane for taxis, or the
      // target is behind: hold the taxi at the nearest place ahead where it can stop, so
      // that it never leaves the simulation. Without any route there, not where it stands
      // (it would be asked the same again): on a street after it.
      const std::vector<std::string> route = API::Vehicle::getRoute(taxi);
      const std::string last = route.empty() ? edge : route.back();
      if (routed && try_hold(taxi, last, API::Lane::getLength(last + "_0") - 1.0)) return false;
      if (hold_ahead(taxi, last)) return false;
      // Nowhere within reach: SUMO's idle algorithm ("stop") parks it at its route's end.
      return false;
    });
  }
  std::vector<std::string> teleporting() override {
    return guarded("reading teleports", [] { return API::Simulation::getStartingTeleportIDList(); });
  }
  std::vector<std::string> route_ahead(const std::string& vehicle) override {
    return guarded("reading a route", [&] {
      std::vector<std::string> route = API::Vehicle::getRoute(vehicle);
      const int at = API::Vehicle::getRouteIndex(vehicle);  // negative before it departs
      if (at > 0) route.erase(route.begin(), route.begin() + std::min<size_t>(at, route.size()));
      return route;
    });
  }
  double edge_travel_time(const std::string& edge) override {
    return guarded("reading an edge travel time", [&] { return API::Edge::getTraveltime(edge); });
  }
  void set_colour(const std::string& vehicle, int r, int g, int b) override {
    guarded("colouring a vehicle", [&] { API::Vehicle::setColor(vehicle, libsumo::TraCIColor(r, g, b, 255)); });
  }
  void screenshot(const std::string& path) override {
    guarded("taking a screenshot", [&] { API::GUI::screenshot("View #0", path); });
  }
  std::string vtype_parameter(const std::string& vtype, const std::string& key) override {
    return guarded("reading a vehicle type parameter", [&] { return API::VehicleType::getParameter(vtype, key); });
  }
  void set_vtype_parameter(const std::string& vtype, const std::string& key, const std::string& value) override {
    guarded("setting a vehicle type parameter", [&] { API::VehicleType::setParameter(vtype, key, value); });
  }

 private:
  // The taxis' vehicle class (which lanes they may park on): from the type fleetplay adds
  // them with, or from a taxi of the scenario's own fleet.
  void learn_vehicle_class(const std::string& taxi) {
    if (vehicle_class_.empty()) vehicle_class_ = API::Vehicle::getVehicleClass(taxi);
  }
  // Whether SUMO has the taxi on a lane (or parked off one). A taxi it has not inserted yet
  // (put back on a street still full) or is teleporting is on none, and SUMO 1.15 aborts
  // (an assertion in MSVehicle::updateBestLanes) when dispatchTaxi or a new route reaches
  // it: such a taxi is left as it is until SUMO has it on the road again.
  static bool on_the_road(const std::string& taxi) {
    return !API::Vehicle::getLaneID(taxi).empty() || (API::Vehicle::getStopState(taxi) & 1) != 0;
  }
  // Lets a held taxi go: resumes it where it is parked, or drops the parking stop it is
  // still driving to, so that it passes the junction without braking.
  static void release_hold(const std::string& taxi) {
    if (API::Vehicle::getStopState(taxi) & 1) API::Vehicle::resume(taxi);
    else if (!API::Vehicle::getStops(taxi, 1).empty()) API::Vehicle::replaceStop(taxi, 0, "");
  }
  // Routes `taxi` to `edge`; false when SUMO finds no way there (it keeps its route then).
  static bool routed_to(const std::string& taxi, const std::string& edge) {
    API::Vehicle::changeTarget(taxi, edge);
    const std::vector<std::string> route = API::Vehicle::getRoute(taxi);
    return !route.empty() && route.back() == edge;
  }
  // Parks `taxi` at `pos` on `edge` (clamped to the street) on the rightmost lane it may use.
  bool try_hold(const std::string& taxi, const std::string& edge, double pos) {
    const int lane = taxi_lane(edge);
    if (lane < 0) return false;
    try {
      const double length = API::Lane::getLength(edge + "_" + std::to_string(lane));
      API::Vehicle::setStop(taxi, edge, std::min(length, std::max(std::min(1.0, length), pos)), lane, 1e9,
                            libsumo::STOP_PARKING);
      return true;
    } catch (const libsumo::TraCIException&) {
      return false;
    }
  }
  // Breadth-first over the streets after `edge` (a few junctions deep) for one where the
  // taxi can be routed to and parked at the end.
  bool hold_ahead(const std::string& taxi, const std::string& edge) {
    std::vector<std::string> queue = {edge};
    std::unordered_set<std::string> seen = {edge};
    for (size_t i = 0; i < queue.size() && i < 64; ++i) {
      const int lane = taxi_lane(queue[i]);
      for (int l = 0; lane >= 0 && l < API::Edge::getLaneNumber(queue[i]); ++l)
        for (const auto& link : API::Lane::getLinks(queue[i] + "_" + std::to_string(l))) {
          const std::string next = API::Lane::getEdgeID(link.approachedLane);
          if (next.empty() || next[0] == ':' || !seen.insert(next).second) continue;
          queue.push_back(next);
          try {
            API::Vehicle::changeTarget(taxi, next);
          } catch (const libsumo::TraCIException&) {
            continue;
          }
          if (try_hold(taxi, next, API::Lane::getLength(next + "_0") - 1.0)) return true;
        }
    }
    return false;
  }
  // The rightmost lane of `edge` that the taxis' vehicle class may use, -1 if none (a lane 0
  // can be a bus lane or a sidewalk).
  int taxi_lane(const std::string& edge) {
    const auto it = lane_of_.find(edge);
    if (it != lane_of_.end()) return it->second;
    int lane = -1;
    for (int l = 0; lane < 0 && l < API::Edge::getLaneNumber(edge); ++l) {
      const std::string id = edge + "_" + std::to_string(l);
      const std::vector<std::string> allowed = API::Lane::getAllowed(id);  // empty: every class
      const std::vector<std::string> disallowed = API::Lane::getDisallowed(id);
      const bool permitted = (allowed.empty() || std::find(allowed.begin(), allowed.end(), vehicle_class_) != allowed.end()) &&
                             std::find(disallowed.begin(), disallowed.end(), vehicle_class_) == disallowed.end();
      if (permitted) lane = l;
    }
    return lane_of_[edge] = lane;
  }
  std::string vehicle_class_;
  std::unordered_map<std::string, int> lane_of_;
  int routes_added_ = 0;
  void after_close();
  bool running_ = false;
  int server_pid_ = -1;  // TraCI: the sumo process we started
  bool wait_for_window_ = false;  // TraCI: a sumo-gui that stays open at the end
};

}  // namespace fleetplay
