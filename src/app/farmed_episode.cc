#include "app/farmed_episode.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace fleetplay {
namespace {

constexpr char kSeparator = '\x1f';  // never in a CSV line or a reason

std::vector<std::string> split_fields(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t at; (at = s.find(kSeparator, start)) != std::string::npos; start = at + 1) out.push_back(s.substr(start, at - start));
  out.push_back(s.substr(start));
  return out;
}

int threads_per_episode() {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  const int ranks_here = local ? std::max(1, std::atoi(local)) : 1;
  return std::max(1, cores / ranks_here);
}

}  // namespace

std::function<std::string(long)> farmed_episode(const Scenario& scenario, const std::string& world, const EvalSpec& spec,
                                                const EpisodeRunner& runner) {
  const std::vector<EvalTask> tasks = eval_tasks(spec);
  const int threads = threads_per_episode();
  return [&scenario, world, tasks, runner, threads, seed = spec.seed](long i) -> std::string {
    const TaskOutcome o = run_eval_task(scenario.name, world, seed, tasks.at(static_cast<size_t>(i)), runner, threads);
    if (!o.failed) {
      const EpisodeLines lines = episode_lines(scenario.graph.get(), o.row, &o.result);
      return "R" + lines.row + kSeparator + lines.requests + kSeparator + lines.switches + kSeparator + lines.fleet;
    }
    const EvalFailure& f = o.failure;
    std::string reason = f.reason;
    std::replace(reason.begin(), reason.end(), kSeparator, ' ');
    return "F" + f.demand + kSeparator + f.policy + kSeparator + std::to_string(f.episode) + kSeparator +
           std::to_string(f.seed) + kSeparator + f.scenario + kSeparator + f.world + kSeparator + reason;
  };
}

FarmedEpisode decode_farmed_episode(const std::string& bytes) {
  FarmedEpisode e;
  if (bytes.empty()) throw std::runtime_error("an empty episode outcome from a rank");
  const std::vector<std::string> f = split_fields(bytes.substr(1));
  if (bytes[0] == 'R' && f.size() == 4) {
    e.lines = {f[0], f[1], f[2], f[3]};
    return e;
  }
  if (bytes[0] == 'F' && f.size() == 7) {
    e.failed = true;
    e.failure = EvalFailure{f[4], f[5], f[0], f[1], std::stoi(f[2]), std::stoull(f[3]), f[6]};
    return e;
  }
  throw std::runtime_error("a damaged episode outcome from a rank");
}

}  // namespace fleetplay
