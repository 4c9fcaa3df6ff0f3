#include "run/evaluation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <thread>

#include "run/episode.h"
#include <stdexcept>
#include "util/progress.h"
#include "util/rng.h"

namespace fleetplay {

uint64_t episode_seed(uint64_t seed, int episode) {
  return mix_seed(seed, static_cast<uint64_t>(episode) + 1) >> 1;  // fits a signed 64-bit too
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
  const size_t rank = static_cast<size_t>(std::ceil(0.9 * w.size()));  // nearest rank
  row.p90_wait_min = w[std::max<size_t>(rank, 1) - 1];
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

std::vector<ResultRow> run_evaluation_serial(const std::string& scenario_name, const std::string& world,
                                             const EvalSpec& spec, const EpisodeRunner& runner, int shard, int shards) {
  const std::vector<EvalTask> tasks = eval_tasks(spec);
  int mine = 0;
  for (size_t i = 0; i < tasks.size(); ++i) mine += static_cast<int>(i % shards) == shard;
  Progress progress("eval", mine, spec.progress);
  std::vector<ResultRow> rows;
  for (size_t i = 0; i < tasks.size(); ++i) {
    if (static_cast<int>(i % shards) != shard) continue;
    const EvalTask& t = tasks[i];
    const uint64_t seed = episode_seed(spec.seed, t.episode);
    const int threads = std::max(1u, std::thread::hardware_concurrency()) / std::max(1, spec.jobs);
    rows.push_back(make_row(scenario_name, world, t.demand, t.policy, t.episode, seed,
                            runner(t.demand, t.policy, seed, std::max(1, threads))));
    progress.tick();
  }
  progress.finish();
  return rows;
}

std::vector<ResultRow> merge_shards(const EvalSpec& spec, const std::vector<ResultRow>& rows) {
  std::vector<ResultRow> out;
  for (const EvalTask& t : eval_tasks(spec)) {
    const auto it = std::find_if(rows.begin(), rows.end(), [&](const ResultRow& r) {
      return r.demand == t.demand && r.policy == t.policy && r.episode == t.episode;
    });
    if (it == rows.end())
      throw std::runtime_error("a worker lost episode " + std::to_string(t.episode) + " of " + t.policy + " at " + t.demand);
    out.push_back(*it);
  }
  return out;
}

std::vector<ResultRow> run_evaluation(const Scenario& scenario, const EvalSpec& spec) {
  const std::vector<EvalTask> tasks = eval_tasks(spec);
  for (const auto& d : spec.demands) scenario.demand(d);  // unknown level: fail before work

  std::vector<ResultRow> rows(tasks.size());
  const int jobs = std::max(1, std::min<int>(spec.jobs, static_cast<int>(tasks.size())));
  const int hw = std::max(1u, std::thread::hardware_concurrency());
  const int policy_threads = std::max(1, hw / jobs);
  Progress progress("eval", static_cast<int>(tasks.size()), spec.progress);
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (size_t i; !failed && (i = next.fetch_add(1)) < tasks.size();) {
      try {
        const EvalTask& t = tasks[i];
        const uint64_t seed = episode_seed(spec.seed, t.episode);
        const EpisodeResult r = run_model_episode(scenario, scenario.demand(t.demand), t.policy, seed, policy_threads);
        rows[i] = make_row(scenario.name, "model", t.demand, t.policy, t.episode, seed, r);
        progress.tick();
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  progress.finish();
  if (error) std::rethrow_exception(error);
  return rows;
}

}  // namespace fleetplay
