#pragma once
// One evaluation episode as a job of a JobFarm (mpirun): run on any rank, its outcome (the
// lines it adds to the output files, or why it failed) travels to rank 0 as bytes.
#include <functional>
#include <string>

#include "run/eval_failures.h"
#include "run/eval_store.h"
#include "run/evaluation.h"
#include "scenario/scenario.h"

namespace fleetplay {

struct FarmedEpisode {
  bool failed = false;
  EpisodeLines lines;   // when it ran
  EvalFailure failure;  // when it failed
};

// The work of task index i of eval_tasks(spec). A failing episode is an outcome, not an
// error; bad input (InputError) and an interrupt stop the farm. Each episode's policy gets
// the cores of this machine shared among its ranks (OMPI_COMM_WORLD_LOCAL_SIZE; else all).
std::function<std::string(long)> farmed_episode(const Scenario& scenario, const std::string& world, const EvalSpec& spec,
                                                const EpisodeRunner& runner);
FarmedEpisode decode_farmed_episode(const std::string& bytes);

}  // namespace fleetplay
