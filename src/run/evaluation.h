#pragma once
// Batch evaluation (the paper's tables): every (demand, policy, episode) in one world,
// spread over threads (world model) or worker processes (world sumo, see cmd_eval). Each task's randomness comes from its episode seed
// alone and results are stored by task index, so the output is identical for any number
// of jobs.
#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "run/episode.h"
#include "run/eval_failures.h"
#include "scenario/scenario.h"

namespace fleetplay {

// One row of results.csv (docs/files.md).
struct ResultRow {
  std::string scenario, world, demand, policy;
  int episode = 0;
  uint64_t seed = 0;
  int requests = 0, served = 0;
  double total_wait_min = 0, mean_wait_min = 0, p90_wait_min = 0;
  double decision_ms_mean = 0, decision_ms_max = 0;
};

struct EvalSpec {
  std::vector<std::string> policies, demands;
  int episodes = 50;
  int jobs = 1;
  uint64_t seed = 1;
  bool progress = false;
};

// The seed of episode e: the same for every policy and demand level.
uint64_t episode_seed(uint64_t seed, int episode);

class PolicyRegistry;
struct ScenarioConfig;
struct WorldInfo;
struct WorldSettings;
// One episode of some world: (demand level, policy, seed, thread budget) -> result.
using EpisodeRunner = std::function<EpisodeResult(const std::string& demand, const std::string& policy,
                                                  uint64_t seed, int threads)>;
// Episodes of `scenario` in `world` (a fresh one each, built from `config` and `settings`),
// policies from `registry` or the world's own dispatchers. Holds references to all but
// `settings`.
EpisodeRunner episode_runner(const Scenario& scenario, const ScenarioConfig& config, const PolicyRegistry& registry,
                             const WorldInfo& world, const WorldSettings& settings);

struct EvalTask {
  std::string demand, policy;
  int episode;
};
// The tasks of an evaluation in their fixed order (demand, policy, episode).
std::vector<EvalTask> eval_tasks(const EvalSpec& spec);

// Which tasks this process runs and how: the tasks with index % shards == shard, except
// those in `skip` (done already), on `threads` threads (1 for worlds that are not
// thread-safe: libsumo holds one simulation per process).
struct EvalExecution {
  int shard = 0, shards = 1;
  int threads = 1;
  std::set<size_t> skip;  // task indices
  // Called as each episode finishes (its row and what the world measured) or fails, one
  // call at a time.
  std::function<void(const ResultRow&, const EpisodeResult&)> on_row;
  std::function<void(const EvalFailure&)> on_failure;
};
struct EvalOutcome {
  std::vector<ResultRow> rows;  // in task order
  std::vector<EvalFailure> failures;
};
// An episode that throws is a failure with its reason and the others go on, except for bad
// input (InputError: a missing file fails every episode alike), which stops the evaluation.
// One task of an evaluation on any thread or process: its row and result, or the reason it
// failed. Bad input (InputError) and an interrupt propagate: they stop the evaluation.
struct TaskOutcome {
  bool failed = false;
  ResultRow row;
  EpisodeResult result;
  EvalFailure failure;
};
TaskOutcome run_eval_task(const std::string& scenario_name, const std::string& world, uint64_t spec_seed,
                          const EvalTask& task, const EpisodeRunner& runner, int policy_threads);

EvalOutcome run_evaluation(const std::string& scenario_name, const std::string& world, const EvalSpec& spec,
                           const EpisodeRunner& runner, const EvalExecution& execution);
// Index of each task in eval_tasks(spec) by (demand, policy, episode); -1 if not a task.
long task_index(const EvalSpec& spec, const std::string& demand, const std::string& policy, int episode);
// The model world over threads (spec.jobs), policies of the core registry unless given.
// Throws the first failure's reason as an error (tests, tools that want all or nothing).
std::vector<ResultRow> run_model_evaluation(const Scenario& scenario, const EvalSpec& spec,
                                            const PolicyRegistry* registry = nullptr);

// The q-quantile of sorted values by the nearest-rank rule (results.csv's p90); NaN when empty.
double nearest_rank_quantile(const std::vector<double>& sorted, double q);
// Per-request wait statistics (minutes) into a row.
void fill_wait_stats(const std::vector<double>& waits_min, ResultRow& row);
// The results.csv row of one episode.
ResultRow make_row(const std::string& scenario, const std::string& world, const std::string& demand,
                   const std::string& policy, int episode, uint64_t seed, const EpisodeResult& result);

}  // namespace fleetplay
