// The bridge over SUMO's C++ API, compiled twice: once with API = libsumo (libsumo_bridge.cc)
// and once with API = libtraci (traci_bridge.cc). Both APIs share one header set and signature.
// Include after defining namespace API and BRIDGE_CLASS.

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
      const std::string route = "route_" + id;
      API::Route::add(route, std::vector<std::string>{edge});
      API::Vehicle::add(id, route, vtype, "now", "first", "base", "0");
      API::Vehicle::setStop(id, edge, stop_pos, 0, 1e9, libsumo::STOP_PARKING);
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
  std::vector<ReservationInfo> reservations() override {
    return guarded("reading taxi reservations", [] {
      std::vector<ReservationInfo> out;
      for (const auto& r : API::Person::getTaxiReservations(0))
        out.push_back({r.id, r.persons.empty() ? std::string() : r.persons[0], r.state});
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
      return s;
    });
  }
  void dispatch(const std::string& taxi, const std::string& reservation) override {
    guarded(("dispatching " + taxi).c_str(), [&] {
      release_hold(taxi);
      API::Vehicle::dispatchTaxi(taxi, {reservation});
    });
  }
  void move_and_hold(const std::string& taxi, const std::string& edge, double stop_pos) override {
    guarded(("moving " + taxi + " to " + edge).c_str(), [&] {
      release_hold(taxi);
      API::Vehicle::changeTarget(taxi, edge);
      if (try_hold(taxi, edge, stop_pos)) return;
      // Already too close to brake there, or the target is not ahead any more (a U-turn
      // the taxi has passed): hold it at the end of whatever route SUMO found, or of the
      // edge after that, so that it never leaves the simulation.
      const std::vector<std::string> route = API::Vehicle::getRoute(taxi);
      const std::string last = route.empty() ? edge : route.back();
      if (try_hold(taxi, last, API::Lane::getLength(last + "_0") - 1.0)) return;
      for (const auto& link : API::Lane::getLinks(last + "_0")) {
        const std::string next = API::Lane::getEdgeID(link.approachedLane);
        API::Vehicle::changeTarget(taxi, next);
        if (try_hold(taxi, next, API::Lane::getLength(next + "_0") - 1.0)) return;
      }
      throw libsumo::TraCIException("no place ahead to park the taxi");
    });
  }
  std::vector<std::string> teleporting() override {
    return guarded("reading teleports", [] { return API::Simulation::getStartingTeleportIDList(); });
  }
  double edge_travel_time(const std::string& edge) override {
    return guarded("reading an edge travel time", [&] { return API::Edge::getTraveltime(edge); });
  }
  std::string vtype_parameter(const std::string& vtype, const std::string& key) override {
    return guarded("reading a vehicle type parameter", [&] { return API::VehicleType::getParameter(vtype, key); });
  }

 private:
  // Lets a held taxi go: resumes it where it is parked, or drops the parking stop it is
  // still driving to, so that it passes the junction without braking.
  static void release_hold(const std::string& taxi) {
    if (API::Vehicle::getStopState(taxi) & 1) API::Vehicle::resume(taxi);
    else if (!API::Vehicle::getStops(taxi, 1).empty()) API::Vehicle::replaceStop(taxi, 0, "");
  }
  static bool try_hold(const std::string& taxi, const std::string& edge, double pos) {
    try {
      API::Vehicle::setStop(taxi, edge, std::max(1.0, pos), 0, 1e9, libsumo::STOP_PARKING);
      return true;
    } catch (const libsumo::TraCIException&) {
      return false;
    }
  }
  void after_close();
  bool running_ = false;
  int server_pid_ = -1;  // TraCI: the sumo process we started
};

}  // namespace fleetplay
