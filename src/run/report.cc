#include "run/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "graph/street_graph.h"
#include "run/chart.h"
#include "run/fleet_writer.h"
#include "run/gnuplot.h"
#include "run/requests_writer.h"
#include "run/results_writer.h"
#include "util/input_error.h"
#include "util/output_dir.h"

namespace fleetplay {
namespace {

// One curve of the report: a (demand, policy) pair, in the order results.csv lists them.
struct Series {
  std::string demand, policy;
  std::vector<double> waits;  // accepted requests (served or not)
  int requests = 0, served = 0;
  std::string label() const { return policy + " @ " + demand; }
};

std::string fixed(double x, int digits = 2) {
  if (std::isnan(x)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

// A gnuplot array of the series' labels: T[1..n].
std::string label_array(const std::vector<Series>& series) {
  std::string out = "array T[" + std::to_string(series.size()) + "] = [";
  for (size_t i = 0; i < series.size(); ++i) out += (i ? ", " : "") + gp_double(series[i].label());
  return out + "]\n";
}

const char* kPng = "set terminal pngcairo size 900,520 font 'sans,11'\n";

class Page {
 public:
  Page(std::string dir, ReportOutcome& outcome) : dir_(std::move(dir)), pictures_(dir_ + "/report"), outcome_(outcome) {}
  std::ostringstream md;
  const std::string& pictures() const { return pictures_; }
  // Runs the script; on success the page shows the picture, else says why not.
  void draw(const std::string& name, const std::string& script, const std::string& alt) {
    const std::string gp = pictures_ + "/" + name + ".gp";
    std::ofstream(gp) << kPng << "set output " << gp_single(pictures_ + "/" + name + ".png") << "\n" << script;
    std::string message;
    if (run_gnuplot(gp, &message)) {
      outcome_.pictures.push_back(pictures_ + "/" + name + ".png");
      md << "![" << alt << "](report/" << name << ".png)\n\n";
    } else {
      outcome_.notes.push_back(message);
      md << "*(" << alt << ": not drawn, " << message << ")*\n\n";
    }
  }

 private:
  std::string dir_, pictures_;
  ReportOutcome& outcome_;
};

std::vector<Series> series_of(const std::vector<ResultRow>& rows, const std::vector<RequestRow>& requests) {
  std::vector<Series> series;
  std::map<std::pair<std::string, std::string>, size_t> index;
  auto at = [&](const std::string& demand, const std::string& policy) -> Series& {
    const auto key = std::make_pair(demand, policy);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, series.size()).first;
      series.push_back({demand, policy, {}, 0, 0});
    }
    return series[it->second];
  };
  for (const ResultRow& r : rows) at(r.demand, r.policy);
  for (const RequestRow& q : requests) {
    Series& s = at(q.demand, q.policy);
    ++s.requests;
    if (q.status == "rejected") continue;
    s.served += q.status == "served";
    s.waits.push_back(q.wait_min);
  }
  for (Series& s : series) std::sort(s.waits.begin(), s.waits.end());
  return series;
}

void waits_section(Page& page, const std::vector<Series>& series) {
  page.md << "## Wait per request\n\nEvery accepted request of every episode (unserved ones count until the horizon).\n\n"
          << "| demand | policy | requests | served | mean (min) | median | p90 | max |\n|---|---|---|---|---|---|---|---|\n";
  std::ofstream dat(page.pictures() + "/waits.dat");
  for (const Series& s : series) {
    double sum = 0;
    for (double w : s.waits) sum += w;
    page.md << "| " << s.demand << " | " << s.policy << " | " << s.requests << " | " << s.served << " | "
            << fixed(s.waits.empty() ? std::nan("") : sum / s.waits.size()) << " | " << fixed(nearest_rank_quantile(s.waits, 0.5)) << " | "
            << fixed(nearest_rank_quantile(s.waits, 0.9)) << " | " << fixed(s.waits.empty() ? std::nan("") : s.waits.back()) << " |\n";
    // The empirical CDF: one block per series (gnuplot's index), at least one point each.
    dat << "# " << s.label() << "\n0 0\n";
    for (size_t i = 0; i < s.waits.size(); ++i) dat << s.waits[i] << ' ' << (i + 1.0) / s.waits.size() << '\n';
    dat << "\n\n";
  }
  dat.close();
  page.md << "\n";
  // One panel per demand level (at most 6), each with its policies' curves.
  std::vector<std::string> demands;
  for (const Series& s : series)
    if (std::find(demands.begin(), demands.end(), s.demand) == demands.end()) demands.push_back(s.demand);
  const size_t panels = std::min<size_t>(demands.size(), 6), cols = panels <= 1 ? 1 : panels <= 4 ? 2 : 3;
  const size_t rows = (panels + cols - 1) / cols;
  std::string script = "set multiplot layout " + std::to_string(rows) + "," + std::to_string(cols) +
                       " title 'Distribution of the wait per request' noenhanced\nset grid\nset yrange [0:1.02]\n"
                       "set key bottom right noenhanced font ',9'\nset xlabel 'wait (min)'\nset ylabel 'fraction waiting at most'\n";
  for (size_t d = 0; d < panels; ++d) {
    script += "set title " + gp_double("demand " + demands[d]) + " noenhanced\nplot ";
    bool first = true;
    for (size_t i = 0; i < series.size(); ++i)
      if (series[i].demand == demands[d]) {
        script += std::string(first ? "" : ", ") + gp_single(page.pictures() + "/waits.dat") + " index " + std::to_string(i) +
                  " using 1:2 with steps lw 2 title " + gp_double(series[i].policy);
        first = false;
      }
    script += "\n";
  }
  script += "unset multiplot\n";
  if (demands.size() > panels) page.md << "(The picture shows the first " << panels << " demand levels.)\n\n";
  page.draw("waits", script, "cumulative distribution of waits per policy, one panel per demand level");
}

void hourly_section(Page& page, const std::vector<Series>& series, const std::vector<RequestRow>& requests) {
  double last = 0;
  for (const RequestRow& q : requests) last = std::max(last, q.arrival_s);
  const int hours = static_cast<int>(last / 3600) + 1;
  if (hours < 2) return;
  page.md << "## Wait by hour\n\nMean wait of the requests that arrived in each hour after the start (all episodes).\n\n";
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, int>>> by_hour;
  for (const RequestRow& q : requests) {
    if (q.status == "rejected") continue;
    auto& v = by_hour[{q.demand, q.policy}];
    v.resize(hours);
    auto& cell = v[static_cast<int>(q.arrival_s / 3600)];
    cell.first += q.wait_min, ++cell.second;
  }
  std::ofstream dat(page.pictures() + "/hourly.dat");
  for (const Series& s : series) {
    dat << "# " << s.label() << "\n";
    const auto& v = by_hour[{s.demand, s.policy}];
    for (size_t h = 0; h < v.size(); ++h)
      if (v[h].second) dat << h << ' ' << v[h].first / v[h].second << ' ' << v[h].second << '\n';
    dat << "\n\n";
  }
  dat.close();
  page.draw("hourly",
            label_array(series) +
                "set title 'Mean wait by hour' noenhanced\nset xlabel 'hour after the start'\nset ylabel 'mean wait (min)'\n"
                "set grid\nset key outside right top noenhanced\n"
                "plot for [i=1:" + std::to_string(series.size()) + "] " + gp_single(page.pictures() + "/hourly.dat") +
                " index (i-1) using 1:2 with linespoints lw 2 title T[i]\n",
            "mean wait by hour per policy");
}

void map_section(Page& page, const StreetGraph& g, const std::vector<RequestRow>& requests, ReportOutcome& outcome) {
  std::unordered_map<std::string, int> node_of;
  for (int i = 0; i < g.num_nodes(); ++i) node_of.emplace(g.node(i).id, i);
  std::vector<double> sum(g.num_nodes(), 0);
  std::vector<int> count(g.num_nodes(), 0);
  int unknown = 0;
  for (const RequestRow& q : requests) {
    if (q.status == "rejected") continue;
    const auto it = node_of.find(q.pickup_node);
    if (it == node_of.end()) {
      ++unknown;
      continue;
    }
    sum[it->second] += q.wait_min, ++count[it->second];
  }
  if (unknown == static_cast<int>(requests.size())) {
    outcome.notes.push_back("no request's pickup junction is in the map given: no map drawn (give --config or --net of the run)");
    return;
  }
  page.md << "## Where requests waited longest\n\nMean wait of the requests picked up at each junction, all policies "
             "and episodes together (the dot's size: how many).";
  if (unknown) page.md << " " << unknown << " requests at junctions not in this map are left out.";
  page.md << "\n\n";
  std::ofstream streets(page.pictures() + "/streets.dat");
  for (const GraphEdge& e : g.edges())
    streets << g.node(e.from).x << ' ' << g.node(e.from).y << '\n' << g.node(e.to).x << ' ' << g.node(e.to).y << "\n\n";
  streets.close();
  std::ofstream points(page.pictures() + "/junctions.dat");
  std::vector<int> order;
  for (int i = 0; i < g.num_nodes(); ++i)
    if (count[i]) {
      points << g.node(i).x << ' ' << g.node(i).y << ' ' << sum[i] / count[i] << ' ' << count[i] << '\n';
      order.push_back(i);
    }
  points.close();
  int most = 1;
  for (int c : count) most = std::max(most, c);
  page.draw("map",
            "set title 'Mean wait by pickup junction (min)' noenhanced\nset size ratio -1\nunset xtics\nunset ytics\n"
            "set palette defined (0 '#2c7bb6', 0.5 '#ffffbf', 1 '#d7191c')\nset cblabel 'mean wait (min)'\nunset key\n"
            "plot " + gp_single(page.pictures() + "/streets.dat") + " with lines lc rgb '#bbbbbb' lw 1, " +
                gp_single(page.pictures() + "/junctions.dat") + " using 1:2:(0.6 + 2.4 * sqrt($4 / " + std::to_string(most) +
                ".0)):3 with points pt 7 ps variable lc palette\n",
            "map of the mean wait by pickup junction");
  std::sort(order.begin(), order.end(), [&](int a, int b) { return sum[a] / count[a] > sum[b] / count[b]; });
  page.md << "| junction | requests | mean wait (min) |\n|---|---|---|\n";
  for (size_t k = 0; k < order.size() && k < 10; ++k)
    page.md << "| " << g.node(order[k]).id << " | " << count[order[k]] << " | " << fixed(sum[order[k]] / count[order[k]]) << " |\n";
  page.md << "\n";
}

void decisions_section(Page& page, const std::vector<ResultRow>& rows) {
  page.md << "## Decision time\n\nThe mean time of one decision (all taxis of one epoch) in each episode, measured on the "
             "machine that ran it.\n\n| policy | episodes | mean (ms) | slowest decision (ms) |\n|---|---|---|---|\n";
  std::vector<std::string> policies;
  std::map<std::string, std::vector<double>> means;
  std::map<std::string, double> slowest;
  for (const ResultRow& r : rows) {
    if (!means.count(r.policy)) policies.push_back(r.policy);
    means[r.policy].push_back(r.decision_ms_mean);
    slowest[r.policy] = std::max(slowest[r.policy], r.decision_ms_max);
  }
  std::ofstream dat(page.pictures() + "/decisions.dat");
  for (size_t p = 0; p < policies.size(); ++p) {
    double sum = 0;
    for (double x : means[policies[p]]) {
      sum += x;
      dat << std::max(x, 1e-4) << '\n';  // the log axis has no 0
    }
    dat << "\n\n";
    page.md << "| " << policies[p] << " | " << means[policies[p]].size() << " | " << fixed(sum / means[policies[p]].size(), 3)
            << " | " << fixed(slowest[policies[p]], 1) << " |\n";
  }
  dat.close();
  page.md << "\n";
  std::string tics = "set xtics (";
  for (size_t p = 0; p < policies.size(); ++p) tics += (p ? ", " : "") + gp_double(policies[p]) + " " + std::to_string(p + 1);
  page.draw("decisions",
            tics + ") noenhanced\nset title 'Mean decision time per episode' noenhanced\nset logscale y\n"
                   "set ylabel 'ms per decision'\nset grid ytics\nunset key\nset style fill solid 0.4\nset boxwidth 0.5\n"
                   "set xrange [0.4:" + std::to_string(policies.size() + 0.6) + "]\n"
                   "plot for [p=1:" + std::to_string(policies.size()) + "] " + gp_single(page.pictures() + "/decisions.dat") +
                   " index (p-1) using (p):1 with boxplot lc p\n",
            "box plot of the decision time per policy");
}

// The fleet's distances beside the wait: a policy buys a shorter wait with empty kilometres.
void fleet_section(Page& page, const std::vector<ResultRow>& rows, const std::vector<FleetRow>& fleet) {
  page.md << "## The fleet\n\nFrom fleet.csv (each episode's row is there).\n" << format_fleet_table_md(fleet, rows.front().world)
          << "\n";
  // Per demand and policy: driven without a passenger (empty and to pickups) against the mean wait.
  std::vector<std::string> demands;
  std::vector<std::pair<std::string, std::string>> keys;
  std::map<std::pair<std::string, std::string>, std::pair<double, int>> km, wait;
  for (const FleetRow& f : fleet) {
    const auto key = std::make_pair(f.demand, f.policy);
    if (!km.count(key)) keys.push_back(key);
    if (std::find(demands.begin(), demands.end(), f.demand) == demands.end()) demands.push_back(f.demand);
    auto& k = km[key];
    k.first += f.empty_km + std::max(0.0, f.pickup_km), ++k.second;
  }
  for (const ResultRow& r : rows) {
    auto& w = wait[{r.demand, r.policy}];
    w.first += r.mean_wait_min, ++w.second;
  }
  std::ofstream dat(page.pictures() + "/fleet.dat");
  for (const std::string& d : demands) {
    dat << "# demand " << d << "\n";
    for (const auto& key : keys) {
      if (key.first != d || !wait.count(key)) continue;
      const auto& k = km[key];
      const auto& w = wait[key];
      dat << k.first / k.second << ' ' << w.first / w.second << ' ' << gp_double(key.second) << '\n';
    }
    dat << "\n\n";
  }
  dat.close();
  std::string script = "set title 'Mean wait against the distance driven without a passenger' noenhanced\nset grid\n"
                       "set xlabel 'km per episode, empty and to pickups'\nset ylabel 'mean wait per request (min)'\n"
                       "set key outside right noenhanced\nset offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1\nplot ";
  for (size_t d = 0; d < demands.size(); ++d)
    script += std::string(d ? ", " : "") + gp_single(page.pictures() + "/fleet.dat") + " index " + std::to_string(d) +
              " using 1:2:3 with labels point pt 7 ps 1.5 lc " + std::to_string(d + 1) + " textcolor lt " +
              std::to_string(d + 1) + " offset char 1,0.6 left noenhanced title " +
              gp_double("demand " + demands[d]);
  page.draw("fleet", script + "\n", "mean wait against empty kilometres per policy, one colour per demand level");
}

void switches_section(Page& page, const std::string& path) {
  if (!std::filesystem::exists(path)) return;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::map<std::pair<std::string, std::string>, int> count;
  std::vector<std::pair<std::string, std::string>> order;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string demand, policy;
    if (!std::getline(s, demand, ',') || !std::getline(s, policy, ',')) continue;
    if (!count.count({demand, policy})) order.push_back({demand, policy});
    ++count[{demand, policy}];
  }
  page.md << "## Model switches\n\nFrom switches.csv (each switch's time and distances are there).\n\n"
             "| demand | policy | switches |\n|---|---|---|\n";
  for (const auto& k : order) page.md << "| " << k.first << " | " << k.second << " | " << count[k] << " |\n";
  page.md << "\n";
}

}  // namespace

