#include "run/results_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "util/csv_fields.h"
#include "util/input_error.h"

namespace fleetplay {

const char* const kResultsHeader =
    "scenario,world,demand,policy,episode,seed,requests,served,total_wait_min,mean_wait_min,"
    "p90_wait_min,decision_ms_mean,decision_ms_max";

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string display_level(const std::string& level) {
  if (level == "low") return "Low (L)";
  if (level == "medium") return "Medium (M)";
  if (level == "high") return "High (H)";
  return level;
}

}  // namespace

std::string format_results_row(const ResultRow& r) {
  std::ostringstream out;
  out << r.scenario << ',' << r.world << ',' << r.demand << ',' << r.policy << ',' << r.episode << ',' << r.seed
      << ',' << r.requests << ',' << r.served << ',' << fixed(r.total_wait_min, 4) << ',' << fixed(r.mean_wait_min, 4)
      << ',' << fixed(r.p90_wait_min, 4) << ',' << fixed(r.decision_ms_mean, 4) << ',' << fixed(r.decision_ms_max, 4)
      << '\n';
  return out.str();
}

void write_results_csv(const std::string& path, const std::vector<ResultRow>& rows) {
  // Written beside and renamed over: a reader (or a kill) never sees half a file.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(path, 0, "cannot write results");
    out << kResultsHeader << '\n';
    for (const auto& r : rows) out << format_results_row(r);
    out.flush();  // a full disk shows here, not in the destructor
    if (!out) throw InputError(path, 0, "error while writing results");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InputError(path, 0, "cannot write results");
}

void append_line(const std::string& path, const std::string& line) {
  // One write() on a descriptor opened with O_APPEND: lines of several processes appending
  // to the same file at once never interleave.
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) throw InputError(path, 0, std::string("cannot append to the file: ") + std::strerror(errno));
  const ssize_t n = ::write(fd, line.data(), line.size());
  const int write_error = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(line.size()))
    throw InputError(path, 0, std::string("error while appending: ") + (n < 0 ? std::strerror(write_error) : "short write"));
}

void append_results_row(const std::string& path, const ResultRow& row) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || st.st_size == 0) append_line(path, std::string(kResultsHeader) + "\n");
  append_line(path, format_results_row(row));
}

ResultRow parse_results_row(const std::string& line, const std::string& path, long line_no) {
  const std::vector<std::string> f = csv_fields(line);
  if (f.size() != 13) throw InputError(path, line_no, "expected 13 fields, got " + std::to_string(f.size()));
  try {
    ResultRow r;
    r.scenario = f[0], r.world = f[1], r.demand = f[2], r.policy = f[3];
    r.episode = std::stoi(f[4]);
    r.seed = std::stoull(f[5]);
    r.requests = std::stoi(f[6]);
    r.served = std::stoi(f[7]);
    r.total_wait_min = std::stod(f[8]);
    r.mean_wait_min = std::stod(f[9]);
    r.p90_wait_min = std::stod(f[10]);
    r.decision_ms_mean = std::stod(f[11]);
    r.decision_ms_max = std::stod(f[12]);
    return r;
  } catch (const std::exception&) {
    throw InputError(path, line_no, "expected numbers in fields 5 to 13");
  }
}

std::vector<ResultRow> read_results_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open results");
  std::string line;
  long line_no = 1;
  if (!std::getline(in, line) || line != kResultsHeader)
    throw InputError(path, 1, std::string("expected the header '") + kResultsHeader + "'");
  std::vector<ResultRow> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    rows.push_back(parse_results_row(line, path, line_no));
  }
  return rows;
}

