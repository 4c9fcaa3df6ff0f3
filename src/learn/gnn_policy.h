#pragma once
// The offline approximation mu_hat of one-agent-at-a-time rollout (Sec. III-A2, III-B):
// agent by agent, each free agent's features F(x, l) see the controls already chosen for
// agents 1..l-1 and the greedy base controls of agents l+1..m (what the rollout that made
// the labels saw). The pickup network decides whether to board a request waiting at the
// agent's node (logit > 0); otherwise the move network's best score among the agent's
// out-neighbours and its own node ("stay") is taken.
//
// decide_batch evaluates agent l of every state of the batch in one forward, so online play
// (rollout with this policy as its base) runs each step of its lookahead as batched inference.
// The model is shared between clones; each clone has its own buffers (allocation-free once
// warm). set_model() swaps the (pickup, move) pair, e.g. for Wasserstein switching.
//
// A model of the size-independent family (GnnModel::is_city) decides the same way, agent by
// agent over the same context, from its ego-network input (city_features.h): board when the
// pickup logit is positive, else the best-scored candidate (stay first: ties keep it).
#include <memory>
#include <optional>
#include <string>

#include "learn/city_features.h"
#include "learn/gnn_features.h"
#include "learn/gnn_model.h"
#include "policy/policy.h"

namespace fleetplay {

class PolicyRegistry;

class GnnPolicy : public Policy {
 public:
  // Throws InputError when the model does not fit the graph or fleet size. A city model
  // needs the planning demand (its features read p_rho, p_delta and the rate) and the epoch.
  GnnPolicy(const PlanningModel& model, std::shared_ptr<const GnnModel> gnn, int agents, int batch = 32,
            const DemandModel* demand = nullptr, double epoch_s = 60);
  void decide(const State& state, Rng& rng, Controls& out) override;
  void decide_batch(const State* const* states, int n, Rng& rng, Control* out) override;
  int preferred_batch() const override { return batch_; }
  std::unique_ptr<Policy> clone() const override { return std::make_unique<GnnPolicy>(*this); }

  void set_model(std::shared_ptr<const GnnModel> gnn);
  const GnnModel& model() const { return *gnn_; }

 private:
  void decide_chunk(const State* const* states, int n, Control* out);
  void decide_city(const State& state, Control* out);

  const PlanningModel* model_;
  std::shared_ptr<const GnnModel> gnn_;
  std::shared_ptr<const GcnAdjacency> adjacency_;
  // The networks' rows of junctions no feature reaches (GnnNetwork::shared_rows), per model.
  std::shared_ptr<const GcnSharedRows> pickup_shared_, move_shared_;
  GnnFeatures features_;
  int batch_;
  const DemandModel* demand_;
  double epoch_s_;
  std::optional<CityFeatures> city_features_;  // for a city model
  CityInput city_input_;
  CityNetwork::Workspace city_ws_;
  std::vector<float> city_scores_;
  // Per-call buffers.
  std::vector<float> node_, global_, logits_;
  std::vector<int32_t> rows_, others_;  // state index of each batch row
  std::vector<uint8_t> boards_;         // per row: the pickup network boards
  GnnNetwork::Workspace ws_;
};

// The model a `gnn.model` value names: a model directory; a folder holding one per demand
// level (DIR/LEVEL); or "auto" for the committed model of the scenario's map, fleet size and
// demand level under data_dir()/models/.
std::string resolve_gnn_model_dir(const std::string& value, const StreetGraph& graph, int agents,
                                  const std::string& demand_name);
std::string default_gnn_model_dir(const StreetGraph& graph, int agents, const std::string& demand_name);
// Where the committed models of a map and fleet size live, one per level: models/MAP-MTAXIS
// of the data folder (also switching.library=auto).
std::string default_model_library(const StreetGraph& graph, int agents);
// The model of `dir`, read once per process and shared by every policy (and library) using it.
std::shared_ptr<const GnnModel> shared_gnn_model(const std::string& dir);

// `gnn` and `online-play` (rollout with gnn as its base policy, Sec. III-A2).
void register_learned_policies(PolicyRegistry& registry);

}  // namespace fleetplay
