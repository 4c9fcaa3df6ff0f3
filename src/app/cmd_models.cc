// `fleetplay models`: a model library as switching sees it (centres, distances, radius), and
// the choice of representative demands to train a library on (Sec. III-C).
#include <cstdio>
#include <regex>
#include <sstream>

#include "app/commands.h"
#include "app/registries.h"
#include "demand/representative_demands.h"
#include "demand/wasserstein.h"
#include "learn/model_library.h"
#include "scenario/scenario.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

struct ModelsOptions {
  ScenarioOptions scenario;
  std::string library, among = "hours", log = "10", from;
  int choose = 0;
  double q = 0.54, x = 5000;
  bool names_only = false;
};

int list_library(const ModelsOptions& o) {
  const ModelLibrary library = ModelLibrary::load(o.library);
  const LogBase base = parse_log_base(o.log);
  const int b = library.max_per_epoch();
  const double theta = q_valid_radius(b, o.q, o.x, base);
  std::printf("library %s: %zu models, demand counted per %g s, B = %d\n", library.dir().c_str(), library.models().size(),
              library.centre_epoch_s(), b);
  std::printf("q-valid radius theta = %.4f  ((B + 0.75)(-%s(1-q)/X + 2 sqrt(-%s(1-q)/X)), q = %g, X = %g)\n\n", theta,
              log_base_name(base), log_base_name(base), o.q, o.x);
  std::printf("%-12s %-10s %9s %9s %9s %8s  %s\n", "model", "demand", "E[eta]*60", "req/hour", "pickup", "move", "map, taxis, trained");
  for (const auto& m : library.models()) {
    const GnnModelInfo& i = m.model->info;
    std::printf("%-12s %-10s %9.3f %9.1f %9.3f %8.3f  %s, %d taxis, %s\n", m.name.c_str(), i.demand_name.c_str(),
                i.requests_per_hour * i.eta_epoch_s / 60.0, i.requests_per_hour, i.pickup_accuracy, i.move_accuracy,
                i.map_name.c_str(), i.agents, i.created.c_str());
  }
  std::printf("\nW1 between centres (requests per epoch; * = farther apart than 2 theta: disjoint sets)\n%-12s", "");
  for (const auto& m : library.models()) std::printf(" %10s", m.name.c_str());
  std::printf("\n");
  for (const auto& a : library.models()) {
    std::printf("%-12s", a.name.c_str());
    for (const auto& c : library.models()) {
      const double d = wasserstein1(a.centre(), c.centre());
      std::printf(" %9.4f%s", d, d > 2 * theta ? "*" : " ");
    }
    std::printf("\n");
  }
  return 0;
}

int choose(const ModelsOptions& o) {
  const ScenarioConfig config = o.scenario.load();
  const Scenario scenario = build_scenario(config);
  std::vector<const DemandModel*> pool;
  if (o.among == "hours") {
    const std::regex hour("h[0-9][0-9]");
    for (const auto& d : scenario.demands)
      if (std::regex_match(d.name, hour)) pool.push_back(&d);
    if (pool.empty())
      throw InputError("--choose: scenario " + scenario.name + " has no per-hour demand models (h00..h23); name them with --among");
  } else {
    std::stringstream s(o.among);
    for (std::string name; std::getline(s, name, ',');)
      if (!name.empty()) pool.push_back(&scenario.demand(name));
  }
  if (o.choose > static_cast<int>(pool.size()))
    throw InputError("--choose " + std::to_string(o.choose) + ": only " + std::to_string(pool.size()) + " demand models to choose from");
  std::vector<std::vector<double>> etas;  // per the scenario's epoch, all alike
  for (const DemandModel* d : pool) etas.push_back(d->eta.probabilities());
  const std::vector<int> chosen = choose_representatives(etas, o.choose);
  if (o.names_only) {
    for (int i : chosen) std::printf("%s\n", pool[i]->name.c_str());
    return 0;
  }
  std::printf("%d representative demands of %zu (%s), the W1 medoids of their p_eta:\n", o.choose, pool.size(),
              scenario.name.c_str());
  for (int c : chosen) {
    std::string covers;
    for (size_t i = 0; i < pool.size(); ++i) {
      int nearest = chosen.front();
      for (int r : chosen)
        if (wasserstein1(etas[i], etas[r]) < wasserstein1(etas[i], etas[nearest])) nearest = r;
      if (nearest == c) covers += (covers.empty() ? "" : " ") + pool[i]->name;
    }
    std::printf("  %-8s %6.1f requests/hour; nearest for: %s\n", pool[c]->name.c_str(), pool[c]->requests_per_hour(),
                covers.c_str());
  }
  return 0;
}

// W1 from one demand model of the scenario to each of its default levels (Table II's columns).
int distances(const ModelsOptions& o) {
  const Scenario scenario = build_scenario(o.scenario.load());
  const DemandModel& reference = scenario.demand(o.from);
  const double theta = q_valid_radius(reference.max_per_epoch(), o.q, o.x, parse_log_base(o.log));
  std::printf("W1 from %s (%s) to each demand level of %s; theta = %.4f (%s, q = %g, X = %g)\n", o.from.c_str(),
              scenario.name.c_str(), scenario.name.c_str(), theta, log_base_name(parse_log_base(o.log)), o.q, o.x);
  std::printf("%-12s %10s %10s  %s\n", "demand", "req/hour", "W1", "");
  for (const std::string& name : scenario.demand_names()) {
    const DemandModel& d = scenario.demand(name);
    const double w = wasserstein1(reference.eta.probabilities(), d.eta.probabilities());
    std::printf("%-12s %10.1f %10.4f  %s\n", name.c_str(), d.requests_per_hour(), w, w < theta ? "inside" : "outside");
  }
  return 0;
}

}  // namespace

Command add_models_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("models", "A model library as switching sees it (--library), or the representative "
                                           "demands to train one on (--choose)");
  auto o = std::make_shared<ModelsOptions>();
  cmd->add_option("--library", o->library, "list a model library: each model's demand, E[eta]*60, the W1 distances "
                                           "between their centres and the q-valid radius");
  cmd->add_option("--choose", o->choose, "choose K representative demands among the scenario's models (W1 medoids)")
      ->check(CLI::Range(1, 40));
  cmd->add_option("--from", o->from, "W1 from this demand model of the scenario (--config) to each of its levels");
  cmd->add_option("--among", o->among, "with --choose: comma-separated demand models, or hours (every hNN model)");
  cmd->add_flag("--names", o->names_only, "with --choose: print only the chosen names, one a line (for scripts)");
  cmd->add_option("--q", o->q, "with --library or --from: the radius's q")->check(CLI::Range(1e-6, 1 - 1e-6));
  cmd->add_option("--x", o->x, "with --library or --from: the radius's X (data points)")->check(CLI::PositiveNumber);
  cmd->add_option("--log", o->log, "with --library or --from: log base of the radius formula, 10 or e")->check(CLI::IsMember({"10", "e"}));
  cmd->add_option("--config", o->scenario.config, "with --choose or --from: scenario file (TOML); default: the embedded downtown grid");
  return [o] {
    const int modes = !o->library.empty() + (o->choose > 0) + !o->from.empty();
    if (modes != 1) throw InputError("models: give one of --library DIR, --choose K or --from LEVEL");
    if (!o->from.empty()) return distances(*o);
    return o->library.empty() ? choose(*o) : list_library(*o);
  };
}

}  // namespace fleetplay
