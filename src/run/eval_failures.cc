#include "run/eval_failures.h"

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "run/results_writer.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

const char* kHeader = "scenario,world,demand,policy,episode,seed,reason";

// The reason as one quoted CSV field on one line.
std::string quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) {
    if (c == '"') q += "\"\"";
    else q += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return q + "\"";
}

std::string format(const EvalFailure& f) {
  return f.scenario + "," + f.world + "," + f.demand + "," + f.policy + "," + std::to_string(f.episode) + "," +
         std::to_string(f.seed) + "," + quoted(f.reason) + "\n";
}

}  // namespace

void append_failure(const std::string& path, const EvalFailure& failure) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || st.st_size == 0) append_line(path, std::string(kHeader) + "\n");
  append_line(path, format(failure));
}

std::vector<EvalFailure> read_failures_csv(const std::string& path) {
  std::vector<EvalFailure> out;
  std::ifstream in(path);
  if (!in) return out;
  std::string line;
  long line_no = 1;
  if (!std::getline(in, line) || line != kHeader)
    throw InputError(path, 1, std::string("expected the header '") + kHeader + "'");
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    // Six plain fields, then the quoted reason.
    std::vector<std::string> f;
    size_t pos = 0;
    for (int i = 0; i < 6; ++i) {
      const size_t comma = line.find(',', pos);
      if (comma == std::string::npos) throw InputError(path, line_no, "expected 7 fields");
      f.push_back(line.substr(pos, comma - pos));
      pos = comma + 1;
    }
    std::string reason = line.substr(pos);
    if (reason.size() < 2 || reason.front() != '"' || reason.back() != '"')
      throw InputError(path, line_no, "expected the reason in double quotes");
    std::string text;
    for (size_t i = 1; i + 1 < reason.size(); ++i) {
      text += reason[i];
      if (reason[i] == '"') ++i;  // doubled quote
    }
    EvalFailure e;
    e.scenario = f[0], e.world = f[1], e.demand = f[2], e.policy = f[3];
    try {
      e.episode = std::stoi(f[4]);
      e.seed = std::stoull(f[5]);
    } catch (const std::exception&) {
      throw InputError(path, line_no, "expected numbers in fields 5 and 6");
    }
    e.reason = text;
    out.push_back(e);
  }
  return out;
}

void write_failures_csv(const std::string& path, const std::vector<EvalFailure>& failures) {
  if (failures.empty()) {
    std::filesystem::remove(path);
    return;
  }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(path, 0, "cannot write failures");
    out << kHeader << '\n';
    for (const auto& f : failures) out << format(f);
    out.flush();  // a full disk shows here, not in the destructor
    if (!out) throw InputError(path, 0, "error while writing failures");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InputError(path, 0, "cannot write failures");
}

}  // namespace fleetplay
