#pragma once
// The requests of one co-simulated episode as SUMO sees them, and their waits from SUMO's
// tripinfo output.
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "model/state.h"
#include "run/episode.h"
#include "sumo/sumo_bridge.h"

namespace fleetplay {

// One injected request and what SUMO made of it.
struct LiveRequest {
  Request request;
  std::string person;
  int dropoff_edge = -1;  // the street it rides to (ride_edges)
  double injected_s = 0;
  bool rejected = false;
  std::string reservation;  // SUMO's reservation id once seen
  int state = 0;            // last reservation state seen (SUMO's bits: 1 new, 2 retrieved, 4 assigned, 8 picked up)
  double boarded_s = -1;    // from polling (epoch resolution) or tripinfo (exact)
  std::string taxi;         // the taxi dispatched to it (tripinfo's ride@vehicle wins)
  double abandoned_s = -1;  // when it left, not boarded within the maximum wait

  static constexpr int kAssigned = 4, kPickedUp = 8;
  // In SUMO, not left, and no taxi sent to it yet: a request the controller decides on.
  bool waiting() const { return !rejected && abandoned_s < 0 && !(state & (kAssigned | kPickedUp)); }
  // SUMO has sent it a taxi, which has not picked it up yet.
  bool assigned() const { return (state & kAssigned) && !(state & kPickedUp); }
};

struct SumoRequests {
  std::vector<LiveRequest> live;  // index = request id
  std::unordered_map<std::string, size_t> by_person;
  int rejected = 0;
  // With a maximum wait: the persons neither dispatched (by fleetplay: their reservation's
  // state; by SUMO's dispatcher: in `sumo_dispatched`) nor boarded that have waited max_wait_s
  // leave SUMO at now_s; returns how many requests left.
  int abandon(SumoBridge& sumo, double max_wait_s, double now_s,
              const std::unordered_set<std::string>& sumo_dispatched = {});
};

// Fills the result's request counts and waits: boarding times from SUMO's tripinfo at
// `tripinfo_path` (personinfo/ride@depart), else as polled; a request not boarded by the
// horizon waits until it.
void measure_waits(const SumoRequests& requests, const std::string& tripinfo_path, double horizon_s,
                   EpisodeResult& result);

// A taxi person of a user's scenario, as the results name it.
struct ScenarioPerson {
  int pickup = -1, dropoff = -1;  // junctions
  std::string from_edge, to_edge;
  bool rejected = false;          // a ride SUMO's taxis cannot give (the world said why)
};

// The waits of a user's scenario as SUMO measures them: for each of `persons` in SUMO's
// tripinfo (with write-unfinished), its taxi ride's waitingTime (the ride of one of `taxis`,
// else its ride not begun by the end). Without a tripinfo to read, the waits as polled: from
// each of `requests`' reservation to its boarding, or to `end_s`; returns false then.
bool measure_scenario_waits(const std::unordered_map<std::string, ScenarioPerson>& persons,
                            const std::vector<std::string>& taxis, const SumoRequests& requests,
                            const std::string& tripinfo_path, double end_s, EpisodeResult& result);

}  // namespace fleetplay
