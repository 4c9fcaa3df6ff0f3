#include "run/eval_store.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "run/fleet_writer.h"
#include "run/requests_writer.h"
#include "run/results_writer.h"
#include "run/switches_writer.h"
#include "util/input_error.h"

namespace fleetplay {
namespace fs = std::filesystem;

EvalStore::EvalStore(std::string dir, std::string scenario, std::string world, EvalSpec spec, bool resume, bool worker,
                     const StreetGraph* graph)
    : dir_(std::move(dir)), scenario_(std::move(scenario)), world_(std::move(world)), graph_(graph), spec_(std::move(spec)) {
  fs::create_directories(dir_);
  results_ = dir_ + "/results.csv";
  failures_ = dir_ + "/failures.csv";
  requests_ = dir_ + "/requests.csv";
  switches_ = dir_ + "/switches.csv";
  fleet_ = dir_ + "/fleet.csv";
  if (!resume && !worker) {
    fs::remove(switches_);
    fs::remove(fleet_);
    fs::remove(results_);
    fs::remove(failures_);
    fs::remove(requests_);
    return;
  }
  if (!worker) fs::remove(failures_);  // the old failures run again
  reload();
  for (const ResultRow& r : rows_) {
    const long i = index_of(r.demand, r.policy, r.episode);
    if (i < 0) continue;
    if (r.scenario != scenario_ || r.world != world_ || r.seed != episode_seed(spec_.seed, r.episode))
      throw InputError(results_, 0, "holds episode " + std::to_string(r.episode) + " of " + r.policy + " at " +
                                        r.demand + " from another evaluation (scenario " + r.scenario + ", world " +
                                        r.world + ", seed " + std::to_string(r.seed) +
                                        "): resume with the same options, or write to another --out");
  }
}

void EvalStore::reload() {
  rows_ = fs::exists(results_) && fs::file_size(results_) > 0 ? read_results_csv(results_) : std::vector<ResultRow>();
  failed_ = read_failures_csv(failures_);
  done_.clear();
  failed_tasks_.clear();
  for (const ResultRow& r : rows_) {
    const long i = index_of(r.demand, r.policy, r.episode);
    if (i >= 0 && r.scenario == scenario_ && r.world == world_) done_.insert(static_cast<size_t>(i));
  }
  for (const EvalFailure& f : failed_) {
    const long i = index_of(f.demand, f.policy, f.episode);
    if (i >= 0) failed_tasks_.insert(static_cast<size_t>(i));
  }
}

std::set<size_t> EvalStore::settled() const {
  std::set<size_t> s = done_;
  s.insert(failed_tasks_.begin(), failed_tasks_.end());
  return s;
}

EpisodeLines episode_lines(const StreetGraph* graph, const ResultRow& row, const EpisodeResult* result) {
  EpisodeLines lines;
  lines.row = format_results_row(row);
  if (graph && result) lines.requests = format_request_rows(*graph, row.demand, row.policy, row.episode, result->request_log);
  if (result && !result->switches.empty())
    lines.switches = format_switch_rows(row.demand, row.policy, row.episode, result->switches);
  if (result) lines.fleet = format_fleet_row(row.demand, row.policy, row.episode, row.world, *result);
  return lines;
}

void EvalStore::add(const ResultRow& row, const EpisodeResult* result) { add(episode_lines(graph_, row, result)); }

void EvalStore::add(const EpisodeLines& lines) {
  auto append_with_header = [](const std::string& path, const char* header, const std::string& text) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0 || st.st_size == 0) append_line(path, std::string(header) + "\n");
    append_line(path, text);
  };
  if (graph_ && !lines.requests.empty()) append_with_header(requests_, kRequestsHeader, lines.requests);
  if (!lines.switches.empty()) append_with_header(switches_, kSwitchesHeader, lines.switches);
  if (!lines.fleet.empty()) append_with_header(fleet_, kFleetHeader, lines.fleet);
  append_with_header(results_, kResultsHeader, lines.row);
  const ResultRow row = parse_results_row(lines.row.substr(0, lines.row.find('\n')), results_, 0);
  rows_.push_back(row);
  const long i = index_of(row.demand, row.policy, row.episode);
  if (i >= 0) done_.insert(static_cast<size_t>(i));
}

