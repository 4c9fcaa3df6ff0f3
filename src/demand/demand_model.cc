#include "demand/demand_model.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "graph/street_graph.h"
#include "util/input_error.h"

namespace fleetplay {

std::vector<double> smoothed_node_distribution(const std::vector<double>& counts) {
  const double n = static_cast<double>(counts.size());
  double total = 0;
  for (double s : counts) total += s;
  std::vector<double> p(counts.size());
  for (size_t y = 0; y < counts.size(); ++y) p[y] = (counts[y] + 1.0 / n) / (1.0 + total);
  return p;
}

std::vector<double> estimate_eta(const std::vector<double>& times,
                                 const std::vector<std::pair<double, double>>& windows,
                                 double epoch_s, int max_per_epoch, int* clipped) {
  std::vector<int> per_epoch;  // counts of all epochs of all windows, in window order
  std::vector<double> sorted(times);
  std::sort(sorted.begin(), sorted.end());
  for (const auto& [start, end] : windows) {
    const int epochs = static_cast<int>(std::floor((end - start) / epoch_s + 1e-9));
    for (int k = 0; k < epochs; ++k) {
      const double a = start + k * epoch_s, b = a + epoch_s;
      per_epoch.push_back(static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), b) -
                                           std::lower_bound(sorted.begin(), sorted.end(), a)));
    }
  }
  int observed_max = 0;
  for (int c : per_epoch) observed_max = std::max(observed_max, c);
  const int b = max_per_epoch < 0 ? observed_max : max_per_epoch;
  std::vector<double> hist(b + 1, 0.0);
  int over = 0;
  for (int c : per_epoch) {
    if (c > b) ++over;
    hist[std::min(c, b)] += 1;
  }
  if (clipped) *clipped = over;
  if (per_epoch.empty()) hist[0] = 1;  // no observation: no demand
  return hist;
}

DemandModel estimate_demand(const std::vector<Trip>& trips, int num_nodes,
                            const std::vector<std::pair<double, double>>& windows, double epoch_s,
                            int max_per_epoch, const std::string& name) {
  std::vector<double> pickup_times, pickups(num_nodes, 0.0), dropoffs(num_nodes, 0.0);
  auto inside = [&](double t) {
    for (const auto& w : windows)
      if (t >= w.first && t < w.second) return true;
    return false;
  };
  for (const Trip& t : trips) {
    if (t.pickup_node >= 0 && inside(t.request_time_s)) {
      pickup_times.push_back(t.request_time_s);
      pickups.at(t.pickup_node) += 1;
    }
    if (t.dropoff_node >= 0 && inside(t.request_time_s)) dropoffs.at(t.dropoff_node) += 1;
  }
  DemandModel m;
  m.name = name;
  m.epoch_s = epoch_s;
  m.eta = Categorical(estimate_eta(pickup_times, windows, epoch_s, max_per_epoch));
  m.pickup = Categorical(smoothed_node_distribution(pickups));
  m.dropoff = Categorical(smoothed_node_distribution(dropoffs));
  return m;
}

std::vector<double> truncated_poisson_with_mean(double mean, int max_per_epoch) {
  if (!(mean >= 0) || mean >= max_per_epoch)
    throw std::invalid_argument("truncated Poisson: mean must lie in [0, B)");
  auto pmf = [&](double lambda) {
    std::vector<double> p(max_per_epoch + 1);
    double term = 1, total = 0;
    for (int k = 0; k <= max_per_epoch; ++k) {
      if (k > 0) term *= lambda / k;
      p[k] = term;
      total += term;
    }
    for (double& x : p) x /= total;
    return p;
  };
  auto mean_of = [](const std::vector<double>& p) {
    double m = 0;
    for (size_t k = 0; k < p.size(); ++k) m += k * p[k];
    return m;
  };
  double lo = 0, hi = std::max(1.0, 4.0 * mean);
  while (mean_of(pmf(hi)) < mean) hi *= 2;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mean_of(pmf(mid)) < mean ? lo : hi) = mid;
  }
  return pmf(0.5 * (lo + hi));
}

