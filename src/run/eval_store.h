#pragma once
// An evaluation's output folder as it fills: results.csv gets each episode's row as the
// episode finishes (requests.csv its requests, when a graph is given to name them) and
// failures.csv each failed episode, appended by whichever process ran
// it, so a killed evaluation leaves every finished row (switches.csv: an adaptive policy's
// model switches, the same way). With `resume` the rows already
// there are kept and only the rest is run; at the end both files are rewritten in task
// order.
#include <set>
#include <string>
#include <vector>

#include "graph/street_graph.h"
#include "run/episode.h"
#include "run/evaluation.h"

namespace fleetplay {

// One finished episode as the lines it adds to the folder's files (results.csv's row with
// its newline, requests.csv's and switches.csv's rows): what a process that ran the episode
// hands to the one that writes.
struct EpisodeLines {
  std::string row, requests, switches, fleet;
};
// requests.csv's rows only with a graph to name the junctions.
EpisodeLines episode_lines(const StreetGraph* graph, const ResultRow& row, const EpisodeResult* result);

class EvalStore {
 public:
  // Fresh: empties the folder's results.csv and failures.csv. Resume: keeps the rows that
  // belong to this evaluation (throws InputError when results.csv holds one of its
  // episodes with another seed, scenario or world) and drops the old failures (they run
  // again). `worker`: a process of an evaluation already set up, which only appends and
  // also skips the failures recorded so far.
  EvalStore(std::string dir, std::string scenario, std::string world, EvalSpec spec, bool resume, bool worker = false,
            const StreetGraph* graph = nullptr);

  const std::string& results_path() const { return results_; }
  const std::string& failures_path() const { return failures_; }
  // Task indices with a row, and with a row or a failure.
  const std::set<size_t>& done() const { return done_; }
  std::set<size_t> settled() const;

  // The episode's requests first, then its row: a kill in between leaves no row, so the
  // episode runs again on resume (its first request rows are then dropped as duplicates).
  void add(const ResultRow& row, const EpisodeResult* result = nullptr);
  void add(const EpisodeLines& lines);
  void add(const EvalFailure& failure);
  // Re-reads what every process has appended.
  void reload();
  // Rewrites results.csv (this evaluation's rows in task order, then any others that were
  // there), requests.csv and switches.csv (the same order; the other rows' blocks kept) and
  // failures.csv; returns this evaluation's rows and failures.
  EvalOutcome finish();
  // After finish: what the folder's table shows: this evaluation's rows, then those of
  // earlier runs into the folder that extend it (another policy or level of the same
  // scenario, world and episode seeds, e.g. `eval --policies P --resume` beside others).
  const std::vector<ResultRow>& folder_rows() const { return folder_rows_; }

 private:
  long index_of(const std::string& demand, const std::string& policy, int episode) const {
    return task_index(spec_, demand, policy, episode);
  }
  void finish_episode_rows(const std::string& path, const char* header, const std::vector<const ResultRow*>& by_task);
  std::string dir_, scenario_, world_, results_, failures_, requests_, switches_, fleet_;
  const StreetGraph* graph_;
  EvalSpec spec_;
  std::vector<ResultRow> rows_;  // as read
  std::vector<ResultRow> folder_rows_;
  std::vector<EvalFailure> failed_;
  std::set<size_t> done_, failed_tasks_;
};

}  // namespace fleetplay