void EvalStore::add(const EvalFailure& failure) {
  append_failure(failures_, failure);
  failed_.push_back(failure);
  const long i = index_of(failure.demand, failure.policy, failure.episode);
  if (i >= 0) failed_tasks_.insert(static_cast<size_t>(i));
}

EvalOutcome EvalStore::finish() {
  reload();
  const size_t tasks = eval_tasks(spec_).size();
  std::vector<const ResultRow*> by_task(tasks, nullptr);
  std::vector<ResultRow> others;
  for (const ResultRow& r : rows_) {
    const long i = index_of(r.demand, r.policy, r.episode);
    if (i >= 0 && r.scenario == scenario_ && r.world == world_) {
      if (!by_task[i]) by_task[i] = &r;  // a row twice (a resumed worker): the first counts
    } else {
      others.push_back(r);
    }
  }
  EvalOutcome outcome;
  for (const ResultRow* r : by_task)
    if (r) outcome.rows.push_back(*r);
  std::vector<ResultRow> all = outcome.rows;
  all.insert(all.end(), others.begin(), others.end());
  write_results_csv(results_, all);
  folder_rows_ = outcome.rows;
  for (const ResultRow& r : others)
    if (r.scenario == scenario_ && r.world == world_ && r.seed == episode_seed(spec_.seed, r.episode))
      folder_rows_.push_back(r);
  if (graph_) finish_episode_rows(requests_, kRequestsHeader, by_task);
  finish_episode_rows(switches_, kSwitchesHeader, by_task);
  finish_episode_rows(fleet_, kFleetHeader, by_task);
  std::set<long> reported;
  for (const EvalFailure& f : failed_) {
    const long i = index_of(f.demand, f.policy, f.episode);
    if (i >= 0 && !by_task[i] && reported.insert(i).second) outcome.failures.push_back(f);
  }
  std::sort(outcome.failures.begin(), outcome.failures.end(), [&](const EvalFailure& a, const EvalFailure& b) {
    return index_of(a.demand, a.policy, a.episode) < index_of(b.demand, b.policy, b.episode);
  });
  write_failures_csv(failures_, outcome.failures);
  return outcome;
}

// requests.csv and switches.csv in task order (as the episodes finished, they came in any
// order), one block per episode with a row; rows of an episode that ran twice (a kill
// between its rows there and its results row) kept once, by their 4th field (the request id,
// the switch's epoch). Rows of episodes outside this evaluation (an earlier run into the
// folder with other policies or levels) follow, as they were.
void EvalStore::finish_episode_rows(const std::string& path, const char* header,
                                    const std::vector<const ResultRow*>& by_task) {
  std::ifstream in(path);
  if (!in) return;
  std::vector<std::vector<std::string>> lines(by_task.size());
  std::vector<std::set<std::string>> seen(by_task.size());
  std::vector<std::string> others;
  std::set<std::string> others_seen;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    // demand,policy,episode,KEY,...
    size_t comma[4], at = 0;
    bool ok = true;
    for (int k = 0; k < 4 && ok; ++k) {
      comma[k] = line.find(',', at);
      ok = comma[k] != std::string::npos;
      at = comma[k] + 1;
    }
    if (!ok) continue;
    const std::string demand = line.substr(0, comma[0]);
    const std::string policy = line.substr(comma[0] + 1, comma[1] - comma[0] - 1);
    const int episode = std::atoi(line.substr(comma[1] + 1, comma[2] - comma[1] - 1).c_str());
    const std::string key = line.substr(comma[2] + 1, comma[3] - comma[2] - 1);
    const long i = index_of(demand, policy, episode);
    if (i < 0) {
      if (others_seen.insert(line.substr(0, comma[3])).second) others.push_back(line);
      continue;
    }
    if (!by_task[i] || !seen[i].insert(key).second) continue;
    lines[i].push_back(line);
  }
  in.close();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << header << '\n';
    for (const auto& block : lines)
      for (const auto& l : block) out << l << '\n';
    for (const auto& l : others) out << l << '\n';
    out.flush();  // a full disk shows here, not in the destructor
    if (!out) throw InputError(path, 0, "error while writing the rows");
  }
  fs::rename(tmp, path);
}

}  // namespace fleetplay
