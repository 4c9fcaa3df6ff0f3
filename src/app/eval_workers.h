#pragma once
// An evaluation in worker processes, for a world whose episodes cannot share one (libsumo
// holds one simulation per process), and so that a simulator that crashes takes only its
// worker with it. Each worker is this program re-executed with --shard i/J; it appends its
// rows to the evaluation's folder as episodes finish. A worker that dies is recorded as the
// failure of the episode it was running and started again for the rest of its share.
#include <string>

#include "run/eval_store.h"

namespace fleetplay {

// Runs the tasks of `spec` not settled in `store` on spec.jobs workers. Throws InputError
// when a worker stops on bad input (its message is above).
void run_eval_workers(const EvalSpec& spec, EvalStore& store, const std::string& scenario_name,
                      const std::string& world);

}  // namespace fleetplay
