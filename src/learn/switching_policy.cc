#include "learn/switching_policy.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

#include "policy/option_table.h"
#include "demand/demand_model.h"
#include "graph/street_graph.h"
#include "learn/gnn_policy.h"
#include "learn/load_once.h"
#include "policy/registry.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

const char kPrefix[] = "switching.";

PolicyEnv without_switching_params(PolicyEnv env) {
  for (auto it = env.params.values.begin(); it != env.params.values.end();)
    it = it->first.rfind(kPrefix, 0) == 0 ? env.params.values.erase(it) : std::next(it);
  return env;
}

int initial_model(const ModelLibrary& library, const DemandModel& planning, const std::string& initial) {
  if (initial != "auto") {
    const int i = library.find(initial);
    if (i < 0) {
      std::string names;
      for (const auto& m : library.models()) names += (names.empty() ? "" : ", ") + m.name;
      throw InputError("switching.initial: the library " + library.dir() + " has no model '" + initial +
                       "' (it has " + names + ")");
    }
    return i;
  }
  // The model of the demand the policy plans with, by name, else by expected requests/hour.
  const int named = library.find(planning.name);
  if (named >= 0) return named;
  int best = 0;
  double best_gap = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < library.models().size(); ++i) {
    const double gap = std::abs(library.models()[i].model->info.requests_per_hour - planning.requests_per_hour());
    if (gap < best_gap) best_gap = gap, best = static_cast<int>(i);
  }
  return best;
}

std::vector<std::vector<double>> centres(const ModelLibrary& library) {
  std::vector<std::vector<double>> c;
  for (const auto& m : library.models()) c.push_back(m.centre());
  return c;
}
std::vector<std::string> names(const ModelLibrary& library) {
  std::vector<std::string> n;
  for (const auto& m : library.models()) n.push_back(m.name);
  return n;
}
SwitcherOptions switcher_options(const ModelLibrary& library, const SwitchingOptions& o) {
  SwitcherOptions s = o.rule;
  s.radius = q_valid_radius(library.max_per_epoch(), o.q, o.data_points, o.log_base);
  return s;
}

}  // namespace

SwitchingPolicy::SwitchingPolicy(const PolicyEnv& env, std::shared_ptr<const ModelLibrary> library,
                                 const SwitchingOptions& options)
    : env_(without_switching_params(env)),
      library_(std::move(library)),
      options_(options),
      initial_(initial_model(*library_, *env.demand, options.initial)),
      switcher_(centres(*library_), names(*library_), library_->centre_epoch_s(), switcher_options(*library_, options)) {
  if (!options.hourly_eta.empty()) {
    const std::vector<std::vector<double>> hourly = options.hourly_eta;
    const double clock = options.clock_s;
    switcher_.set_forecast(
        [hourly, clock](double t) {
          const long hour = static_cast<long>(std::floor((clock + t) / 3600.0));
          return hourly[static_cast<size_t>(((hour % 24) + 24) % 24)];
        },
        options.lead_epochs);
  }
  switcher_.reset(initial_);
  inner(initial_);  // a model that does not fit the map fails here, not mid-episode
}

Policy& SwitchingPolicy::inner(int model) {
  auto it = inner_.find(model);
  if (it == inner_.end()) {
    PolicyEnv env = env_;
    env.params.set(options_.policy + ".model", library_->models()[model].dir);
    it = inner_.emplace(model, env_.registry->make(options_.policy, env)).first;
  }
  return *it->second;
}

void SwitchingPolicy::begin_episode(const State& initial) {
  switcher_.reset(initial_);
  switches_.clear();
  for (auto& [i, p] : inner_) p->begin_episode(initial);
}

void SwitchingPolicy::observe_arrivals(int epoch, const std::vector<Request>& entered) {
  switcher_.observe(epoch * env_.epoch_s, static_cast<int>(entered.size()));
  for (auto& [i, p] : inner_) p->observe_arrivals(epoch, entered);
}

void SwitchingPolicy::decide(const State& state, Rng& rng, Controls& out) {
  if (auto s = switcher_.update(state.time, state.time * env_.epoch_s)) {
    switches_.push_back(*s);
    if (inner_.find(switcher_.active()) == inner_.end()) inner(switcher_.active()).begin_episode(state);
  }
  inner(switcher_.active()).decide(state, rng, out);
}

