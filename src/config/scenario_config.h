#pragma once
// The scenario file (TOML). Every key is validated; errors name the file, the line, the key
// and what was expected. See configs/default.toml for the documented format.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "graph/street_graph.h"
#include "policy/policy_params.h"

namespace fleetplay {

// How often world sumo re-reads SUMO's street times by default in a scenario with
// background traffic (seconds).
constexpr double kBackgroundRefresh_s = 60;

struct ScenarioConfig {
  std::string path;  // the file it came from ("" = built in)
  std::string name = "scenario";
  std::string net;   // absolute or relative to the config's folder, resolved on load
  int taxis = 3;
  int horizon = 60;
  double epoch_s = 60;
  EdgeTime edge_time = EdgeTime::kOneEpoch;
  std::string vehicle_class = "taxi";
  double min_kept_fraction = 0.5;
  bool turns = false;  // GraphOptions::turns; world sumo sets it from [sumo] turns
  bool signal_delays = false;  // GraphOptions::signal_delays; world sumo: [sumo] signal_delays
  double dropoff_s = 0;  // a taxi's stop at each dropoff (the paper's model: none); world sumo: [sumo] dropoff_s
  // Demand: a demand file, or synthetic levels (requests per hour) on the graph.
  std::string demand_file;
  std::vector<std::string> demand_levels;  // the file's default levels (run, eval); empty = all
  // No demand model given: one learnt while the run goes (a SUMO user's scenario, its
  // requests its own persons'), named "online".
  bool online_demand = false;
  std::map<std::string, double> synthetic_requests_per_hour;
  std::vector<std::string> synthetic_order;
  int max_per_epoch = 6;
  // A request not boarded within this many minutes leaves (0: never; the paper's model), and
  // costs the planning model abandon_cost_min once instead (< 0: the max wait).
  double max_wait_min = 0;
  double abandon_cost_min = -1;
  bool plan_max_wait = true;  // false: the requests leave, but the planning model is not told
  // World "sumo": SUMO moves the taxis. Its epochs are shorter than the paper's minute (a
  // 100 m street takes ~8 s in SUMO) and edges take their free-flow time: see docs/sumo.md.
  struct Sumo {
    std::string sumocfg;     // a SUMO configuration; when empty: -n net -a vtype_file
    std::string vtype_file;  // default: sumo_scenarios/taxi.vtype.xml of the data folder
    std::string vtype = "fleetplay_taxi";
    std::string bridge = "libsumo";
    double epoch_s = 8;  // about one street of a downtown grid (docs/decisions.md)
    EdgeTime edge_time = EdgeTime::kFreeFlow;
    // 0 = free-flow times throughout; unset (< 0): kBackgroundRefresh_s when sumocfg loads
    // route files (background traffic), else 0
    double refresh_edge_times_s = -1;
    bool turns = true;  // plan with the net's lane connections (GraphOptions::turns)
    // and each traffic light's mean wait (GraphOptions::signal_delays): SUMO's vehicles drive
    // its free-flow routes 1.3-1.8x slower on real nets, 1.06-1.24x with the waits counted
    bool signal_delays = true;
    // Which light programs the waits come from: "loaded-last" (the ones SUMO runs: a
    // sumocfg's additional files replace the net's) or "net" (the net's alone, as planned
    // before 2026-12-18).
    std::string light_programs = "loaded-last";
    // How long a taxi stops at a dropoff for its passenger to pay and alight: fleetplay sets
    // SUMO's device.taxi.dropOffDuration of the taxi type to it and plans with it. SUMO's own
    // default is 60 s.
    double dropoff_s = 60;
  } sumo;
  // Defaults for `run` and `eval`.
  std::string world = "model";
  std::string policy = "greedy";
  std::vector<std::string> eval_policies = {"greedy"};
  std::vector<std::string> eval_demands;  // empty = all levels
  int eval_episodes = 50;
  uint64_t seed = 1;
  PolicyParams params;
};

class PolicyRegistry;

// The names a scenario file may use beside its own: the policies (their parameters too), the
// worlds (run.world) and the worlds' own dispatchers ("sumo:greedyClosest", as policies).
struct ConfigVocabulary {
  const PolicyRegistry* policies = nullptr;
  std::vector<std::string> worlds;
  std::vector<std::string> dispatchers;
  // Policies a program without them (the planning core alone) still lets a file name, their
  // parameters unchecked.
  std::vector<std::string> other_policies;
};

// The tables of a scenario file (each key of theirs a TABLE.KEY for --set).
inline constexpr const char* kScenarioFileTables[] = {"scenario", "demand", "sumo", "run", "eval", "policies"};

// Parses and validates a scenario file against `names`, with `sets` ("scenario.taxis=250",
// toml_overrides.h) applied first; throws InputError.
ScenarioConfig load_scenario_config(const std::string& path, const ConfigVocabulary& names,
                                    const std::vector<std::string>& sets = {});
// The scenario as a SUMO world runs it: the [sumo] table's epoch length, the horizon of the
// same duration, its edge times, turns, signal delays and dropoff stop.
ScenarioConfig apply_sumo_table(const ScenarioConfig& config);
// The embedded default scenario (configs/default.toml of the data folder).
std::string default_config_path();
// Applies "name.key=value" (e.g. "rollout.samples=200", "rollout.base=auction") checked
// against `registry`; throws InputError.
void apply_param_override(ScenarioConfig& config, const std::string& assignment, const PolicyRegistry& registry);

}  // namespace fleetplay
