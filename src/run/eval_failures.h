#pragma once
// failures.csv: the episodes of an evaluation that did not finish (SUMO failed, a worker
// process died), with their seed and the reason, so that nothing is lost silently and
// `eval --resume` can run them again.
#include <cstdint>
#include <string>
#include <vector>

namespace fleetplay {

struct EvalFailure {
  std::string scenario, world, demand, policy;
  int episode = 0;
  uint64_t seed = 0;
  std::string reason;
};

// One failure at the end of `path` (the header first into an empty file); safe with
// several processes appending at once.
void append_failure(const std::string& path, const EvalFailure& failure);
// The failures in `path`; none when the file does not exist. Throws InputError on a
// malformed file.
std::vector<EvalFailure> read_failures_csv(const std::string& path);
// The whole file, replaced atomically; removed when there is no failure.
void write_failures_csv(const std::string& path, const std::vector<EvalFailure>& failures);

}  // namespace fleetplay
