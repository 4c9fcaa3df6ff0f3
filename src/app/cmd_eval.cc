#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/commands.h"
#include "app/eval_workers.h"
#include "app/farmed_episode.h"
#include "app/job_farm.h"
#include "app/registries.h"
#include "run/chart.h"
#include "run/demand_schedule.h"
#include "run/eval_store.h"
#include "run/fleet_writer.h"
#include "run/evaluation.h"
#include "run/results_writer.h"
#include "sumo/sumo_bridge.h"
#include "util/input_error.h"
#include "util/interrupt.h"
#include "util/output_dir.h"
#include "util/progress.h"
#include "util/subprocess.h"

namespace fleetplay {

Command add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Evaluate policies over demand levels and episodes; write results.csv, table.md and chart.png");
  auto opts = std::make_shared<ScenarioOptions>();
  auto policies = std::make_shared<std::string>();
  auto demands = std::make_shared<std::string>();
  auto schedule = std::make_shared<std::string>();
  auto episodes = std::make_shared<int>(0);
  auto jobs = std::make_shared<int>(1);
  auto world = std::make_shared<std::string>();
  auto bridge = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto progress = std::make_shared<bool>(false);
  auto resume = std::make_shared<bool>(false);
  auto shard = std::make_shared<std::string>();
  opts->add_to(*cmd);
  opts->add_sumocfg_to(*cmd);
  cmd->add_option("--policies", *policies,
                  "comma-separated policies (default: the scenario's eval.policies), or a world's own dispatchers:" +
                      policy_help());
  cmd->add_option("--demands", *demands, "comma-separated demand levels (default: all of the scenario's)");
  cmd->add_option("--demand-schedule", *schedule,
                  "demand that changes within each episode, \"MINUTE:LEVEL,...\" (e.g. \"0:low,30:high\"): the demand column "
                  "(with --demands: one more, after theirs); adaptive policies write OUT/switches.csv");
  cmd->add_option("--episodes", *episodes, "episodes per (demand, policy) (default: eval.episodes)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--jobs", *jobs, "episodes run at once (threads; worker processes in world sumo); results do not depend on it")
      ->check(CLI::Range(1, 256));
  add_world_option(*cmd, *world, "what moves the taxis (default: model)");
  cmd->add_option("--bridge", *bridge, "world sumo: libsumo or traci (default: sumo.bridge)")->check(CLI::IsMember({"libsumo", "traci"}));
  cmd->add_option("--out", *out, "output folder for results.csv, table.md and chart.png")->required();
  cmd->add_flag("--progress", *progress, "report progress even when stderr is not a terminal");
  cmd->add_flag("--resume", *resume,
                "keep the episodes already in OUT/results.csv (same options) and run only the rest; "
                "failed episodes run again. Other policies or levels of the same scenario, world and seed "
                "already in OUT stay and are tabulated with these (add a policy to a folder)");
  cmd->add_option("--shard", *shard, "(internal) run only the episodes i of I as a worker")->group("");
  return [=] {
    handle_interrupts();
    // With --sumocfg: one demand, what the lookahead plans with (online, or a demand file).
    if (!opts->sumocfg.empty() && !demands->empty() && *demands != "online") opts->demand_file = *demands;
    const ScenarioConfig loaded = opts->load();
    if (!opts->sumocfg.empty()) {
      if (!world->empty() && *world != loaded.world)
        throw InputError("--sumocfg runs a SUMO user's scenario in world " + loaded.world + ", not --world " + *world);
      *world = loaded.world;
    }
    if (world->empty()) *world = "model";
    const WorldInfo& world_info = fleetplay_worlds().get(*world);
    if (!world_info.simulator && !bridge->empty())
      throw InputError("--bridge chooses how to talk to SUMO: it needs a world with a simulator, not --world " + *world);
    const ScenarioConfig config = for_world(loaded, world_info, fleetplay_policies());
    EvalSpec spec;
    spec.policies = policies->empty() ? config.eval_policies : split_nonempty(*policies, ',');
    const PolicyRegistry& registry = fleetplay_policies();
    check_controllers(spec.policies, registry, fleetplay_worlds(), world_info);
    refuse_unused_switching_params(config.params, spec.policies);
    refuse_unused_params(opts->params, config.params, spec.policies);
    const Scenario scenario = build_scenario(config);
    if (world_info.own_demand && !schedule->empty())
      throw InputError("--demand-schedule makes requests; world " + *world + " serves the scenario's own persons");
    spec.demands = world_info.own_demand ? std::vector<std::string>{scenario.demands.front().name}
                   : demands->empty() ? (config.eval_demands.empty() ? scenario.demand_names() : config.eval_demands)
                                      : split_nonempty(*demands, ',');
    if (!schedule->empty()) {
      const std::string label = parse_demand_schedule(*schedule, scenario).label;
      if (demands->empty()) spec.demands.clear();  // the schedule alone unless --demands asks for more
      spec.demands.push_back(label);
    }
    for (const auto& d : spec.demands) parse_demand_schedule(d, scenario);  // unknown levels fail here
    spec.episodes = *episodes > 0 ? *episodes : config.eval_episodes;
    spec.jobs = *jobs;
    spec.seed = config.seed;
    spec.progress = (*progress || Progress::stderr_is_terminal()) && shard->empty();
    if (check_only()) return 0;
    JobFarm* farm = job_farm();
    if (farm && *jobs > 1)
      throw InputError("--jobs " + std::to_string(*jobs) + " under mpirun: each rank runs one episode at a time and the "
                       "ranks are the jobs (mpirun -np N); drop --jobs");
    WorldSettings settings;
    settings.bridge = *bridge;
    // A scenario of its own keeps its SUMO seed, unless asked for one or for several episodes.
    settings.seed_simulator = opts->seed >= 0 || spec.episodes > 1;
    const EpisodeRunner runner = episode_runner(scenario, config, registry, world_info, settings);
    if (farm && farm->rank() != 0) {  // a rank that only runs episodes: rank 0 owns the folder
      farm->run({}, farmed_episode(scenario, *world, spec, runner), {});
      return 0;
    }
    create_output_dir(*out);
    EvalExecution execution;
    const bool worker = !shard->empty();
    if (worker && (std::sscanf(shard->c_str(), "%d/%d", &execution.shard, &execution.shards) != 2 ||
                   execution.shard < 0 || execution.shard >= execution.shards))
      throw InputError("--shard expects i/I with 0 <= i < I, got '" + *shard + "'");
    EvalStore store(*out, scenario.name, *world, spec, *resume, worker, scenario.graph.get());
    execution.skip = worker ? store.settled() : store.done();
    execution.on_row = [&store](const ResultRow& row, const EpisodeResult& result) { store.add(row, &result); };
    execution.on_failure = [&store](const EvalFailure& f) {
      std::fprintf(stderr, "fleetplay: episode %d of %s at %s (seed %llu) failed: %s\n", f.episode, f.policy.c_str(),
                   f.demand.c_str(), static_cast<unsigned long long>(f.seed), f.reason.c_str());
      store.add(f);
    };
    if (worker) {
      spec.jobs = execution.shards;  // thread budget per worker
      run_evaluation(scenario.name, *world, spec, runner, execution);
      return interrupted() ? interrupted_exit_code() : 0;
    }
    if (!execution.skip.empty())
      std::fprintf(stderr, "fleetplay: resuming: %zu of %zu episodes are done already\n", execution.skip.size(),
                   eval_tasks(spec).size());
    if (farm) {
      std::vector<long> todo;
      for (size_t i = 0; i < eval_tasks(spec).size(); ++i)
        if (!execution.skip.count(i)) todo.push_back(static_cast<long>(i));
      if (todo.empty()) std::fprintf(stderr, "fleetplay: nothing to run: every episode is in %s/results.csv\n", out->c_str());
      if (!todo.empty() && static_cast<long>(todo.size()) < farm->ranks())
        std::fprintf(stderr, "fleetplay: %d ranks for %zu episodes: %d will have nothing to do\n", farm->ranks(), todo.size(),
                     farm->ranks() - static_cast<int>(todo.size()));
      Progress progress("eval ranks", static_cast<int>(todo.size()), spec.progress);
      farm->run(todo, farmed_episode(scenario, *world, spec, runner), [&](long, const std::string& bytes) {
        const FarmedEpisode e = decode_farmed_episode(bytes);
        if (e.failed) {
          std::fprintf(stderr, "fleetplay: episode %d of %s at %s (seed %llu) failed: %s\n", e.failure.episode,
                       e.failure.policy.c_str(), e.failure.demand.c_str(), static_cast<unsigned long long>(e.failure.seed),
                       e.failure.reason.c_str());
          store.add(e.failure);
        } else {
          store.add(e.lines);
        }
        progress.tick();
      });
      progress.finish();
    } else if (world_info.thread_safe) {
      execution.threads = spec.jobs;
      run_evaluation(scenario.name, *world, spec, runner, execution);
    } else {
      // A world that cannot share a process (libsumo holds one simulation), and a crash of
      // its simulator takes only its worker.
      run_eval_workers(spec, store, scenario.name, *world);
    }
    const EvalOutcome outcome = store.finish();
    const std::vector<ResultRow>& rows = outcome.rows;
    if (interrupted()) {
      std::fprintf(stderr, "fleetplay: interrupted: %zu of %zu episodes are in %s/results.csv; the same command with "
                   "--resume runs the rest\n", rows.size(), eval_tasks(spec).size(), out->c_str());
      return interrupted_exit_code();
    }
    const std::string title = scenario.name + " — " + std::to_string(scenario.taxis) + " taxis, " +
                              std::to_string(scenario.horizon) + " epochs of " +
                              std::to_string(static_cast<int>(scenario.epoch_s)) + " s, " +
                              std::to_string(spec.episodes) + " episodes, world " + *world +
                              (world_info.simulator ? " through " + (bridge->empty() ? config.sumo.bridge : *bridge) : std::string()) + ", seed " +
                              std::to_string(spec.seed);
    // The folder's whole evaluation: a run that added a policy to it tabulates all of them.
    const std::vector<ResultRow>& folder = store.folder_rows();
    const std::string table = format_table_md(folder, title) + format_fleet_table_md(read_fleet_csv(*out + "/fleet.csv"), *world);
    std::ofstream(*out + "/table.md") << table;
    std::string chart_message;
    const bool chart = write_chart(folder, *out, scenario.name + ": normalised total wait (world " + *world + ")", &chart_message);
    std::printf("%s\nwrote %s/results.csv, %s/table.md%s\n", table.c_str(), out->c_str(), out->c_str(),
                chart ? (" and " + *out + "/chart.png").c_str() : "");
    if (!chart) std::fprintf(stderr, "fleetplay: %s\n", chart_message.c_str());
    if (!outcome.failures.empty()) {
      std::fprintf(stderr, "fleetplay: %zu episode(s) failed (listed in %s/failures.csv); the table holds the %zu that "
                   "finished; `--resume` runs the failed ones again\n", outcome.failures.size(), out->c_str(), rows.size());
      return 1;
    }
    return 0;
  };
}

}  // namespace fleetplay