ReportOutcome write_report(const std::string& dir, const StreetGraph* graph) {
  ReportOutcome outcome;
  const std::vector<ResultRow> rows = read_results_csv(dir + "/results.csv");
  if (rows.empty()) throw InputError(dir + "/results.csv", 0, "holds no episode: nothing to report");
  const std::string requests_path = dir + "/requests.csv";
  const std::vector<RequestRow> requests =
      std::filesystem::exists(requests_path) ? read_requests_csv(requests_path) : std::vector<RequestRow>();
  Page page(dir, outcome);
  create_output_dir(page.pictures());
  const ResultRow& first = rows.front();
  page.md << "# " << first.scenario << ": evaluation report (world " << first.world << ")\n\n"
          << rows.size() << " episodes from `results.csv`";
  if (!requests.empty()) page.md << ", " << requests.size() << " requests from `requests.csv`";
  page.md << ". Written by `fleetplay report`; the pictures' data and gnuplot scripts are in `report/`.\n\n";
  std::string table = format_table_md(rows, "Total wait per episode, normalised per demand level");
  if (table.rfind("# ", 0) == 0) table = "##" + table.substr(1);  // a section of this page, not its title
  page.md << table << "\n";
  std::string message;
  if (write_chart(rows, page.pictures(), first.scenario + ": normalised total wait (world " + first.world + ")", &message)) {
    outcome.pictures.push_back(page.pictures() + "/chart.png");
    page.md << "![normalised total wait per demand level](report/chart.png)\n\n";
  } else {
    outcome.notes.push_back(message);
  }
  if (requests.empty()) {
    outcome.notes.push_back("no requests.csv in " + dir + ": no wait distributions, hours or map");
  } else {
    const std::vector<Series> series = series_of(rows, requests);
    waits_section(page, series);
    hourly_section(page, series, requests);
    if (graph) map_section(page, *graph, requests, outcome);
  }
  const std::vector<FleetRow> fleet = read_fleet_csv(dir + "/fleet.csv");
  if (fleet.empty()) outcome.notes.push_back("no fleet.csv in " + dir + ": no distances");
  else fleet_section(page, rows, fleet);
  decisions_section(page, rows);
  switches_section(page, dir + "/switches.csv");
  outcome.page = dir + "/report.md";
  std::ofstream out(outcome.page);
  out << page.md.str();
  out.flush();
  if (!out) throw InputError(outcome.page, 0, "cannot write the report");
  return outcome;
}

}  // namespace fleetplay
