// `fleetplay sweep`: an evaluation at every point of a grid of policy parameters and scenario
// keys. Each point is an `eval` of its own (same options, the point's --param or --set values,
// --out OUT/POINT), run in
// this process one after the other, so everything eval does holds per point: worker
// processes in world sumo, --resume, interrupts, and under mpirun the ranks sharing each
// point's episodes. OUT/sweep.md and OUT/sweep.csv then put the points side by side.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/job_farm.h"
#include "config/scenario_config.h"
#include "run/gnuplot.h"
#include "run/results_writer.h"
#include "util/input_error.h"
#include "util/output_dir.h"

int fleetplay_main(int argc, char** argv);

namespace fleetplay {
namespace {

struct Axis {
  std::string key;  // POLICY.KEY, or TABLE.KEY of the scenario file
  std::vector<std::string> values;
};

// A scenario-file key (eval's --set) rather than a policy parameter (--param).
bool is_scenario_key(const std::string& key) {
  const std::string table = key.substr(0, key.find('.'));
  for (const char* t : kScenarioFileTables)
    if (table == t) return true;
  return false;
}

// "rollout.samples=500,5000;scenario.taxis=100,250" (a "param." prefix is allowed).
std::vector<Axis> parse_grid(const std::string& grid) {
  std::vector<Axis> axes;
  for (const std::string& part : split_nonempty(grid, ';')) {
    const size_t eq = part.find('=');
    std::string key = part.substr(0, eq);
    if (key.rfind("param.", 0) == 0) key = key.substr(6);
    if (eq == std::string::npos || key.find('.') == std::string::npos || key.front() == '.' || key.back() == '.')
      throw InputError("--grid: expected POLICY.KEY=V1,V2,... or TABLE.KEY=V1,V2,... (a scenario-file key) parts "
                       "separated by ';', got '" + part + "'");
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

// Whether every value of the axis is a number: a curve can be drawn against it.
bool numeric(const Axis& a) {
  for (const std::string& v : a.values) {
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0') return false;
  }
  return true;
}

// Returns whether it drew sweep.png.
bool write_summary(const std::string& out, const std::vector<Axis>& axes, const std::vector<std::string>& names) {
  std::ofstream csv(out + "/sweep.csv");
  csv << "point,demand,policy,episodes,mean_total_wait_min,stderr_total_wait_min,mean_wait_min,p90_wait_min,"
         "served_share,decision_ms_mean\n";
  std::ostringstream md;
  md << "# Sweep\n\nMean total wait per episode (min) ± standard error at each grid point; each point's own "
        "table, requests and chart are in its folder.\n\n| point | demand | policy | episodes | total wait (min) | "
        "mean wait (min) | p90 wait (min) | served | decision ms |\n|---|---|---|---|---|---|---|---|---|\n";
  // One axis of numbers (a fleet size, a maximum wait): the mean and p90 wait against it.
  const bool curve = axes.size() == 1 && numeric(axes[0]);
  std::map<std::string, std::vector<std::string>> series;  // "policy @ demand" -> "x mean p90 served"
  std::vector<std::string> order;
  for (size_t k = 0; k < names.size(); ++k) {
    const std::string& name = names[k];
    const std::string results = out + "/" + name + "/results.csv";
    if (!std::filesystem::exists(results)) continue;
    for (const PolicySummary& s : summarise(read_results_csv(results))) {
      const double served = s.mean_requests > 0 ? s.mean_served / s.mean_requests : 1.0;
      char line[512];
      std::snprintf(line, sizeof line, "%s,%s,%s,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f\n", name.c_str(), s.demand.c_str(),
                    s.policy.c_str(), s.episodes, s.mean_total_wait_min, s.stderr_total_wait_min, s.mean_wait_min,
                    s.p90_wait_min, served, s.decision_ms_mean);
      csv << line;
      std::snprintf(line, sizeof line, "| [%s](%s/table.md) | %s | %s | %d | %.2f ± %.2f | %.2f | %.2f | %.1f%% | %.3f |\n",
                    name.c_str(), name.c_str(), s.demand.c_str(), s.policy.c_str(), s.episodes, s.mean_total_wait_min,
                    s.stderr_total_wait_min, s.mean_wait_min, s.p90_wait_min, 100 * served, s.decision_ms_mean);
      md << line;
      if (curve) {
        const std::string label = s.policy + " @ " + s.demand;
        if (!series.count(label)) order.push_back(label);
        std::snprintf(line, sizeof line, "%s %.4f %.4f %.4f", axes[0].values[k].c_str(), s.mean_wait_min, s.p90_wait_min,
                      served);
        series[label].push_back(line);
      }
    }
  }
  csv.flush();
  if (!csv) throw InputError(out + "/sweep.csv", 0, "cannot write the sweep's summary");
  bool drawn = false;
  if (curve && !order.empty()) {
    std::ofstream dat(out + "/sweep.dat");
    for (const std::string& label : order) {
      dat << "# " << label << "\n";
      for (const std::string& row : series[label]) dat << row << "\n";
      dat << "\n\n";
    }
    dat.close();
    std::string plot;
    for (size_t i = 0; i < order.size(); ++i) {
      const std::string data = gp_single(out + "/sweep.dat") + " index " + std::to_string(i);
      plot += std::string(i ? ", " : "") + data + " using 1:2 with linespoints lw 2 pt 7 lc " + std::to_string(i + 1) +
              " title " + gp_double(order[i] + " mean") + ", " + data + " using 1:3 with linespoints lw 1 dt 2 pt 6 lc " +
              std::to_string(i + 1) + " title " + gp_double(order[i] + " p90");
    }
    std::ofstream(out + "/sweep.gp") << "set terminal pngcairo size 900,520 font 'sans,11'\nset output "
                                     << gp_single(out + "/sweep.png") << "\nset title "
                                     << gp_double("Wait against " + axes[0].key) << " noenhanced\nset grid\nset xlabel "
                                     << gp_double(axes[0].key) << " noenhanced\nset ylabel 'wait per request (min)'\n"
                                     << "set key outside right noenhanced font ',9'\nplot " << plot << "\n";
    std::string message;
    drawn = run_gnuplot(out + "/sweep.gp", &message);
    if (drawn) md << "\n![wait against " << axes[0].key << "](sweep.png)\n";
    else md << "\n*(the chart of wait against " << axes[0].key << ": not drawn, " << message << ")*\n";
  }
  std::ofstream(out + "/sweep.md") << md.str();
  return drawn;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "Evaluate every point of a grid of policy parameters and scenario-file keys (one "
                                          "eval per point into OUT/POINT; OUT/sweep.md, sweep.csv and, along one numeric "
                                          "axis, sweep.png compare them); every eval option applies");
  cmd->allow_extras();
  auto grid = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--grid", *grid, "what to vary, POLICY.KEY=V1,V2;TABLE.KEY=V1,V2 (a policy parameter, or a scenario-file "
                                   "key such as scenario.taxis=100,250,500): the grid is their product")
      ->required();
  cmd->add_option("--out", *out, "output folder: OUT/<point>/ (eval's files) per point, OUT/sweep.md, OUT/sweep.csv")->required();
  return [=] {
    const std::vector<std::string> eval_args = cmd->remaining();
    const std::vector<Axis> axes = parse_grid(*grid);
    const std::vector<std::vector<std::string>> points = points_of(axes);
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
      for (const std::string& kv : points[k])
        args.insert(args.end(), {is_scenario_key(kv.substr(0, kv.find('='))) ? "--set" : "--param", kv});
      args.insert(args.end(), {"--out", *out + "/" + names.back()});
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      const int code = fleetplay_main(static_cast<int>(args.size()), argv.data());
      if (code == 1) ++failed;           // episodes failed: listed in the point's failures.csv
      else if (code != 0) return code;   // bad input (the same at every point) or an interrupt
    }
    if (writes) {
      const bool drawn = write_summary(*out, axes, names);
      std::printf("sweep: %zu points; wrote %s/sweep.md, %s/sweep.csv%s\n", points.size(), out->c_str(), out->c_str(),
                  drawn ? (" and " + *out + "/sweep.png").c_str() : "");
    }
    if (failed) std::fprintf(stderr, "fleetplay: sweep: %d point(s) had failed episodes (each point's failures.csv)\n", failed);
    return failed ? 1 : 0;
  };
}

}  // namespace fleetplay
