#include "run/evaluation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <thread>

#include <mutex>
#include <stdexcept>

#include "policy/core_policies.h"
#include "run/episode.h"
#include "run/demand_schedule.h"
#include "run/model_world.h"
#include "run/run_episode.h"
#include "util/interrupt.h"
#include "util/progress.h"
#include "util/rng.h"
#include "util/input_error.h"
#include "util/thread_pool.h"

namespace fleetplay {

uint64_t episode_seed(uint64_t seed, int episode) {
  return mix_seed(seed, static_cast<uint64_t>(episode) + 1) >> 1;  // fits a signed 64-bit too
}

double nearest_rank_quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::nan("");
  const size_t rank = static_cast<size_t>(std::ceil(q * sorted.size()));
  return sorted[std::max<size_t>(rank, 1) - 1];
}

void fill_wait_stats(const std::vector<double>& waits_min, ResultRow& row) {
  if (waits_min.empty()) {
    row.mean_wait_min = row.p90_wait_min = 0;
    return;
  }
  std::vector<double> w(waits_min);
  std::sort(w.begin(), w.end());
  double total = 0;
  for (double x : w) total += x;
  row.mean_wait_min = total / w.size();
  row.p90_wait_min = nearest_rank_quantile(w, 0.9);
}

ResultRow make_row(const std::string& scenario, const std::string& world, const std::string& demand,
                   const std::string& policy, int episode, uint64_t seed, const EpisodeResult& r) {
  ResultRow row;
  row.scenario = scenario;
  row.world = world;
  row.demand = demand;
  row.policy = policy;
  row.episode = episode;
  row.seed = seed;
  row.requests = r.requests;
  row.served = r.served;
  row.total_wait_min = r.total_wait_min;
  fill_wait_stats(r.waits_min, row);
  row.decision_ms_mean = r.decision_ms_mean;
  row.decision_ms_max = r.decision_ms_max;
  return row;
}

std::vector<EvalTask> eval_tasks(const EvalSpec& spec) {
  std::vector<EvalTask> tasks;
  for (const auto& d : spec.demands)
    for (const auto& p : spec.policies)
      for (int e = 0; e < spec.episodes; ++e) tasks.push_back({d, p, e});
  return tasks;
}

EpisodeRunner episode_runner(const Scenario& scenario, const ScenarioConfig& config, const PolicyRegistry& registry,
                             const WorldInfo& world, const WorldSettings& settings) {
  return [&scenario, &config, &registry, &world, settings](const std::string& demand, const std::string& policy,
                                                           uint64_t seed, int threads) {
    const DemandSchedule schedule = parse_demand_schedule(demand, scenario);
    Controller c = make_controller(world, registry, policy, scenario, config, settings, [&](const World& w) {
      return policy_env(scenario, w, schedule.first(), threads);
    });
    EpisodeOptions options;
    options.seed = seed;
    return run_episode(*c.world, *c.policy, draw_for(world, scenario, schedule, seed), options);
  };
}

long task_index(const EvalSpec& spec, const std::string& demand, const std::string& policy, int episode) {
  const auto d = std::find(spec.demands.begin(), spec.demands.end(), demand);
  const auto p = std::find(spec.policies.begin(), spec.policies.end(), policy);
  if (d == spec.demands.end() || p == spec.policies.end() || episode < 0 || episode >= spec.episodes) return -1;
  return ((d - spec.demands.begin()) * static_cast<long>(spec.policies.size()) + (p - spec.policies.begin())) *
             spec.episodes + episode;
}

TaskOutcome run_eval_task(const std::string& scenario_name, const std::string& world, uint64_t spec_seed,
                          const EvalTask& t, const EpisodeRunner& runner, int policy_threads) {
  TaskOutcome o;
  const uint64_t seed = episode_seed(spec_seed, t.episode);
  try {
    o.result = runner(t.demand, t.policy, seed, policy_threads);
    o.row = make_row(scenario_name, world, t.demand, t.policy, t.episode, seed, o.result);
  } catch (const InputError&) {
    throw;
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    o.failed = true;
    o.failure = EvalFailure{scenario_name, world, t.demand, t.policy, t.episode, seed, e.what()};
  }
  return o;
}

EvalOutcome run_evaluation(const std::string& scenario_name, const std::string& world, const EvalSpec& spec,
                           const EpisodeRunner& runner, const EvalExecution& execution) {
  const std::vector<EvalTask> all = eval_tasks(spec);
  std::vector<size_t> mine;
  for (size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % execution.shards) == execution.shard && !execution.skip.count(i)) mine.push_back(i);
  std::vector<ResultRow> rows(mine.size());
  std::vector<char> done(mine.size(), 0);
  EvalOutcome outcome;
  const int threads = std::max(1, std::min<int>(execution.threads, static_cast<int>(mine.size())));
  // The cores not running episodes go to the policies' own threads.
  const int policy_threads =
      std::max(1, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) / std::max(1, spec.jobs));
  Progress progress("eval", static_cast<int>(mine.size()), spec.progress);
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr input_error;
  std::mutex mutex;  // the outcome, the callbacks
  ThreadPool pool(threads);
  pool.run_on_all([&](int) {
    for (size_t i; !stop && !interrupted() && (i = next.fetch_add(1)) < mine.size();) {
      try {
        const TaskOutcome o = run_eval_task(scenario_name, world, spec.seed, all[mine[i]], runner, policy_threads);
        std::lock_guard<std::mutex> lock(mutex);
        if (o.failed) {
          outcome.failures.push_back(o.failure);
          if (execution.on_failure) execution.on_failure(o.failure);
        } else {
          rows[i] = o.row;
          done[i] = 1;
          if (execution.on_row) execution.on_row(o.row, o.result);
        }
      } catch (const InputError&) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!input_error) input_error = std::current_exception();
        stop = true;
      } catch (const Interrupted&) {
        break;  // not a failure: the episode runs again on --resume
      }
      progress.tick();
    }
  });
  progress.finish();
  if (input_error) std::rethrow_exception(input_error);
  for (size_t i = 0; i < mine.size(); ++i)
    if (done[i]) outcome.rows.push_back(rows[i]);
  std::sort(outcome.failures.begin(), outcome.failures.end(), [&](const EvalFailure& a, const EvalFailure& b) {
    return task_index(spec, a.demand, a.policy, a.episode) < task_index(spec, b.demand, b.policy, b.episode);
  });
  return outcome;
}

std::vector<ResultRow> run_model_evaluation(const Scenario& scenario, const EvalSpec& spec,
                                            const PolicyRegistry* registry) {
  const PolicyRegistry& r = registry ? *registry : core_policies();
  r.check(spec.policies);
  for (const auto& d : spec.demands) scenario.demand(d);  // unknown level: fail before work
  EvalExecution execution;
  execution.threads = spec.jobs;
  static const WorldInfo model = model_world_info();
  const ScenarioConfig config;  // the model world reads none of it
  const EpisodeRunner runner = episode_runner(scenario, config, r, model, WorldSettings());
  EvalOutcome outcome = run_evaluation(scenario.name, "model", spec, runner, execution);
  if (!outcome.failures.empty())
    throw std::runtime_error("episode " + std::to_string(outcome.failures[0].episode) + " of " +
                             outcome.failures[0].policy + " failed: " + outcome.failures[0].reason);
  return outcome.rows;
}

}  // namespace fleetplay