DemandModel synthetic_demand(const StreetGraph& graph, double requests_per_hour, double epoch_s,
                             int max_per_epoch, const std::string& name) {
  const int n = graph.num_nodes();
  double cx = 0, cy = 0, max_x = -1e300, min_y = 1e300;
  for (const auto& v : graph.nodes()) {
    cx += v.x / n;
    cy += v.y / n;
    max_x = std::max(max_x, v.x);
    min_y = std::min(min_y, v.y);
  }
  // Synthetic trip counts: a downtown bump for pickups, a station bump for dropoffs.
  const double sigma2 = 2.0 * 150.0 * 150.0;
  std::vector<double> pickups(n), dropoffs(n);
  for (int i = 0; i < n; ++i) {
    const auto& v = graph.node(i);
    pickups[i] = std::round(20.0 * std::exp(-((v.x - cx) * (v.x - cx) + (v.y - cy) * (v.y - cy)) / sigma2));
    dropoffs[i] = std::round(
        20.0 * std::exp(-((v.x - max_x) * (v.x - max_x) + (v.y - min_y) * (v.y - min_y)) / sigma2));
  }
  DemandModel m;
  m.name = name;
  m.epoch_s = epoch_s;
  m.eta = Categorical(truncated_poisson_with_mean(requests_per_hour * epoch_s / 3600.0, max_per_epoch));
  // Only where a taxi can stop and drive on (SUMO would reject a request anywhere else).
  auto servable_only = [&](std::vector<double> p) {
    double total = 0;
    for (int i = 0; i < n; ++i) total += p[i] *= graph.servable(i) ? 1.0 : 0.0;
    for (double& x : p) x /= total;
    return p;
  };
  m.pickup = Categorical(servable_only(smoothed_node_distribution(pickups)));
  m.dropoff = Categorical(servable_only(smoothed_node_distribution(dropoffs)));
  return m;
}

DemandModel rescale_epoch(const DemandModel& model, double epoch_s) {
  const double ratio = epoch_s / model.epoch_s;
  if (std::abs(ratio - 1.0) < 1e-9) return model;
  const std::vector<double>& p = model.eta.probabilities();
  const int b = static_cast<int>(p.size()) - 1;
  std::vector<double> q;
  if (ratio < 1.0) {
    q.assign(b + 1, 0.0);
    for (int total = 0; total <= b; ++total) {
      double binom = 1;  // C(total, k)
      for (int k = 0; k <= total; ++k) {
        if (k > 0) binom = binom * (total - k + 1) / k;
        q[k] += p[total] * binom * std::pow(ratio, k) * std::pow(1 - ratio, total - k);
      }
    }
  } else {
    const int times = static_cast<int>(std::lround(ratio));
    if (std::abs(ratio - times) > 1e-9)
      throw std::invalid_argument("demand model with epoch " + std::to_string(model.epoch_s) +
                                  " s cannot be rescaled to " + std::to_string(epoch_s) +
                                  " s: longer epochs must be an integer multiple");
    q = {1.0};
    for (int t = 0; t < times; ++t) {
      std::vector<double> next(q.size() + b, 0.0);
      for (size_t i = 0; i < q.size(); ++i)
        for (int k = 0; k <= b; ++k) next[i + k] += q[i] * p[k];
      q = std::move(next);
    }
  }
  DemandModel m = model;
  m.epoch_s = epoch_s;
  m.eta = Categorical(q);
  return m;
}

void write_demand_file(const std::string& path, const StreetGraph& graph,
                       const std::vector<DemandModel>& models, const std::string& comment) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, "cannot write the demand file");
  out << "fleetplay-demand 1\n";
  if (!comment.empty()) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  }
  out << "nodes " << graph.num_nodes();
  for (const auto& v : graph.nodes()) out << ' ' << v.id;
  out << '\n' << std::setprecision(17);
  auto row = [&](const char* key, const Categorical& c) {
    out << key;
    for (double x : c.probabilities()) out << ' ' << x;
    out << '\n';
  };
  for (const auto& m : models) {
    out << "model " << m.name << "\nepoch_s " << m.epoch_s << '\n';
    row("eta", m.eta);
    row("pickup", m.pickup);
    row("dropoff", m.dropoff);
    out << "end\n";
  }
  out.flush();  // a full disk shows here, not in the destructor
  if (!out) throw InputError(path, 0, "error while writing the demand file");
}

