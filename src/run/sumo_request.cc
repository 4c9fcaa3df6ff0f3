#include "run/sumo_request.h"

#include <algorithm>
#include <cstdio>
#include <unordered_set>

#include <pugixml.hpp>

namespace fleetplay {
namespace {

struct Boarding {
  double at_s = -1;
  std::string taxi;
};

// Boardings from SUMO's tripinfo: personinfo/ride@depart and @vehicle (depart -1 while never
// boarded).
void read_boardings(const std::string& path, std::unordered_map<std::string, Boarding>& boarded) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(path.c_str());
  if (!parsed) {
    // Said, not swallowed: the waits then come from the epochs the controller saw boardings in.
    std::fprintf(stderr, "fleetplay: warning: cannot read SUMO's %s (%s at byte %lld); waits are measured at the "
                 "controller's epoch resolution instead\n", path.c_str(), parsed.description(),
                 static_cast<long long>(parsed.offset));
    return;
  }
  for (const pugi::xml_node p : doc.child("tripinfos").children("personinfo"))
    for (const pugi::xml_node ride : p.children("ride")) {
      const double depart = ride.attribute("depart").as_double(-1);
      if (depart >= 0) boarded[p.attribute("id").value()] = {depart, ride.attribute("vehicle").value()};
      break;
    }
}

}  // namespace

int SumoRequests::abandon(SumoBridge& sumo, double max_wait_s, double now_s,
                          const std::unordered_set<std::string>& sumo_dispatched) {
  std::vector<std::string> waiting;
  for (const LiveRequest& q : live)
    if (q.waiting() && !sumo_dispatched.count(q.person) && now_s - q.injected_s >= max_wait_s)
      waiting.push_back(q.person);
  if (waiting.empty()) return 0;
  // Those SUMO shows riding (or delivered) already stay: a boarding the controller has not
  // seen yet.
  const std::vector<std::string> aboard = sumo.boarded(waiting);
  std::unordered_set<size_t> leaving;
  for (const std::string& p : waiting)
    if (std::find(aboard.begin(), aboard.end(), p) == aboard.end()) leaving.insert(by_person.at(p));
  // A group's persons leave together (in a fixed order: the same seed, the same run).
  std::vector<std::string> persons;
  for (const auto& [person, i] : by_person)
    if (leaving.count(i)) persons.push_back(person);
  std::sort(persons.begin(), persons.end());
  for (const std::string& p : persons) sumo.remove_person(p);
  for (const size_t i : leaving) live[i].abandoned_s = now_s;
  return static_cast<int>(leaving.size());
}

void measure_waits(const SumoRequests& requests, const std::string& tripinfo_path, double horizon_s,
                   EpisodeResult& r) {
  std::unordered_map<std::string, Boarding> boarded;
  read_boardings(tripinfo_path, boarded);
  r.requests = 0, r.served = 0, r.abandoned = 0, r.total_wait_min = 0;
  r.rejected = requests.rejected;
  r.waits_min.clear();
  r.request_log.clear();
  for (const LiveRequest& q : requests.live) {
    RequestRecord rec;
    rec.id = q.request.id;
    rec.arrival_s = q.injected_s;
    rec.pickup = q.request.pickup;
    rec.dropoff = q.request.dropoff;
    rec.rejected = q.rejected;
    if (!q.rejected && q.abandoned_s >= 0) {  // it left: its wait until then
      ++r.requests;
      ++r.abandoned;
      rec.abandoned = true;
      rec.wait_min = (q.abandoned_s - q.injected_s) / 60.0;
      r.waits_min.push_back(rec.wait_min);
      r.total_wait_min += rec.wait_min;
    } else if (!q.rejected) {
      ++r.requests;
      Boarding b{q.boarded_s, q.taxi};
      const auto it = boarded.find(q.person);
      if (it != boarded.end()) b = it->second;
      const bool served = b.at_s >= 0 && b.at_s <= horizon_s;
      r.served += served;
      const double wait = ((served ? b.at_s : horizon_s) - q.injected_s) / 60.0;
      r.waits_min.push_back(wait);
      r.total_wait_min += wait;
      rec.wait_min = wait;
      if (served) rec.boarded_s = b.at_s, rec.taxi = b.taxi;
    }
    r.request_log.push_back(rec);
  }
}

