#include "run/sumo_request.h"

#include <cstdio>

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

void measure_waits(const SumoRequests& requests, const std::string& tripinfo_path, double horizon_s,
                   EpisodeResult& r) {
  std::unordered_map<std::string, Boarding> boarded;
  read_boardings(tripinfo_path, boarded);
  r.requests = 0, r.served = 0, r.total_wait_min = 0;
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
    if (!q.rejected) {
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

}  // namespace fleetplay