std::vector<DemandModel> read_demand_file(const std::string& path, const StreetGraph& graph) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the demand file");
  std::vector<DemandModel> models;
  std::vector<int> node_of_column;  // file column -> graph node
  DemandModel current;
  bool header_seen = false, in_model = false, have_eta = false, have_pickup = false, have_dropoff = false;
  long line_no = 0;
  std::string line;
  auto fail = [&](const std::string& what) { throw InputError(path, line_no, what); };
  auto numbers = [&](std::istringstream& words, size_t expected, const std::string& key) {
    std::vector<double> v;
    for (std::string w; words >> w;) {
      char* end = nullptr;
      const double x = std::strtod(w.c_str(), &end);
      if (end == w.c_str() || *end != '\0' || !(x >= 0) || !std::isfinite(x))
        fail("'" + key + "' expects non-negative probabilities, got '" + w + "'");
      v.push_back(x);
    }
    if (expected > 0 && v.size() != expected)
      fail("'" + key + "' expects " + std::to_string(expected) + " probabilities, got " +
           std::to_string(v.size()));
    if (v.empty()) fail("'" + key + "' expects at least one probability");
    double total = 0;
    for (double x : v) total += x;
    if (std::abs(total - 1.0) > 1e-6)
      fail("'" + key + "' probabilities must sum to 1, they sum to " + std::to_string(total));
    return v;
  };
  auto by_node = [&](const std::vector<double>& column_p) {
    std::vector<double> p(graph.num_nodes(), 0.0);
    for (size_t c = 0; c < column_p.size(); ++c) p[node_of_column[c]] = column_p[c];
    return Categorical(p);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (!header_seen) {
      std::string version;
      words >> version;
      if (key != "fleetplay-demand" || version != "1")
        fail("expected the header 'fleetplay-demand 1'");
      header_seen = true;
      continue;
    }
    if (key == "nodes") {
      size_t n = 0;
      if (!(words >> n) || n != static_cast<size_t>(graph.num_nodes()))
        fail("the demand file is for " + std::to_string(n) + " nodes, the graph has " +
             std::to_string(graph.num_nodes()));
      std::unordered_map<std::string, int> index;
      for (int i = 0; i < graph.num_nodes(); ++i) index.emplace(graph.node(i).id, i);
      for (std::string id; words >> id;) {
        const auto it = index.find(id);
        if (it == index.end()) fail("node '" + id + "' is not a junction of the graph");
        node_of_column.push_back(it->second);
      }
      if (node_of_column.size() != n) fail("'nodes' lists a different number of ids than it says");
    } else if (key == "model") {
      if (node_of_column.empty()) fail("'model' before 'nodes'");
      if (in_model) fail("'model' inside another model (missing 'end')");
      current = DemandModel();
      if (!(words >> current.name)) fail("'model' needs a name");
      in_model = true;
      have_eta = have_pickup = have_dropoff = false;
    } else if (!in_model) {
      fail("unexpected '" + key + "' outside a model");
    } else if (key == "epoch_s") {
      if (!(words >> current.epoch_s) || !(current.epoch_s > 0)) fail("'epoch_s' expects seconds > 0");
    } else if (key == "eta") {
      current.eta = Categorical(numbers(words, 0, key));
      have_eta = true;
    } else if (key == "pickup") {
      current.pickup = by_node(numbers(words, node_of_column.size(), key));
      have_pickup = true;
    } else if (key == "dropoff") {
      current.dropoff = by_node(numbers(words, node_of_column.size(), key));
      have_dropoff = true;
    } else if (key == "end") {
      if (!have_eta || !have_pickup || !have_dropoff)
        fail("model '" + current.name + "' needs eta, pickup and dropoff lines");
      models.push_back(current);
      in_model = false;
    } else {
      fail("unknown key '" + key + "' (expected model, epoch_s, eta, pickup, dropoff or end)");
    }
  }
  if (line_no == 0) throw InputError(path, 0, "the demand file is empty");
  if (in_model) throw InputError(path, line_no, "the file ends inside model '" + current.name + "'");
  if (models.empty()) throw InputError(path, line_no, "the demand file holds no model");
  return models;
}

}  // namespace fleetplay
