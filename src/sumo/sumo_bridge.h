#pragma once
// The SUMO side of the co-simulation, behind an interface without SUMO headers: the
// controller (src/run/) talks to SUMO only through this. Two implementations over Debian's
// SUMO 1.15: libsumo (in-process, the default; one simulation per process) and TraCI
// (libtraci; a separate sumo / sumo-gui started on a free loopback port, or an existing
// server at host:port).
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fleetplay {

// SUMO refused to start or failed while running; the message says why.
class SumoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SumoLaunch {
  std::vector<std::string> args;  // sumo's options (no program name)
  bool gui = false;               // sumo-gui instead of sumo (TraCI only)
  int gui_delay_ms = 50;          // sumo-gui: milliseconds per simulation step
  std::string gui_settings;       // sumo-gui: a view settings file ("" = SUMO's default view)
  bool gui_quit = false;          // sumo-gui: close at the end; else wait until the user closes it
  std::string connect;            // "host:port" of a running SUMO (TraCI only): args unused
  int order = 0;                  // with connect to a SUMO of several clients (--num-clients): this one's place
};

struct TaxiSnapshot {
  std::string edge;          // the normal edge it is on or about to enter ("" if unknown)
  std::string target_edge;   // the last edge of its route
  double lane_position = 0;  // metres along `edge` (0 while parked: see `stopped`)
  bool stopped = false;      // parked at a stop
  int taxi_state = 0;        // SUMO's device.taxi.state: 0 empty, 1 to pickup, 2 occupied, 3 both
  double remaining_route_m = 0;  // along its route from where it is to the route's end
  double odometer_m = -1;        // driven since it departed; -1 while SUMO cannot say (parked)
  double occupied_m = 0;         // of it, with a passenger (its taxi device's occupiedDistance)
};

struct ReservationInfo {
  std::string id;
  std::string person;                // the first of `persons`
  int state = 0;                     // bits: 1 new, 2 retrieved, 4 assigned, 8 picked up
  std::vector<std::string> persons;  // who ride together (a group)
  std::string from_edge, to_edge;
  double depart_pos = 0;             // where on from_edge they wait
  double reservation_s = 0;          // when they asked
};

class SumoBridge {
 public:
  virtual ~SumoBridge() = default;
  virtual std::string name() const = 0;
  // Throws SumoError when SUMO does not start.
  virtual void start(const SumoLaunch& launch) = 0;
  virtual void close() = 0;
  virtual double time() = 0;
  virtual void step_to(double time_s) = 0;
  // A taxi of type `vtype` entering `edge` now, parked at `stop_pos` on it.
  virtual void add_taxi(const std::string& id, const std::string& vtype, const std::string& edge, double stop_pos) = 0;
  // A person at (from_edge, pos) asking for a taxi ride to to_edge.
  virtual void add_request(const std::string& person, const std::string& from_edge, double pos,
                           const std::string& to_edge) = 0;
  virtual bool route_exists(const std::string& from_edge, const std::string& to_edge, const std::string& vtype) = 0;
  // SUMO's routed travel time (s) from the start of `from_edge` to the end of `to_edge` for
  // a vehicle of `vtype`, -1 when SUMO finds no route.
  virtual double route_time(const std::string& from_edge, const std::string& to_edge, const std::string& vtype) = 0;

  // Reservations not yet assigned to a taxi (new or retrieved).
  virtual std::vector<ReservationInfo> reservations() = 0;
  // The taxis of the simulation (SUMO's taxi fleet, getTaxiFleet(-1)): every vehicle with a
  // taxi device that has departed and not left.
  virtual std::vector<std::string> taxi_fleet() = 0;
  // Where `edge` ends (network x, y of its first lane's last point); false for an unknown edge.
  virtual bool edge_end(const std::string& edge, double& x, double& y) = 0;
  // A vehicle's type, and one of its (or its device's) parameters.
  virtual std::string vehicle_type(const std::string& vehicle) = 0;
  virtual std::string vehicle_parameter(const std::string& vehicle, const std::string& key) = 0;
  // SUMO's count of vehicles and persons in the net and still to come; 0 also while only
  // idle taxis remain (the scenario has ended).
  virtual int expected_number() = 0;
  // Persons in the simulation (walking, waiting, riding).
  virtual int person_count() = 0;
  // Takes a waiting person out of the simulation (it gave up on its taxi).
  virtual void remove_person(const std::string& person) = 0;
  // Of `persons` (dispatched ones), those now riding or already delivered.
  virtual std::vector<std::string> boarded(const std::vector<std::string>& persons) = 0;
  virtual TaxiSnapshot taxi(const std::string& id) = 0;
  // Of `vehicles`, those no longer in the simulation.
  virtual std::vector<std::string> missing(const std::vector<std::string>& vehicles) = 0;
  // Sends `taxi` to serve `reservation`; false when SUMO refuses (the taxi stays held).
  virtual bool dispatch(const std::string& taxi, const std::string& reservation) = 0;
  // Drives an idle taxi to `edge` and parks it at `stop_pos` there. Where that cannot be
  // done (a street too short to brake on, no lane for taxis, not reachable any more) the
  // taxi is parked at the nearest place ahead where it can be, and the call returns false.
  // When SUMO cannot drive to `edge` at all (a forbidden turn), the first of
  // `same_junction` (the streets into the junction `edge` leads to; `edge` itself is
  // skipped) it can reach serves.
  virtual bool move_and_hold(const std::string& taxi, const std::string& edge, double stop_pos,
                             const std::vector<std::string>& same_junction = {}) = 0;
  // The streets left on a vehicle's route, the one it is on (or departs from) first.
  virtual std::vector<std::string> route_ahead(const std::string& vehicle) = 0;
  // Vehicles that began a teleport in the last step.
  virtual std::vector<std::string> teleporting() = 0;
  // sumo-gui: draws `vehicle` in this colour (what the viewer sees of a taxi's state).
  virtual void set_colour(const std::string& vehicle, int r, int g, int b) = 0;
  // sumo-gui: a PNG of the main view at the end of the current step (TraCI to sumo-gui only;
  // SumoError elsewhere).
  virtual void screenshot(const std::string& path) = 0;
  virtual std::string vtype_parameter(const std::string& vtype, const std::string& key) = 0;
  virtual void set_vtype_parameter(const std::string& vtype, const std::string& key, const std::string& value) = 0;
  // SUMO's current travel time estimate of an edge (s), from the vehicles on it now.
  virtual double edge_travel_time(const std::string& edge) = 0;
};

std::unique_ptr<SumoBridge> make_libsumo_bridge();
std::unique_ptr<SumoBridge> make_traci_bridge();
// "libsumo" or "traci"; throws InputError for anything else.
std::unique_ptr<SumoBridge> make_sumo_bridge(const std::string& kind);

// Whether a TCP socket listens on `port` on this machine (from /proc/net/tcp, without
// connecting: SUMO takes the first connection as its one TraCI client).
bool port_listening(int port);

// SUMO_HOME, defaulted to /usr/share/sumo when unset and present; throws InputError
// when SUMO's data cannot be found.
std::string ensure_sumo_home();

}  // namespace fleetplay
