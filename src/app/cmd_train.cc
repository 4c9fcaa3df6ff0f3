// `fleetplay train`: the pickup and move networks from gen-data files (Sec. IV-D), written as
// a model directory (model.toml, pickup.net, move.net) with the learning curves beside it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/commands.h"
#include "demand/demand_model.h"
#include "learn/city_samples.h"
#include "learn/city_training.h"
#include "learn/gnn_model.h"
#include "learn/gnn_samples.h"
#include "learn/gnn_training.h"
#include "learn/torch_runtime.h"
#include "scenario/scenario.h"
#include "util/input_error.h"
#include "util/subprocess.h"

namespace fleetplay {
namespace {

struct TrainCommandOptions {
  ScenarioOptions scenario;
  std::vector<std::string> data;
  std::string out, world = "model";
  std::string pickup_gcn = "8,8,8", pickup_mlp = "32,16", move_gcn = "32,32", move_mlp = "128,64,64";
  GnnTrainOptions train;
  int threads = 0;
  // The size-independent family.
  std::string family = "paper";
  std::vector<std::string> map_data;  // CONFIG=FILE: data of other maps
  CityTrainOptions city;
  std::string resume;                 // a city model to start from
};

std::vector<int> widths(const std::string& text, const std::string& option, size_t count) {
  std::vector<int> w;
  std::stringstream s(text);
  std::string part;
  while (std::getline(s, part, ',')) {
    try {
      size_t used = 0;
      const int v = std::stoi(part, &used);
      if (used != part.size() || v < 1 || v > 4096) throw std::invalid_argument(part);
      w.push_back(v);
    } catch (const std::exception&) {
      throw InputError(option + ": '" + part + "' is not a layer width in 1..4096");
    }
  }
  if (w.size() != count)
    throw InputError(option + ": expected " + std::to_string(count) + " comma-separated widths (the paper's architecture), got '" +
                     text + "'");
  return w;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

void write_curves(const std::string& dir, const std::vector<EpochStats>& curve) {
  const std::string csv = dir + "/learning_curves.csv";
  std::ofstream out(csv);
  out << "network,epoch,train_loss,validation_loss,train_accuracy,validation_accuracy,seconds\n";
  for (const EpochStats& e : curve)
    out << e.network << "," << e.epoch << "," << e.train_loss << "," << e.validation_loss << "," << e.train_accuracy << ","
        << e.validation_accuracy << "," << e.seconds << "\n";
  out.close();
  const std::string gp = dir + "/learning_curves.gp";
  std::ofstream g(gp);
  std::vector<std::string> names;  // pickup and move, or city
  for (const EpochStats& e : curve)
    if (std::find(names.begin(), names.end(), e.network) == names.end()) names.push_back(e.network);
  auto plot = [&](int column) {
    std::string p = "plot ";
    for (size_t k = 0; k < names.size(); ++k)
      p += std::string(k ? ", ''" : "'" + csv + "'") + " using (strcol(1) eq '" + names[k] + "' ? $2 : 1/0):" +
           std::to_string(column) + " every ::1 with lines lw 2 title '" + names[k] + "'";
    return p + "\n";
  };
  g << "set terminal pngcairo size 1000,400 font ',10'\nset output '" << dir << "/learning_curves.png'\n"
    << "set datafile separator ','\nset multiplot layout 1,2\n"
    << "set title 'validation loss'\nset xlabel 'epoch'\nset key top right\n" << plot(4)
    << "set title 'validation accuracy" << (names.size() == 1 ? " (move head)" : "") << "'\nset yrange [0:1]\nset key bottom right\n"
    << plot(6) << "unset multiplot\n";
  g.close();
  const SubprocessResult r = run_subprocess({"gnuplot", gp});
  if (!r.started || r.exit_code != 0)
    std::fprintf(stderr, "note: no learning_curves.png (%s)\n", r.started ? r.output.c_str() : "gnuplot not installed");
}

// The demand a data file was labelled with: its header's by name, else the scenario's first.
const DemandModel& data_demand(const Scenario& scenario, const TrainingDataHeader& h) {
  for (const DemandModel& d : scenario.demands)
    if (d.name == h.demand_name) return d;
  return scenario.demands.front();
}

int train_city_family(const TrainCommandOptions& o, const ScenarioConfig& config) {
  std::vector<std::pair<std::string, std::string>> jobs;  // (config, data file); "" = the scenario's
  for (const std::string& f : o.data) jobs.emplace_back("", f);
  for (const std::string& md : o.map_data) {
    const size_t eq = md.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == md.size())
      throw InputError("--map-data: expected CONFIG.toml=DATA.txt, got '" + md + "'");
    jobs.emplace_back(md.substr(0, eq), md.substr(eq + 1));
  }
  CityTrainOptions t = o.city;
  t.epochs = o.train.epochs;
  t.batch = o.train.batch;
  t.weight_decay = o.train.weight_decay;
  t.validation = o.train.validation;
  t.seed = o.train.seed;
  t.threads = 0;  // set above
  GnnModel start;
  if (!o.resume.empty()) {
    start = load_gnn_model(o.resume);
    if (!start.is_city()) throw InputError("--resume " + o.resume + ": not a city model (family " + start.info.family + ")");
    t.arch = start.city.architecture();
    t.start = &start.city;
    std::printf("resuming from %s (%s)\n", o.resume.c_str(), t.arch.describe().c_str());
  }
  std::vector<CitySample> samples;
  std::string trained_on, files, demand_name, labeller;
  int32_t states = 0;
  GnnModel model;
  for (size_t k = 0; k < jobs.size(); ++k) {
    const auto& [cfg, file] = jobs[k];
    ScenarioConfig c = config;
    if (!cfg.empty()) {
      ScenarioOptions so;
      so.config = cfg;
      c = so.load_for(o.world);
    }
    const Scenario scenario = build_scenario(c);
    const StreetGraph& g = *scenario.graph;
    TrainingData d = read_training_data(file);
    // Any fleet size: the city features do not depend on it.
    TrainingDataHeader expected = training_data_header(g, d.header.agents, scenario.demands.front(), scenario.horizon, "", 0);
    check_training_header(d.header, expected, file, false);
    const DemandModel& demand = data_demand(scenario, d.header);
    const size_t before = samples.size();
    append_city_samples(g, demand, d.header.epoch_s, t.arch.hops(), d.states, states, samples);
    std::printf("%s: %zu states of %s (%d taxis), demand %s, %s -> %zu samples\n", file.c_str(), d.states.size(),
                map_name(g).c_str(), d.header.agents, d.header.demand_name.c_str(), d.header.labeller.c_str(),
                samples.size() - before);
    states += static_cast<int32_t>(d.states.size());
    const std::string tag = map_name(g) + ":" + map_hash(g);
    if (trained_on.find(tag) == std::string::npos) trained_on += (trained_on.empty() ? "" : ",") + tag;
    files += (k ? " " : "") + file;
    if (k == 0) {
      model.info.map_name = map_name(g);
      model.info.map_hash = map_hash(g);
      model.info.nodes = g.num_nodes();
      model.info.agents = d.header.agents;
      model.info.epoch_s = d.header.epoch_s;
      demand_name = d.header.demand_name;
      labeller = d.header.labeller;
      model.info.eta = demand.eta.probabilities();
      model.info.eta_epoch_s = demand.epoch_s;
      model.info.requests_per_hour = demand.requests_per_hour();
    }
    // The demands (hours) of every file, in order: the model says what it was trained on.
    if (("," + demand_name + ",").find("," + d.header.demand_name + ",") == std::string::npos)
      demand_name += "," + d.header.demand_name;
  }
  if (samples.empty()) throw InputError("the training data holds no labelled state");
  std::printf("%d states -> %zu samples; %s; %d epochs, batch %d\n", states, samples.size(), t.arch.describe().c_str(),
              t.epochs, t.batch);
  const auto begin = std::chrono::steady_clock::now();
  const CityTrainResult r = train_city(samples, t, [](const EpochStats& e) {
    std::printf("  epoch %3d  loss %.4f / validation %.4f  move accuracy (validation) %.3f  (%.1f s)\n", e.epoch, e.train_loss,
                e.validation_loss, e.validation_accuracy, e.seconds);
    std::fflush(stdout);
  });
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  GnnModelInfo& info = model.info;
  info.family = "city";
  info.trained_on = trained_on;
  info.feature_layout = kCityFeatureLayoutVersion;
  info.demand_name = demand_name;
  info.data = files;
  info.samples = static_cast<int64_t>(samples.size());
  std::ostringstream desc;
  desc << "family=city epochs=" << t.epochs << " batch=" << t.batch << " lr=" << t.lr << " weight_decay=" << t.weight_decay
       << " validation=" << t.validation << " seed=" << t.seed << " hidden=" << t.arch.hidden << " layers=" << t.arch.layers
       << " head=" << t.arch.head << (o.resume.empty() ? "" : " resumed=" + o.resume) << " labeller=" << labeller
       << " seconds=" << static_cast<int>(secs);
  info.training = desc.str();
  info.pickup_accuracy = r.pickup_accuracy;
  info.move_accuracy = r.move_accuracy;
  info.created = utc_now();
  model.city = r.net;
  save_gnn_model(o.out, model);
  write_curves(o.out, r.curve);
  std::printf("model -> %s (%s, %lld weights, %.0f KiB)\nvalidation accuracy: pickup %.3f, move %.3f on %lld samples; %.1f s\n",
              o.out.c_str(), t.arch.describe().c_str(), static_cast<long long>(model.city.parameter_count()),
              std::filesystem::file_size(o.out + "/city.net") / 1024.0, r.pickup_accuracy, r.move_accuracy,
              static_cast<long long>(r.validation), secs);
  return 0;
}

int train(TrainCommandOptions o) {
  o.train.pickup_gcn = widths(o.pickup_gcn, "--pickup-gcn", 3);
  o.train.pickup_mlp = widths(o.pickup_mlp, "--pickup-mlp", 2);
  o.train.move_gcn = widths(o.move_gcn, "--move-gcn", 2);
  o.train.move_mlp = widths(o.move_mlp, "--move-mlp", 3);
  // One thread by default: these networks are small, and libtorch's OpenMP threads cost more
  // than they gain (measured: 0.6 s per move epoch on 1 thread, 2.7 s on 2); train several
  // levels side by side instead.
  std::printf("%s\n", init_torch_runtime(o.threads > 0 ? o.threads : 1).c_str());
  if (o.data.empty() && (o.family != "city" || o.map_data.empty()))
    throw InputError("--data: no training data given (gen-data files; with --family city also --map-data CONFIG=FILE)");
  const ScenarioConfig config = o.scenario.load_for(o.world);
  if (o.family == "city") return train_city_family(o, config);
  if (!o.map_data.empty() || !o.resume.empty()) throw InputError("--map-data and --resume are for --family city");
  const Scenario scenario = build_scenario(config);
  const StreetGraph& g = *scenario.graph;
  const TrainingDataHeader expected = training_data_header(g, scenario.taxis, scenario.demands.front(), scenario.horizon, "", 0);
  std::vector<LabelledState> states;
  TrainingDataHeader first;
  std::string demand_name, files;
  for (size_t i = 0; i < o.data.size(); ++i) {
    TrainingData d = read_training_data(o.data[i]);
    check_training_header(d.header, expected, o.data[i], false);
    const size_t base = d.header.labeller.find(" base=");
    const std::string labeller_base =
        base == std::string::npos ? "greedy" : d.header.labeller.substr(base + 6, d.header.labeller.find(' ', base + 6) - base - 6);
    if (labeller_base != "greedy")
      throw InputError(o.data[i] + ": labelled by " + d.header.labeller +
                       "; the paper's networks see the later taxis' greedy controls and train on rollout over greedy only "
                       "(--family city learns from any expert)");
    if (i == 0) first = d.header, demand_name = d.header.demand_name;
    if (d.header.demand_name != demand_name) demand_name = "mixed";
    files += (i ? " " : "") + o.data[i];
    std::printf("%s: %zu states, demand %s, %s\n", o.data[i].c_str(), d.states.size(), d.header.demand_name.c_str(),
                d.header.labeller.c_str());
    for (auto& s : d.states) states.push_back(std::move(s));
  }
  if (states.empty()) throw InputError("the training data holds no labelled state");
  const GnnSamples samples = gnn_samples(g, states, scenario.taxis);
  std::printf("%zu states -> %lld pickup samples, %lld move samples; %d epochs, batch %d\n", states.size(),
              static_cast<long long>(samples.pickup.count()), static_cast<long long>(samples.move.count()), o.train.epochs,
              o.train.batch);
  const auto start = std::chrono::steady_clock::now();
  const GnnTrainResult r = train_gnn(samples, gcn_adjacency(g), o.train, [](const EpochStats& e) {
    std::printf("  %-6s epoch %3d  loss %.4f / validation %.4f  accuracy %.3f / validation %.3f  (%.1f s)\n",
                e.network.c_str(), e.epoch, e.train_loss, e.validation_loss, e.train_accuracy, e.validation_accuracy,
                e.seconds);
    std::fflush(stdout);
  });
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  GnnModel model;
  GnnModelInfo& info = model.info;
  info.map_name = map_name(g);
  info.map_hash = map_hash(g);
  info.nodes = g.num_nodes();
  info.agents = scenario.taxis;
  info.feature_layout = kFeatureLayoutVersion;
  info.demand_name = demand_name;
  info.epoch_s = first.epoch_s;
  for (const DemandModel& d : scenario.demands)
    if (d.name == demand_name) {
      info.eta = d.eta.probabilities();
      info.eta_epoch_s = d.epoch_s;
      info.requests_per_hour = d.requests_per_hour();
    }
  info.data = files;
  info.samples = samples.pickup.count() + samples.move.count();
  std::ostringstream t;
  t << "epochs=" << o.train.epochs << " batch=" << o.train.batch << " pickup_lr=" << o.train.pickup_lr
    << " move_lr=" << o.train.move_lr << " weight_decay=" << o.train.weight_decay << " validation=" << o.train.validation
    << " seed=" << o.train.seed << " pickup=" << o.pickup_gcn << "/" << o.pickup_mlp << " move=" << o.move_gcn << "/"
    << o.move_mlp << " labeller=" << first.labeller << " seconds=" << static_cast<int>(secs);
  info.training = t.str();
  info.pickup_accuracy = r.pickup.accuracy;
  info.move_accuracy = r.move.accuracy;
  info.created = utc_now();
  model.pickup = r.pickup.net;
  model.move = r.move.net;
  save_gnn_model(o.out, model);
  write_curves(o.out, r.curve);
  const auto size = [&](const char* f) { return std::filesystem::file_size(o.out + "/" + f) / 1024.0; };
  std::printf("model -> %s (pickup %s, %lld weights, %.0f KiB; move %s, %lld weights, %.0f KiB)\n"
              "validation accuracy: pickup %.3f on %lld samples, move %.3f on %lld samples; %.1f s\n",
              o.out.c_str(), model.pickup.architecture().describe().c_str(),
              static_cast<long long>(model.pickup.parameter_count()), size("pickup.net"),
              model.move.architecture().describe().c_str(), static_cast<long long>(model.move.parameter_count()),
              size("move.net"), r.pickup.accuracy, static_cast<long long>(r.pickup.validation), r.move.accuracy,
              static_cast<long long>(r.move.validation), secs);
  return 0;
}

}  // namespace

Command add_train_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("train", "Train the GNN pickup and move networks on gen-data files (libtorch, CPU)");
  auto o = std::make_shared<TrainCommandOptions>();
  o->scenario.add_to(*cmd);
  cmd->add_option("--data", o->data, "training-data files of gen-data (the scenario's map and fleet size)");
  cmd->add_option("--family", o->family,
                  "paper: the paper's networks, one map and fleet size (default); city: one size-independent network "
                  "for any map and fleet (docs/learning.md)")
      ->check(CLI::IsMember({"paper", "city"}));
  cmd->add_option("--map-data", o->map_data,
                  "city: CONFIG.toml=DATA.txt, data of another map (repeatable; several maps in one training set)");
  cmd->add_option("--resume", o->resume, "city: start from this city model's weights (a DAgger round, more epochs)");
  cmd->add_option("--hidden", o->city.arch.hidden, "city: width of the junction embeddings (default 32)")->check(CLI::Range(1, 1024));
  cmd->add_option("--layers", o->city.arch.layers, "city: message-passing layers (default 2; the ego network is one hop more)")
      ->check(CLI::Range(0, 16));
  cmd->add_option("--head", o->city.arch.head, "city: hidden width of the move and pickup heads (default 64)")->check(CLI::Range(1, 1024));
  cmd->add_option("--lr", o->city.lr, "city: Adam learning rate (default 0.002)")->check(CLI::PositiveNumber);
  cmd->add_option("--out", o->out, "model directory to write")->required();
  add_world_option(*cmd, o->world, "the planning model the data was made for (default: model)");
  cmd->add_option("--epochs", o->train.epochs, "passes over the data; the epoch of lowest validation loss is kept (default 40)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--batch", o->train.batch, "samples per Adam step (default 128)")->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--pickup-lr", o->train.pickup_lr, "Adam learning rate of the pickup network (paper: 0.005)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--move-lr", o->train.move_lr, "Adam learning rate of the move network (paper: 0.002)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--weight-decay", o->train.weight_decay, "Adam weight decay (paper: 1e-5)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--validation", o->train.validation, "share of the states held out for validation (default 0.1)")
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--train-seed", o->train.seed, "seed of initialisation, shuffling and the split (default 1)");
  cmd->add_option("--threads", o->threads, "libtorch threads (default 1: faster for these small networks)")->check(CLI::Range(1, 256));
  cmd->add_option("--pickup-gcn", o->pickup_gcn, "widths of the pickup network's 3 graph convolutions (default 8,8,8)");
  cmd->add_option("--pickup-mlp", o->pickup_mlp, "hidden widths of its 3 linear layers (2 values; default 32,16)");
  cmd->add_option("--move-gcn", o->move_gcn, "widths of the move network's 2 graph convolutions (default 32,32)");
  cmd->add_option("--move-mlp", o->move_mlp, "hidden widths of its 4 linear layers (3 values; default 128,64,64)");
  return [o] { return train(*o); };
}

}  // namespace fleetplay
