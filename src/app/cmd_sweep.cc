// `fleetplay sweep`: an evaluation at every point of a grid of policy parameters. Each point
// is an `eval` of its own (same options, the point's --param values, --out OUT/POINT), run in
// this process one after the other, so everything eval does holds per point: worker
// processes in world sumo, --resume, interrupts, and under mpirun the ranks sharing each
// point's episodes. OUT/sweep.md and OUT/sweep.csv then put the points side by side.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/job_farm.h"
#include "run/results_writer.h"
#include "util/input_error.h"
#include "util/output_dir.h"

int fleetplay_main(int argc, char** argv);

namespace fleetplay {
namespace {

struct Axis {
  std::string key;  // POLICY.KEY
  std::vector<std::string> values;
};

// "rollout.samples=500,5000;rollout.lookahead=5,10" (a "param." prefix is allowed).
std::vector<Axis> parse_grid(const std::string& grid) {
  std::vector<Axis> axes;
  for (const std::string& part : split_nonempty(grid, ';')) {
    const size_t eq = part.find('=');
    std::string key = part.substr(0, eq);
    if (key.rfind("param.", 0) == 0) key = key.substr(6);
    if (eq == std::string::npos || key.find('.') == std::string::npos || key.front() == '.' || key.back() == '.')
      throw InputError("--grid: expected POLICY.KEY=V1,V2,... parts separated by ';', got '" + part + "'");
    Axis a{key, split_nonempty(part.substr(eq + 1), ',')};
    if (a.values.empty()) throw InputError("--grid: " + key + " has no values");
    for (const Axis& b : axes)
      if (b.key == key) throw InputError("--grid: " + key + " is given twice");
    axes.push_back(a);
  }
  if (axes.empty()) throw InputError("--grid: no parameter to vary");
  return axes;
}

// The grid's points in order, the first axis slowest: each a list of KEY=VALUE.
std::vector<std::vector<std::string>> points_of(const std::vector<Axis>& axes) {
  std::vector<std::vector<std::string>> points = {{}};
  for (const Axis& a : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& p : points)
      for (const std::string& v : a.values) {
        next.push_back(p);
        next.back().push_back(a.key + "=" + v);
      }
    points.swap(next);
  }
  return points;
}

std::string name_of(const std::vector<std::string>& point) {
  std::string name;
  for (const std::string& kv : point) name += (name.empty() ? "" : "+") + kv;
  for (char& c : name)
    if (c == '/' || c == ' ') c = '_';
  return name;
}

void write_summary(const std::string& out, const std::vector<std::string>& names) {
  std::ofstream csv(out + "/sweep.csv");
  csv << "point,demand,policy,episodes,mean_total_wait_min,stderr_total_wait_min,mean_wait_min,decision_ms_mean\n";
  std::ostringstream md;
  md << "# Sweep\n\nMean total wait per episode (min) ± standard error at each grid point; each point's own "
        "table, requests and chart are in its folder.\n\n| point | demand | policy | episodes | total wait (min) | "
        "mean wait (min) | decision ms |\n|---|---|---|---|---|---|---|\n";
  for (const std::string& name : names) {
    const std::string results = out + "/" + name + "/results.csv";
    if (!std::filesystem::exists(results)) continue;
    for (const PolicySummary& s : summarise(read_results_csv(results))) {
      char line[512];
      std::snprintf(line, sizeof line, "%s,%s,%s,%d,%.4f,%.4f,%.4f,%.3f\n", name.c_str(), s.demand.c_str(), s.policy.c_str(),
                    s.episodes, s.mean_total_wait_min, s.stderr_total_wait_min, s.mean_wait_min, s.decision_ms_mean);
      csv << line;
      std::snprintf(line, sizeof line, "| [%s](%s/table.md) | %s | %s | %d | %.2f ± %.2f | %.2f | %.3f |\n", name.c_str(),
                    name.c_str(), s.demand.c_str(), s.policy.c_str(), s.episodes, s.mean_total_wait_min,
                    s.stderr_total_wait_min, s.mean_wait_min, s.decision_ms_mean);
      md << line;
    }
  }
  csv.flush();
  if (!csv) throw InputError(out + "/sweep.csv", 0, "cannot write the sweep's summary");
  std::ofstream(out + "/sweep.md") << md.str();
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "Evaluate every point of a grid of policy parameters (one eval per point into "
                                          "OUT/POINT; OUT/sweep.md and sweep.csv compare them); every eval option applies");
  cmd->allow_extras();
  auto grid = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--grid", *grid, "the parameters to vary, POLICY.KEY=V1,V2;POLICY.KEY=...: the grid is their product")
      ->required();
  cmd->add_option("--out", *out, "output folder: OUT/<point>/ (eval's files) per point, OUT/sweep.md, OUT/sweep.csv")->required();
  return [=] {
    const std::vector<std::string> eval_args = cmd->remaining();
    const std::vector<std::vector<std::string>> points = points_of(parse_grid(*grid));
    for (const std::string& a : eval_args)
      if (a == "--shard") throw InputError("sweep: --shard is eval's own");
    const bool writes = !job_farm() || job_farm()->rank() == 0;
    if (writes) create_output_dir(*out);
    std::vector<std::string> names;
    int failed = 0;
    for (size_t k = 0; k < points.size(); ++k) {
      names.push_back(name_of(points[k]));
      if (writes) std::printf("sweep: point %zu of %zu, %s\n", k + 1, points.size(), names.back().c_str());
      std::fflush(stdout);
      std::vector<std::string> args = {command_line().empty() ? "fleetplay" : command_line()[0], "eval"};
      args.insert(args.end(), eval_args.begin(), eval_args.end());
      for (const std::string& kv : points[k]) args.insert(args.end(), {"--param", kv});
      args.insert(args.end(), {"--out", *out + "/" + names.back()});
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      const int code = fleetplay_main(static_cast<int>(args.size()), argv.data());
      if (code == 1) ++failed;           // episodes failed: listed in the point's failures.csv
      else if (code != 0) return code;   // bad input (the same at every point) or an interrupt
    }
    if (writes) {
      write_summary(*out, names);
      std::printf("sweep: %zu points; wrote %s/sweep.md and %s/sweep.csv\n", points.size(), out->c_str(), out->c_str());
    }
    if (failed) std::fprintf(stderr, "fleetplay: sweep: %d point(s) had failed episodes (each point's failures.csv)\n", failed);
    return failed ? 1 : 0;
  };
}

}  // namespace fleetplay