std::vector<PolicySummary> summarise(const std::vector<ResultRow>& rows) {
  std::vector<PolicySummary> out;
  std::map<std::pair<std::string, std::string>, size_t> index;
  for (const auto& r : rows) {
    const auto key = std::make_pair(r.demand, r.policy);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, out.size()).first;
      PolicySummary s;
      s.demand = r.demand;
      s.policy = r.policy;
      out.push_back(s);
    }
    PolicySummary& s = out[it->second];
    ++s.episodes;
    s.mean_total_wait_min += r.total_wait_min;
    s.stderr_total_wait_min += r.total_wait_min * r.total_wait_min;
    s.mean_requests += r.requests;
    s.mean_served += r.served;
    s.mean_wait_min += r.mean_wait_min;
    s.p90_wait_min += r.p90_wait_min;
    s.decision_ms_mean += r.decision_ms_mean;
    s.decision_ms_max = std::max(s.decision_ms_max, r.decision_ms_max);
  }
  for (auto& s : out) {
    const double n = s.episodes;
    s.mean_total_wait_min /= n;
    const double var = n > 1 ? (s.stderr_total_wait_min - n * s.mean_total_wait_min * s.mean_total_wait_min) / (n - 1) : 0;
    s.stderr_total_wait_min = std::sqrt(std::max(0.0, var) / n);
    s.mean_requests /= n;
    s.mean_served /= n;
    s.mean_wait_min /= n;
    s.p90_wait_min /= n;
    s.decision_ms_mean /= n;
  }
  // Min-max normalisation per demand level.
  std::map<std::string, std::pair<double, double>> range;
  for (const auto& s : out) {
    auto [it, fresh] = range.emplace(s.demand, std::make_pair(s.mean_total_wait_min, s.mean_total_wait_min));
    if (!fresh) {
      it->second.first = std::min(it->second.first, s.mean_total_wait_min);
      it->second.second = std::max(it->second.second, s.mean_total_wait_min);
    }
  }
  for (auto& s : out) {
    const auto [lo, hi] = range[s.demand];
    s.normalised = hi > lo ? (s.mean_total_wait_min - lo) / (hi - lo) : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

std::string format_table_md(const std::vector<ResultRow>& rows, const std::string& title) {
  const std::vector<PolicySummary> sums = summarise(rows);
  std::vector<std::string> demands, policies;
  for (const auto& s : sums) {
    if (std::find(demands.begin(), demands.end(), s.demand) == demands.end()) demands.push_back(s.demand);
    if (std::find(policies.begin(), policies.end(), s.policy) == policies.end()) policies.push_back(s.policy);
  }
  auto find = [&](const std::string& d, const std::string& p) -> const PolicySummary* {
    for (const auto& s : sums)
      if (s.demand == d && s.policy == p) return &s;
    return nullptr;
  };
  std::ostringstream md;
  md << "# " << title << "\n\n";
  md << "Normalised wait time, (J - min) / (max - min) over the policies below, J the mean total "
        "wait per episode (the paper's Table I form).\n\n";
  md << "| Policy |";
  for (const auto& d : demands) md << ' ' << display_level(d) << " |";
  md << "\n|---|";
  for (size_t i = 0; i < demands.size(); ++i) md << "---|";
  md << '\n';
  for (const auto& p : policies) {
    md << "| " << p << " |";
    for (const auto& d : demands) {
      const PolicySummary* s = find(d, p);
      md << ' ' << (!s ? "" : std::isnan(s->normalised) ? "n/a" : fixed(s->normalised, 2)) << " |";
    }
    md << '\n';
  }
  md << "| Min/Max for normalisation (minutes) |";
  for (const auto& d : demands) {
    double lo = 1e300, hi = -1e300;
    for (const auto& s : sums)
      if (s.demand == d) lo = std::min(lo, s.mean_total_wait_min), hi = std::max(hi, s.mean_total_wait_min);
    md << ' ' << fixed(lo, 1) << " / " << fixed(hi, 1) << " |";
  }
  md << "\n\nRaw figures, mean over episodes (total wait ± standard error):\n\n";
  md << "| Demand | Policy | Episodes | Total wait (min) | Requests | Served | Mean wait (min) | "
        "p90 wait (min) | Decision ms (mean / max) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& d : demands)
    for (const auto& p : policies)
      if (const PolicySummary* s = find(d, p))
        md << "| " << d << " | " << p << " | " << s->episodes << " | " << fixed(s->mean_total_wait_min, 2)
           << " ± " << fixed(s->stderr_total_wait_min, 2) << " | " << fixed(s->mean_requests, 1) << " | "
           << fixed(s->mean_served, 1) << " | " << fixed(s->mean_wait_min, 2) << " | "
           << fixed(s->p90_wait_min, 2) << " | " << fixed(s->decision_ms_mean, 3) << " / "
           << fixed(s->decision_ms_max, 3) << " |\n";
  return md.str();
}

}  // namespace fleetplay
