#pragma once
// results.csv and table.md (docs/files.md): the paper's min-max normalised form,
// (J - min) / (max - min) over the evaluated policies per demand level, with the raw
// min/max of the mean total wait in minutes.
#include <string>
#include <vector>

#include "run/evaluation.h"

namespace fleetplay {

extern const char* const kResultsHeader;

// The whole file, replaced atomically (written beside, then renamed).
void write_results_csv(const std::string& path, const std::vector<ResultRow>& rows);
// One row at the end (the header first into an empty file), as an episode finishes; safe
// with several processes appending to the same file.
void append_results_row(const std::string& path, const ResultRow& row);
std::string format_results_row(const ResultRow& row);
// One line of results.csv (no newline); `path` and `line_no` for the error.
ResultRow parse_results_row(const std::string& line, const std::string& path, long line_no);
// Appends `line` with a single write to a file opened for appending.
void append_line(const std::string& path, const std::string& line);
// Reads a results.csv written by write_results_csv (for re-tabulating and charts).
std::vector<ResultRow> read_results_csv(const std::string& path);

struct PolicySummary {
  std::string demand, policy;
  int episodes = 0;
  double mean_total_wait_min = 0, stderr_total_wait_min = 0;
  double mean_requests = 0, mean_served = 0, mean_wait_min = 0, p90_wait_min = 0;
  double decision_ms_mean = 0, decision_ms_max = 0;
  double normalised = 0;  // NaN when fewer than two policies differ
};

// Summaries in the order policies x demands first appear in `rows`.
std::vector<PolicySummary> summarise(const std::vector<ResultRow>& rows);
// The Markdown table (also printed by `eval`). `title` heads it.
std::string format_table_md(const std::vector<ResultRow>& rows, const std::string& title);

}  // namespace fleetplay
