#pragma once
// A trained (pickup, move) network pair and what it was trained on, one directory each:
//   DIR/model.toml   metadata (map, fleet size, feature layout, p_eta, data, training, accuracy)
//   DIR/pickup.net   P(pickup | F(x, l)), one logit
//   DIR/move.net     one score per node; the agent's own node means "stay"
// A model of the paper's family fits one street graph (its junction ids and streets, hashed)
// and one fleet size (the features have one presence channel per taxi). A model of the
// size-independent family (family = "city") holds one network instead,
//   DIR/city.net     city_network.h: move scores and the pickup logit
// that runs on any map and fleet; it says which maps it was trained on (running elsewhere is
// allowed and reported).
#include <cstdint>
#include <string>
#include <vector>

#include "learn/city_network.h"
#include "learn/gnn_network.h"

namespace fleetplay {

class StreetGraph;

struct GnnModelInfo {
  std::string family = "paper";  // "paper" (pickup.net, move.net) or "city" (city.net)
  std::string trained_on;        // city: the maps of its training data, "name:hash" comma-separated
  std::string map_name;  // the net's file stem, for messages
  std::string map_hash;  // topology hash (map_hash()), what is checked
  int nodes = 0, agents = 0;
  int feature_layout = 0;
  std::string demand_name;
  double epoch_s = 60;      // the decision epoch the labels were made at
  std::vector<double> eta;  // p_eta over {0..B} of the demand the labels were made with
  // The epoch eta counts requests over: the demand file's (a minute), also for a model that
  // decides every 8 s in world sumo, so that libraries compare demands per minute as Sec.
  // III-C does (per 8 s every hour's p_eta is nearly all 0 and 1, closer than theta).
  double eta_epoch_s = 60;
  double requests_per_hour = 0;
  std::string data;         // the training-data files
  int64_t samples = 0;      // labelled (state, agent) pairs used
  std::string training;     // the training configuration, one line
  double pickup_accuracy = 0, move_accuracy = 0;  // on the validation split
  std::string created;      // UTC date
  std::string dir;          // where load_gnn_model read it (not stored), for messages
  // FNV-1a over the bytes of pickup.net and move.net (load_gnn_model; not stored): names the
  // networks wherever the folder is, and tells a model retrained in place from the old one.
  std::string weights_hash;
};

struct GnnModel {
  GnnModelInfo info;
  GnnNetwork pickup, move;  // family "paper"
  CityNetwork city;         // family "city"
  bool is_city() const { return info.family == "city"; }
};

// Stable over runs and machines: FNV-1a over the junction ids and the streets (from, to, id).
std::string map_hash(const StreetGraph& graph);
// "downtown" for .../downtown.net.xml.
std::string map_name(const StreetGraph& graph);

void save_gnn_model(const std::string& dir, const GnnModel& model);
// Throws InputError naming the file for a missing, damaged or inconsistent model.
GnnModel load_gnn_model(const std::string& dir);
// Throws InputError naming both maps (or both fleet sizes) when a paper-family model does not
// fit; a city model fits every map and fleet.
void check_model_fits(const GnnModel& model, const StreetGraph& graph, int agents, const std::string& dir);
// Whether a city model's training data included this map.
bool trained_on_map(const GnnModel& model, const StreetGraph& graph);

}  // namespace fleetplay