bool measure_scenario_waits(const std::unordered_map<std::string, ScenarioPerson>& persons,
                            const std::vector<std::string>& taxis, const SumoRequests& requests,
                            const std::string& tripinfo_path, double end_s, EpisodeResult& r) {
  r.requests = 0, r.served = 0, r.abandoned = 0, r.total_wait_min = 0;
  r.rejected = requests.rejected;
  r.waits_min.clear();
  r.request_log.clear();
  auto record = [&](const std::string& person, double waited_s, double boarded_s, const std::string& taxi,
                    bool left = false) {
    RequestRecord rec;
    rec.id = static_cast<int32_t>(r.request_log.size());
    const auto it = persons.find(person);
    if (it != persons.end()) {
      const ScenarioPerson& p = it->second;
      rec.pickup = p.pickup, rec.dropoff = p.dropoff, rec.rejected = p.rejected;
      rec.pickup_edge = p.from_edge, rec.dropoff_edge = p.to_edge;
    }
    const bool served = boarded_s >= 0;
    rec.arrival_s = (served ? boarded_s : left ? requests.live[requests.by_person.at(person)].abandoned_s : end_s) - waited_s;
    rec.wait_min = waited_s / 60.0;
    if (served) rec.boarded_s = boarded_s, rec.taxi = taxi;
    ++r.requests;
    if (left) rec.abandoned = true, ++r.abandoned;
    r.served += served;
    r.waits_min.push_back(rec.wait_min);
    r.total_wait_min += rec.wait_min;
    r.request_log.push_back(rec);
  };
  // Those that left, as the controller saw them go (SUMO's tripinfo has no ride for them).
  std::unordered_set<std::string> gone;
  for (const auto& [person, i] : requests.by_person)
    if (requests.live[i].abandoned_s >= 0) gone.insert(person);
  std::vector<std::string> gone_in_order(gone.begin(), gone.end());
  std::sort(gone_in_order.begin(), gone_in_order.end());
  for (const std::string& p : gone_in_order) {
    const LiveRequest& q = requests.live[requests.by_person.at(p)];
    record(p, q.abandoned_s - q.injected_s, -1, "", true);
  }
  pugi::xml_document doc;
  if (tripinfo_path.empty() || !doc.load_file(tripinfo_path.c_str())) {
    for (const LiveRequest& q : requests.live) {
      if (q.abandoned_s >= 0) continue;
      const double boarded = q.boarded_s >= 0 && q.boarded_s <= end_s ? q.boarded_s : -1;
      record(q.person, (boarded >= 0 ? boarded : end_s) - q.injected_s, boarded, q.taxi);
    }
    return false;
  }
  const std::unordered_set<std::string> fleet(taxis.begin(), taxis.end());
  for (const pugi::xml_node p : doc.child("tripinfos").children("personinfo")) {
    const std::string id = p.attribute("id").value();
    if (!persons.count(id) || gone.count(id)) continue;
    pugi::xml_node ride;
    for (const pugi::xml_node stage : p.children("ride"))
      if (fleet.count(stage.attribute("vehicle").value())) {
        ride = stage;
        break;
      }
    if (!ride)
      for (const pugi::xml_node stage : p.children("ride"))
        if (stage.attribute("depart").as_double(-1) < 0) {
          ride = stage;
          break;
        }
    if (!ride) continue;  // its taxi ride never began (it was still on its way to it)
    // A ride along one street SUMO records as arrived without a departure.
    const double depart = ride.attribute("depart").as_double(-1), arrival = ride.attribute("arrival").as_double(-1);
    const double boarded = depart >= 0 ? depart : arrival;
    record(id, ride.attribute("waitingTime").as_double(0), boarded, ride.attribute("vehicle").value());
  }
  return true;
}

}  // namespace fleetplay
