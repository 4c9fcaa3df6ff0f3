#pragma once
// What a SUMO scenario's route files say about taxis: the persons who ride one (a <ride>
// whose lines include "taxi", a <personTrip> whose modes do; <person> and <personFlow>), the
// fleet (vehicle types and vehicles with has.taxi.device), and what fleetplay cannot serve
// (containers that ride taxis). Read without SUMO: for the demand of other days, and to say
// before a run what the scenario holds.
#include <map>
#include <string>
#include <vector>

namespace fleetplay {

struct TaxiRide {
  std::string person;            // SUMO's id ("p0"; flows: "flow.N")
  double depart_s = 0;           // when the person departs (its taxi stage may come later)
  std::string from_edge, to_edge;  // the taxi stage's
  std::string group;             // persons of one group share a taxi ("" = alone)
  std::string file;              // the route file and line it came from
  long line = 0;
};

struct TaxiScenarioFiles {
  std::vector<TaxiRide> rides;
  std::vector<std::string> taxi_vtypes;  // vType ids with has.taxi.device=true
  int taxi_vehicles = 0;          // vehicles, trips and flows that will carry a taxi device
  double dropoff_s = -1;          // the taxi types' device.taxi.dropOffDuration, -1: SUMO's default
  // When taxis end their shift (device.taxi.end): per vehicle or flow id (a flow's vehicles
  // are "flow.N"), and per vType.
  std::map<std::string, double> vehicle_shift_end_s, vtype_shift_end_s;
  int taxi_containers = 0;        // containers whose transport asks for a taxi
  int skipped_departures = 0;     // persons with a depart fleetplay cannot read (triggered, ...)
};

// Reads `files` (route files of a configuration, in order). InputError naming the file and
// line for a file that is not readable XML.
TaxiScenarioFiles read_taxi_scenario_files(const std::vector<std::string>& files);
// When taxi `vehicle` of type `vtype` ends its shift, +infinity if never.
double shift_end_s(const TaxiScenarioFiles& files, const std::string& vehicle, const std::string& vtype);

}  // namespace fleetplay
