#include "learn/gnn_policy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <mutex>

#include "demand/demand_model.h"
#include "learn/load_once.h"
#include "util/data_dir.h"
#include "learn/switching_policy.h"
#include "policy/core_policies.h"
#include "policy/greedy.h"
#include "policy/registry.h"
#include "policy/rollout.h"
#include "util/input_error.h"

namespace fleetplay {

GnnPolicy::GnnPolicy(const PlanningModel& model, std::shared_ptr<const GnnModel> gnn, int agents, int batch,
                     const DemandModel* demand, double epoch_s)
    : model_(&model), features_(model.graph(), agents), batch_(std::max(1, batch)), demand_(demand), epoch_s_(epoch_s) {
  set_model(std::move(gnn));
  rows_.reserve(batch_);
  others_.reserve(batch_);
}

void GnnPolicy::set_model(std::shared_ptr<const GnnModel> gnn) {
  check_model_fits(*gnn, model_->graph(), features_.shape().agents,
                   gnn->info.dir.empty() ? "model of " + gnn->info.map_name : gnn->info.dir);
  gnn_ = std::move(gnn);
  if (gnn_->is_city()) {
    const int hops = gnn_->city.architecture().hops();
    if (!demand_) throw std::invalid_argument("a city GNN model needs the planning demand");
    if (!city_features_ || city_features_->hops() != hops) city_features_.emplace(model_->graph(), *demand_, epoch_s_, hops);
    return;
  }
  if (!adjacency_) {
    adjacency_ = std::make_shared<const GcnAdjacency>(gcn_adjacency(model_->graph()));
    const FeatureShape& s = features_.shape();
    node_.resize(static_cast<size_t>(batch_) * s.node_values());
    global_.resize(static_cast<size_t>(batch_) * s.global());
    logits_.resize(static_cast<size_t>(batch_) * s.nodes);
  }
  pickup_shared_ = std::make_shared<const GcnSharedRows>(gnn_->pickup.shared_rows(*adjacency_));
  move_shared_ = std::make_shared<const GcnSharedRows>(gnn_->move.shared_rows(*adjacency_));
}

void GnnPolicy::decide(const State& state, Rng& rng, Controls& out) {
  out.resize(state.agents.size());
  const State* one = &state;
  decide_batch(&one, 1, rng, out.data());
}

void GnnPolicy::decide_batch(const State* const* states, int n, Rng& /*rng*/, Control* out) {
  const int m = features_.shape().agents;
  for (int first = 0; first < n; first += batch_) {
    const int count = std::min(batch_, n - first);
    decide_chunk(states + first, count, out + static_cast<size_t>(first) * m);
  }
}

void GnnPolicy::decide_city(const State& x, Control* out) {
  const StreetGraph& g = model_->graph();
  const int m = static_cast<int>(x.agents.size());
  GreedyPolicy::decide_all(g, x, out);  // mu^(l+1..m)
  for (int l = 0; l < m; ++l) {
    const Agent& a = x.agents[l];
    if (!a.available()) continue;
    city_features_->compute(x, l, out, city_input_);
    const float logit = gnn_->city.forward(city_input_, city_input_.can_board, city_scores_, city_ws_);
    if (city_input_.can_board && logit > 0.0f) {
      out[l] = Control::pickup();
      continue;
    }
    int best = 0;  // stay first: ties keep it
    for (int c = 1; c < city_input_.candidates(); ++c)
      if (city_scores_[c] > city_scores_[best]) best = c;
    out[l] = best == 0 ? Control::stay() : Control::move(city_input_.junction[city_input_.candidate[best]]);
  }
}

void GnnPolicy::decide_chunk(const State* const* states, int n, Control* out) {
  const StreetGraph& g = model_->graph();
  const FeatureShape& s = features_.shape();
  const int m = s.agents;
  for (int i = 0; i < n; ++i) {
    if (static_cast<int>(states[i]->agents.size()) != m)
      throw std::invalid_argument("the GNN model is for " + std::to_string(m) + " taxis, the state has " +
                                  std::to_string(states[i]->agents.size()));
    if (gnn_->is_city()) {
      decide_city(*states[i], out + static_cast<size_t>(i) * m);
      continue;
    }
    GreedyPolicy::decide_all(g, *states[i], out + static_cast<size_t>(i) * m);  // mu^(l+1..m)
  }
  if (gnn_->is_city()) return;
  for (int l = 0; l < m; ++l) {
    // Rows: the states where agent l is free, those where it may board first (one pass: the
    // others are collected behind and appended).
    rows_.clear();
    others_.clear();
    for (int i = 0; i < n; ++i) {
      if (!states[i]->agents[l].available()) continue;
      (PlanningModel::can_board(*states[i], l, out + static_cast<size_t>(i) * m) ? rows_ : others_).push_back(i);
    }
    const int can_board = static_cast<int>(rows_.size());
    rows_.insert(rows_.end(), others_.begin(), others_.end());
    if (rows_.empty()) continue;
    const int rows = static_cast<int>(rows_.size());
    for (int r = 0; r < rows; ++r) {
      const int i = rows_[r];
      features_.compute(*states[i], l, out + static_cast<size_t>(i) * m, node_.data() + static_cast<size_t>(r) * s.node_values(),
                        global_.data() + static_cast<size_t>(r) * s.global());
    }
    int decided = 0;  // rows_[0..can_board) that board
    boards_.assign(rows, 0);
    if (can_board > 0) {
      gnn_->pickup.forward(*adjacency_, node_.data(), global_.data(), can_board, logits_.data(), ws_, pickup_shared_.get());
      for (int r = 0; r < can_board; ++r)
        if (logits_[r] > 0.0f) {
          out[static_cast<size_t>(rows_[r]) * m + l] = Control::pickup();
          boards_[r] = 1;
          ++decided;
        }
    }
    if (decided == rows) continue;
    gnn_->move.forward(*adjacency_, node_.data(), global_.data(), rows, logits_.data(), ws_, move_shared_.get());
    for (int r = 0; r < rows; ++r) {
      if (boards_[r]) continue;
      const int i = rows_[r];
      const int node = states[i]->agents[l].node;
      const float* score = logits_.data() + static_cast<size_t>(r) * s.nodes;
      const int32_t street = states[i]->agents[l].street;
      int best = node;  // stay first: ties keep it
      for (int k = 0; k < g.out_degree(node); ++k) {
        const int32_t j = g.neighbour(node, k);
        if (score[j] > score[best] && g.may_take(street, node, k)) best = j;
      }
      out[static_cast<size_t>(i) * m + l] = best == node ? Control::stay() : Control::move(best);
    }
  }
}

std::string default_model_library(const StreetGraph& graph, int agents) {
  return (std::filesystem::path(data_dir()) / "models" / (map_name(graph) + "-" + std::to_string(agents) + "taxis"))
      .string();
}

std::string default_gnn_model_dir(const StreetGraph& graph, int agents, const std::string& demand_name) {
  return (std::filesystem::path(default_model_library(graph, agents)) / demand_name).string();
}

std::string resolve_gnn_model_dir(const std::string& value, const StreetGraph& graph, int agents,
                                  const std::string& demand_name) {
  namespace fs = std::filesystem;
  if (value != "auto") {
    // A folder of models by level (what `train --out DIR/LEVEL` makes for several levels).
    if (!fs::exists(fs::path(value) / "model.toml") && fs::exists(fs::path(value) / demand_name / "model.toml"))
      return (fs::path(value) / demand_name).string();
    return value;
  }
  const std::string dir = default_gnn_model_dir(graph, agents, demand_name);
  if (!std::filesystem::exists(std::filesystem::path(dir) / "model.toml"))
    throw InputError("gnn.model=auto: no trained model for map " + map_name(graph) + " with " + std::to_string(agents) +
                     " taxis at demand '" + demand_name + "' (looked in " + dir +
                     "); train one (fleetplay gen-data, fleetplay train) and pass --param gnn.model=DIR");
  return dir;
}

std::shared_ptr<const GnnModel> shared_gnn_model(const std::string& dir) {
  return load_once<GnnModel>(dir, load_gnn_model);
}

namespace {

std::unique_ptr<Policy> make_gnn(const PolicyEnv& env, const std::string& model_value, int batch) {
  if (env.agents <= 0) throw InputError("the gnn policy needs the fleet size when it is built");
  const std::string dir = resolve_gnn_model_dir(model_value, env.model->graph(), env.agents, env.demand->name);
  std::shared_ptr<const GnnModel> gnn = shared_gnn_model(dir);
  auto policy = std::make_unique<GnnPolicy>(*env.model, gnn, env.agents, batch, env.demand, env.epoch_s);  // checks the fit
  // Another epoch length changes what a move and a request rate mean, and a city model may run
  // on a map it never saw: usable, but said (once).
  static std::mutex mutex;
  static std::set<std::string> warned;
  std::lock_guard<std::mutex> lock(mutex);
  if (std::abs(gnn->info.epoch_s - env.epoch_s) > 1e-9 && warned.insert(dir).second)
    std::fprintf(stderr, "note: GNN model %s was trained with %g s epochs, this world decides every %g s\n", dir.c_str(),
                 gnn->info.epoch_s, env.epoch_s);
  if (gnn->is_city() && !trained_on_map(*gnn, env.model->graph()) && warned.insert(dir + "\n map").second)
    std::fprintf(stderr, "note: city GNN model %s was trained on %s, not on this map (%s): running it here\n", dir.c_str(),
                 gnn->info.trained_on.c_str(), map_name(env.model->graph()).c_str());
  return policy;
}

}  // namespace

namespace {

// The GNN's own options (gnn, and online play's base policy).
struct GnnOptions {
  std::string model = "auto";
  int batch = 32;
  bool switching = true;  // change networks when switching.library is set
};

void declare_gnn_options(OptionTable<GnnOptions>& t) {
  t.text("model", &GnnOptions::model,
         "model directory (fleetplay train --out), a folder of them by level (DIR/LEVEL), or auto: "
         "models/MAP-MTAXIS/LEVEL of the data folder");
  t.integer("batch", &GnnOptions::batch, 1, 4096, "states per batched forward in a lookahead").hidden();
  t.choice("switching", &GnnOptions::switching, {{"auto", true}, {"off", false}},
           "auto: change networks by Wasserstein distance when switching.library is set (Sec. III-C); off: keep this "
           "one (a fixed-network baseline beside the switching policy)");
}

const OptionTable<GnnOptions>& gnn_table() {
  static const OptionTable<GnnOptions> t = [] {
    OptionTable<GnnOptions> t{GnnOptions{}};
    declare_gnn_options(t);
    return t;
  }();
  return t;
}

// Online play: rollout's lookahead over the GNN (200 samples: its base is already rollout's
// decision, approximated) and the GNN's own options.
const OptionTable<RolloutOptions>& online_play_table() {
  static const OptionTable<RolloutOptions> t = [] {
    RolloutOptions preset;
    preset.samples = 200;
    preset.base = "gnn";
    // Its 200 samples are noisier than rollout's 5000, and its base control is already
    // rollout's, approximated: a candidate must beat it by a standard error.
    preset.deviate_z = 1;
    // The GNN decides the first 3 steps of each trajectory and greedy the rest: as little wait
    // as the paper's GNN at every step, at a quarter of the time (docs/decisions.md).
    preset.gnn_steps = 3;
    OptionTable<RolloutOptions> t = lookahead_options(preset);
    t.integer_or("gnn_steps", &RolloutOptions::gnn_steps, "all", -1, 0, 1000,
                 "lookahead steps the GNN decides; greedy decides the later ones (a GNN step costs hundreds of greedy "
                 "ones). all: every step (the paper's tables)");
    return t;
  }();
  return t;
}

std::vector<PolicyParamInfo> concatenated(std::vector<PolicyParamInfo> a, const std::vector<PolicyParamInfo>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

void register_learned_policies(PolicyRegistry& r) {
  r.add({"gnn", "graph-convolution approximation of one-agent-at-a-time rollout, trained offline (Sec. III-B)",
         gnn_table().params(), true},
        [](const PolicyEnv& env) -> std::unique_ptr<Policy> {
          const GnnOptions o = gnn_table().read(env.params, "gnn");
          if (auto switching = make_switching_if_asked(env, "gnn", o.switching)) return switching;
          return make_gnn(env, o.model, o.batch);
        });
  r.add({"online-play", "one-agent-at-a-time rollout with the GNN as its base policy (online play, Sec. III-A2)",
         concatenated(online_play_table().params(), gnn_table().params()), false},
        [](const PolicyEnv& env) -> std::unique_ptr<Policy> {
          const GnnOptions o = gnn_table().read(env.params, "online-play");
          if (auto switching = make_switching_if_asked(env, "online-play", o.switching)) return switching;
          BasePolicy base(make_gnn(env, o.model, o.batch), "gnn");
          return make_rollout(env, "online-play", base, online_play_table());
        });
  register_switching_policy(r);
}

}  // namespace fleetplay
