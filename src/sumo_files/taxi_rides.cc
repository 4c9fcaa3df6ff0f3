#include "sumo_files/taxi_rides.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "util/input_error.h"

namespace fleetplay {
namespace {

long line_at(const std::string& text, std::ptrdiff_t offset) {
  if (offset < 0) return 0;
  return 1 + static_cast<long>(std::count(text.begin(), text.begin() + std::min<std::ptrdiff_t>(offset, text.size()), '\n'));
}

bool has_word(const std::string& list, const std::string& word) {
  std::istringstream in(list);
  for (std::string w; in >> w;)
    if (w == word) return true;
  return false;
}

bool number(const char* text, double& out) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) return false;
  out = v;
  return true;
}

// The value of <param key="KEY"> of element n, "" if none.
std::string param(const pugi::xml_node& n, const char* key) {
  for (const pugi::xml_node p : n.children("param"))
    if (std::string(p.attribute("key").value()) == key) return p.attribute("value").value();
  return "";
}

bool taxi_device(const pugi::xml_node& n) {
  for (const pugi::xml_node p : n.children("param"))
    if (std::string(p.attribute("key").value()) == "has.taxi.device") return std::string(p.attribute("value").value()) == "true";
  return false;
}

// The taxi stage of a person (or person flow) element: from, to, group; false if none.
bool taxi_stage(const pugi::xml_node& person, TaxiRide& ride) {
  std::string at = person.attribute("from").value();  // where the next stage starts
  for (const pugi::xml_node stage : person.children()) {
    const std::string kind = stage.name();
    const std::string from = stage.attribute("from").value();
    const std::string to = stage.attribute("to").value();
    const bool taxi = (kind == "ride" && has_word(stage.attribute("lines").value(), "taxi")) ||
                      (kind == "personTrip" && has_word(stage.attribute("modes").value(), "taxi"));
    if (taxi) {
      ride.from_edge = from.empty() ? at : from;
      ride.to_edge = to;
      ride.group = stage.attribute("group").value();
      return !ride.from_edge.empty() && !ride.to_edge.empty();
    }
    if (!to.empty()) at = to;
    else if (kind == "stop" && stage.attribute("edge")) at = stage.attribute("edge").value();
  }
  return false;
}

// The departures of a personFlow: begin, then every period (or 3600/perHour) up to end or
// `number` of them; with `probability`, its expected spacing.
std::vector<double> flow_departures(const pugi::xml_node& flow) {
  double begin = 0, end = 86400, period = 0, count = -1, v = 0;
  number(flow.attribute("begin").value(), begin);
  number(flow.attribute("end").value(), end);
  if (number(flow.attribute("period").value(), v)) period = v;
  else if (number(flow.attribute("perHour").value(), v) && v > 0) period = 3600.0 / v;
  else if (number(flow.attribute("probability").value(), v) && v > 0) period = 1.0 / v;
  if (number(flow.attribute("number").value(), v)) count = v;
  if (period <= 0 && count > 0) period = count > 1 ? (end - begin) / count : 0;
  std::vector<double> out;
  for (double t = begin; t <= end && (count < 0 || static_cast<double>(out.size()) < count); t += period) {
    out.push_back(t);
    if (period <= 0) break;
  }
  return out;
}

}  // namespace

TaxiScenarioFiles read_taxi_scenario_files(const std::vector<std::string>& files) {
  TaxiScenarioFiles s;
  for (const std::string& file : files) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, 0, "cannot open the route file");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
    if (!parsed)
      throw InputError(file, line_at(text, parsed.offset), std::string("not a readable route file: ") + parsed.description());
    const pugi::xml_node routes = doc.child("routes");
    for (const pugi::xml_node t : routes.children("vType"))
      if (taxi_device(t)) {
        s.taxi_vtypes.push_back(t.attribute("id").value());
        number(param(t, "device.taxi.dropOffDuration").c_str(), s.dropoff_s);
        double end = 0;
        if (number(param(t, "device.taxi.end").c_str(), end)) s.vtype_shift_end_s[t.attribute("id").value()] = end;
      }
    for (const pugi::xml_node n : routes.children()) {
      const std::string kind = n.name();
      if (kind == "vehicle" || kind == "trip" || kind == "flow") {
        const std::string type = n.attribute("type").value();
        if (taxi_device(n) || std::find(s.taxi_vtypes.begin(), s.taxi_vtypes.end(), type) != s.taxi_vtypes.end()) {
          ++s.taxi_vehicles;
          double end = 0;
          if (number(param(n, "device.taxi.end").c_str(), end)) s.vehicle_shift_end_s[n.attribute("id").value()] = end;
        }
      } else if (kind == "person" || kind == "personFlow") {
        TaxiRide ride;
        if (!taxi_stage(n, ride)) continue;
        ride.file = file;
        ride.line = line_at(text, n.offset_debug());
        const std::string id = n.attribute("id").value();
        if (kind == "person") {
          if (!number(n.attribute("depart").value(), ride.depart_s)) {
            ++s.skipped_departures;
            continue;
          }
          ride.person = id;
          s.rides.push_back(ride);
        } else {
          const std::vector<double> departs = flow_departures(n);
          for (size_t i = 0; i < departs.size(); ++i) {
            ride.person = id + "." + std::to_string(i);
            ride.depart_s = departs[i];
            s.rides.push_back(ride);
          }
        }
      } else if (kind == "container" || kind == "containerFlow") {
        for (const pugi::xml_node stage : n.children("transport"))
          if (has_word(stage.attribute("lines").value(), "taxi")) ++s.taxi_containers;
      }
    }
  }
  std::stable_sort(s.rides.begin(), s.rides.end(), [](const TaxiRide& a, const TaxiRide& b) { return a.depart_s < b.depart_s; });
  return s;
}

double shift_end_s(const TaxiScenarioFiles& files, const std::string& vehicle, const std::string& vtype) {
  auto it = files.vehicle_shift_end_s.find(vehicle);
  if (it == files.vehicle_shift_end_s.end() && vehicle.rfind('.') != std::string::npos)
    it = files.vehicle_shift_end_s.find(vehicle.substr(0, vehicle.rfind('.')));  // a flow's vehicle
  if (it != files.vehicle_shift_end_s.end()) return it->second;
  const auto t = files.vtype_shift_end_s.find(vtype);
  return t != files.vtype_shift_end_s.end() ? t->second : std::numeric_limits<double>::infinity();
}

}  // namespace fleetplay
