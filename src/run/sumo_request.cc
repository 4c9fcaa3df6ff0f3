#include "run/sumo_request.h"

#include <pugixml.hpp>

namespace fleetplay {
namespace {

// Boarding times from SUMO's tripinfo: personinfo/ride@depart (-1 while never boarded).
void read_boardings(const std::string& path, std::unordered_map<std::string, double>& boarded) {
  pugi::xml_document doc;
  if (!doc.load_file(path.c_str())) return;
  for (const pugi::xml_node p : doc.child("tripinfos").children("personinfo"))
    for (const pugi::xml_node ride : p.children("ride")) {
      const double depart = ride.attribute("depart").as_double(-1);
      if (depart >= 0) boarded[p.attribute("id").value()] = depart;
      break;
    }
}

}  // namespace

void measure_waits(const SumoRequests& requests, const std::string& tripinfo_path, double horizon_s,
                   EpisodeResult& r) {
  std::unordered_map<std::string, double> boarded;
  read_boardings(tripinfo_path, boarded);
  r.requests = 0, r.served = 0, r.total_wait_min = 0;
  r.rejected = requests.rejected;
  r.waits_min.clear();
  for (const LiveRequest& q : requests.live) {
    if (q.rejected) continue;
    ++r.requests;
    double b = q.boarded_s;
    const auto it = boarded.find(q.person);
    if (it != boarded.end()) b = it->second;
    const bool served = b >= 0 && b <= horizon_s;
    r.served += served;
    const double wait = ((served ? b : horizon_s) - q.injected_s) / 60.0;
    r.waits_min.push_back(wait);
    r.total_wait_min += wait;
  }
}

}  // namespace fleetplay
