#pragma once
// Worlds by name, as policies are (policy/registry.h): what moves the taxis. A world says how
// it changes the scenario (its epochs, its edge times), the defaults it gives policies'
// options, whether its episodes may share a process, whether it runs a simulator (and so
// takes the simulator settings), and which dispatchers of its own it can run instead of a
// fleetplay policy (SUMO's greedyClosest, ...): a run names those like policies, the world
// dispatches and shows the controller no taxi. src/app/ assembles the worlds by explicit
// calls (register_model_world, register_sumo_world).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config/scenario_config.h"
#include "policy/policy.h"
#include "run/demand_schedule.h"
#include "run/episode.h"
#include "run/world.h"

namespace fleetplay {

class PolicyRegistry;

// What a command asks of the world it builds, beyond the scenario.
struct WorldSettings {
  std::string dispatcher;  // the world's own dispatcher (its algorithm), "" = fleetplay's policy
  std::string out_dir;     // the simulator's outputs; a temporary folder when empty
  bool verbose = false;    // log the simulator's warnings
  // A simulator's (WorldInfo::simulator): "" = the scenario's bridge.
  std::string bridge;
  bool gui = false;        // watch it live
  int gui_delay_ms = 50;   // per simulated second
  bool gui_quit = false;   // close the viewer at the end
  std::string screenshot;  // a PNG of the view at screenshot_s
  double screenshot_s = 0;
  std::string connect;     // host:port of a running simulator
  int order = 0;           // with connect, to a simulator of several clients: this one's place
  std::string tripinfo;    // with connect: where that simulator writes its trip records ("" unknown)
  bool seed_simulator = true;  // give the simulator the episode's seed (false: a scenario's own)
};

struct WorldDispatcher {
  std::string name;       // as runs name it ("sumo:greedyClosest")
  std::string algorithm;  // as the world knows it ("greedyClosest")
  std::string summary;
};

struct WorldInfo {
  std::string name, summary;
  bool simulator = false;    // drives a simulator: takes WorldSettings' bridge, gui and connect
  bool thread_safe = true;   // episodes may run on threads of one process (else worker processes)
  // Brings its own taxis and requests (a SUMO user's scenario): episodes draw none, and a
  // policy that must know the requests in advance (the oracle) cannot run in it.
  bool own_demand = false;
  std::vector<WorldDispatcher> dispatchers;
  // Option defaults for every policy that declares the key ("terminal" -> "queue"), below
  // what a scenario file or --param sets.
  std::map<std::string, std::string> policy_defaults;
  // The scenario as this world runs it (its epoch length, horizon, edge times); InputError.
  std::function<ScenarioConfig(const ScenarioConfig&)> adjust;
  // One episode's world; InputError when a file it needs is missing.
  std::function<std::unique_ptr<World>(const Scenario&, const ScenarioConfig&, const WorldSettings&)> make;

  const WorldDispatcher* dispatcher(const std::string& name) const;
};

class WorldRegistry {
 public:
  // Throws std::logic_error for a name registered twice.
  void add(WorldInfo info);
  const std::vector<WorldInfo>& worlds() const { return worlds_; }
  const WorldInfo* find(const std::string& name) const;
  // Throws InputError naming the known worlds.
  const WorldInfo& get(const std::string& name) const;
  std::vector<std::string> names() const;
  // The first world registered with a simulator (what --gui and --connect imply), or nullptr.
  const WorldInfo* first_simulator() const;
  // Every world's dispatchers' names.
  std::vector<std::string> dispatcher_names() const;
  // "name: summary" lines for --help.
  std::string help() const;

 private:
  std::vector<WorldInfo> worlds_;
};

// `config` as `world` runs it: its adjust(), then its policy_defaults for every policy of
// `policies` that declares the key and whose value neither the file nor --param set.
ScenarioConfig for_world(const ScenarioConfig& config, const WorldInfo& world, const PolicyRegistry& policies);

// Each name is a policy of `policies` or a dispatcher of `world`; InputError otherwise (a
// dispatcher of another world names the worlds it runs in; a clairvoyant policy in a world
// with its own demand says why).
void check_controllers(const std::vector<std::string>& names, const PolicyRegistry& policies,
                       const WorldRegistry& worlds, const WorldInfo& world);

// What decides one episode: `name`'s policy in a world of its own, or the world running its
// own dispatcher `name` with a policy that is never asked (the world shows it no taxi).
struct Controller {
  std::unique_ptr<World> world;
  std::unique_ptr<Policy> policy;
};
// The draw of one episode in `world`: taxi starts and requests from `demand` and `seed`, or
// none at all (but the horizon's epochs) where the world brings its own.
EpisodeDraw draw_for(const WorldInfo& world, const Scenario& scenario, const DemandSchedule& demand, uint64_t seed);

// The policy of an episode whose world runs its own dispatcher: the world shows it no taxi,
// so it is never asked to decide.
std::unique_ptr<Policy> world_dispatches();
// `policy_env(world)` gives the env the policy is built with once its world exists.
Controller make_controller(const WorldInfo& world, const PolicyRegistry& policies, const std::string& name,
                           const Scenario& scenario, const ScenarioConfig& config, WorldSettings settings,
                           const std::function<PolicyEnv(const World&)>& policy_env);

}  // namespace fleetplay
