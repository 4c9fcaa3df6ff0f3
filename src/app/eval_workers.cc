#include "app/eval_workers.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "app/commands.h"
#include "util/input_error.h"
#include "util/interrupt.h"
#include "util/progress.h"
#include "util/subprocess.h"
#include "util/temporary_folder.h"

namespace fleetplay {
namespace {

// A worker's temporary files (SUMO's outputs) go under `tmpdir`: the folder of this
// evaluation, removed when it ends, with what a killed worker could not remove itself.
int start_worker(int shard, int shards, const std::string& tmpdir) {
  std::vector<std::string> argv = {self_executable()};
  argv.insert(argv.end(), command_line().begin() + 1, command_line().end());
  argv.insert(argv.end(), {"--shard", std::to_string(shard) + "/" + std::to_string(shards)});
  const int pid = spawn_subprocess(argv, {"TMPDIR=" + tmpdir});
  if (pid < 0) throw std::runtime_error("cannot start a worker process (" + argv[0] + ")");
  return pid;
}

// The first task of `shard` with neither a row nor a failure: the one a dead worker was on.
long first_unsettled(const EvalSpec& spec, const EvalStore& store, int shard, int shards) {
  const std::set<size_t> settled = store.settled();
  const size_t tasks = eval_tasks(spec).size();
  for (size_t i = static_cast<size_t>(shard); i < tasks; i += shards)
    if (!settled.count(i)) return static_cast<long>(i);
  return -1;
}

}  // namespace

void run_eval_workers(const EvalSpec& spec, EvalStore& store, const std::string& scenario_name, const std::string& world) {
  const int shards = std::max(1, spec.jobs);
  const std::vector<EvalTask> tasks = eval_tasks(spec);
  const TemporaryFolder scratch("fleetplay-eval");
  std::vector<int> pids(shards);
  for (int i = 0; i < shards; ++i) {
    try {
      pids[i] = start_worker(i, shards, scratch.path());
    } catch (...) {
      // Stop the workers already running before their scratch folder goes: each finishes the
      // epoch it is in and exits, and what they finished is on disk for a resumed run.
      for (int j = 0; j < i; ++j) {
        kill(pids[j], SIGTERM);
        wait_subprocess(pids[j]);
      }
      throw;
    }
  }
  Progress progress("eval workers", shards, spec.progress);
  bool bad_input = false;
  for (int i = 0; i < shards; ++i) {
    for (;;) {
      int code = 0;
      bool ended = false;
      while (!(ended = poll_subprocess(pids[i], &code)) && !interrupted()) usleep(50000);
      if (interrupted()) {
        // Each worker finishes the epoch it is in and exits; what they finished is on disk.
        for (int j = ended ? i + 1 : i; j < shards; ++j) {
          kill(pids[j], SIGTERM);
          wait_subprocess(pids[j]);
        }
        progress.finish();
        return;
      }
      if (code == 0) break;
      if (code == 2) {  // bad input: every episode would fail alike
        bad_input = true;
        break;
      }
      store.reload();
      const long crashed = first_unsettled(spec, store, i, shards);
      if (crashed < 0) break;
      const EvalTask& t = tasks[crashed];
      const std::string how = code < 0 ? "was killed by a signal" : "exited with code " + std::to_string(code);
      std::fprintf(stderr, "fleetplay: worker %d/%d %s during episode %d of %s at %s; going on with the rest\n", i,
                   shards, how.c_str(), t.episode, t.policy.c_str(), t.demand.c_str());
      store.add(EvalFailure{scenario_name, world, t.demand, t.policy, t.episode, episode_seed(spec.seed, t.episode),
                            "the worker process running it " + how});
      if (first_unsettled(spec, store, i, shards) < 0) break;
      try {
        pids[i] = start_worker(i, shards, scratch.path());
      } catch (const std::exception& e) {
        // The rest of this share cannot run: each of its episodes is a failure, not lost.
        for (long t; (t = first_unsettled(spec, store, i, shards)) >= 0;)
          store.add(EvalFailure{scenario_name, world, tasks[t].demand, tasks[t].policy, tasks[t].episode,
                                episode_seed(spec.seed, tasks[t].episode), e.what()});
        break;
      }
    }
    progress.tick();
  }
  progress.finish();
  if (bad_input) throw InputError("a worker process stopped on bad input; see its message above");
}

}  // namespace fleetplay