namespace {

// p_eta of every hour of the day from a demand file's per-hour models h00..h23.
std::vector<std::vector<double>> hourly_eta(const std::string& path, const StreetGraph& graph) {
  const std::vector<DemandModel> models = read_demand_file(path, graph);
  std::vector<std::vector<double>> hourly(24);
  for (const auto& m : models) {
    if (m.name.size() != 3 || m.name[0] != 'h' || !std::isdigit(static_cast<unsigned char>(m.name[1])) ||
        !std::isdigit(static_cast<unsigned char>(m.name[2])))
      continue;
    const int h = std::stoi(m.name.substr(1));
    if (h >= 24) continue;
    if (std::abs(m.epoch_s - 60.0) > 1e-9)
      throw InputError(path, 0, "switching.forecast: model " + m.name + " counts requests per " + std::to_string(m.epoch_s) +
                                    " s; the forecast needs per-minute models");
    hourly[h] = m.eta.probabilities();
  }
  std::string missing;
  for (int h = 0; h < 24; ++h)
    if (hourly[h].empty()) missing += (missing.empty() ? "h" : ", h") + std::string(h < 10 ? "0" : "") + std::to_string(h);
  if (!missing.empty())
    throw InputError(path, 0, "switching.forecast needs a demand model per hour of the day (import-trips --hours); missing " + missing);
  return hourly;
}

// The switching policy's options as a user gives them (minutes, the radius formula's
// constants); SwitchingOptions is what the rule runs on, in the library's epochs.
struct SwitchingKeys {
  std::string policy = "online-play";
  std::string library = "auto";
  int window_min = 30;
  double q = 0.54, x = 5000;
  LogBase log = LogBase::kTen;
  double hold_min = 15, confirm_min = 2;
  std::string initial = "auto";
  std::string forecast = "none";
  int lead_min = 15;
  double clock_h = 0;
};

const OptionTable<SwitchingKeys>& switching_table() {
  static const OptionTable<SwitchingKeys> t = [] {
    using K = SwitchingKeys;
    OptionTable<K> t{K{}};
    t.choice("policy", &K::policy, {{"gnn", "gnn"}, {"online-play", "online-play"}}, "what decides with the active model");
    t.text("library", &K::library,
           "folder of trained models, one per representative demand (DIR/NAME/model.toml), or auto: models/MAP-MTAXIS "
           "of the data folder");
    t.integer("window_min", &K::window_min, 1, 100000, "minutes of arrivals the demand estimate counts (W)");
    // The q-valid radius's constants (Sec. III-C): the paper's, kept to study the rule.
    t.number("q", &K::q, 1e-6, 1 - 1e-6, "probability the q-valid radius holds the demand").hidden();
    t.number("x", &K::x, 1, 1e12, "data points X of the radius formula").hidden();
    t.choice("log", &K::log, {{"10", LogBase::kTen}, {"e", LogBase::kE}}, "log base of the radius formula").hidden();
    t.number("hold_min", &K::hold_min, 0, 100000,
             "minutes on a model after a switch before the next may come (against flapping)");
    t.number("confirm_min", &K::confirm_min, 0, 100000,
             "minutes the estimate must call for the same new model before it is switched to");
    t.text("initial", &K::initial,
           "the model of the first decision: a library model's name, or auto: the one of the planning demand (same "
           "name, else nearest in requests per hour)");
    t.text("forecast", &K::forecast,
           "proactive switching: a demand file with a model per hour of the day (h00..h23) whose coming hours fill "
           "the last lead_min minutes of the estimate's window; none: reactive");
    t.integer("lead_min", &K::lead_min, 0, 100000, "with forecast: minutes the estimate reaches ahead");
    t.number("clock_h", &K::clock_h, 0, 24,
             "with forecast: the time of day at time 0, in hours (run --replay sets it from --replay-start)");
    return t;
  }();
  return t;
}

std::unique_ptr<Policy> make_switching(const PolicyEnv& env, const std::string& inner) {
  const SwitchingKeys k = switching_table().read(env.params, "switching");
  SwitchingOptions o;
  o.policy = inner.empty() ? k.policy : inner;
  o.rule.window_epochs = k.window_min;
  o.q = k.q;
  o.data_points = k.x;
  o.log_base = k.log;
  o.rule.confirm_epochs = k.confirm_min;
  o.rule.hold_epochs = k.hold_min;
  o.initial = k.initial;
  if (k.forecast != "none") {
    o.hourly_eta = hourly_eta(k.forecast, env.model->graph());
    o.clock_s = k.clock_h * 3600.0;
    o.lead_epochs = k.lead_min;
    if (o.lead_epochs >= o.rule.window_epochs)
      throw InputError("switching.lead_min (" + std::to_string(o.lead_epochs) + ") must be shorter than switching.window_min (" +
                       std::to_string(o.rule.window_epochs) + "): the estimate must see some arrivals");
  }
  const std::string dir = k.library == "auto" ? default_model_library(env.model->graph(), env.agents) : k.library;
  if (k.library == "auto" && !std::filesystem::is_directory(dir))
    throw InputError("switching.library=auto: no model library for map " + map_name(env.model->graph()) + " with " +
                     std::to_string(env.agents) + " taxis (looked in " + dir +
                     "); build one (tools/build_model_library.sh CONFIG K STATES DIR) and pass --param "
                     "switching.library=DIR");
  std::shared_ptr<const ModelLibrary> library = load_once<ModelLibrary>(dir, ModelLibrary::load);
  if (std::abs(library->centre_epoch_s() - 60.0) > 1e-9) {
    // The options count minutes; the estimate bins by the library's epoch.
    if (!o.hourly_eta.empty())
      throw InputError("switching.forecast: the library " + dir + " counts requests per " +
                       std::to_string(library->centre_epoch_s()) + " s, the forecast's hourly models per minute");
    const double per_minute = 60.0 / library->centre_epoch_s();
    o.rule.window_epochs = std::max(1, static_cast<int>(std::lround(o.rule.window_epochs * per_minute)));
    o.rule.confirm_epochs *= per_minute;
    o.rule.hold_epochs *= per_minute;
  }
  return std::make_unique<SwitchingPolicy>(env, library, o);
}

}  // namespace

std::unique_ptr<Policy> make_switching_if_asked(const PolicyEnv& env, const std::string& inner, bool allowed) {
  if (!env.params.has("switching.library") || !allowed) return nullptr;
  return make_switching(env, inner);
}

void register_switching_policy(PolicyRegistry& r) {
  r.add({"switching",
         "gnn or online play that changes its network to the library model nearest to the current demand when the "
         "demand leaves the active model's Wasserstein ambiguity set (Sec. III-C); also --policy gnn/online-play "
         "with switching.library set",
         switching_table().params(), false},
        [](const PolicyEnv& env) { return make_switching(env, ""); });
}

}  // namespace fleetplay
