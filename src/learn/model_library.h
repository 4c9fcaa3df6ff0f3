#pragma once
// A model library (Sec. III-C): trained (pickup, move) pairs, each with the p_eta it was
// trained on as the centre of its Wasserstein ambiguity set. On disk a folder holding one
// model directory per representative demand (DIR/NAME/model.toml; links are followed), e.g.
// what `train --out DIR/LEVEL` makes for several levels. The models are ordered by their
// expected requests per hour.
#include <memory>
#include <string>
#include <vector>

#include "learn/gnn_model.h"

namespace fleetplay {

struct LibraryModel {
  std::string name;  // the directory's name (its demand level)
  std::string dir;
  std::shared_ptr<const GnnModel> model;
  const std::vector<double>& centre() const { return model->info.eta; }
};

class ModelLibrary {
 public:
  // Throws InputError naming the folder when it holds no model, or models whose p_eta count
  // requests over different epoch lengths (they could not be compared).
  static ModelLibrary load(const std::string& dir);

  const std::string& dir() const { return dir_; }
  const std::vector<LibraryModel>& models() const { return models_; }
  // The epoch the centres count requests over (GnnModelInfo::eta_epoch_s), not the one the
  // networks decide at.
  double centre_epoch_s() const { return models_.front().model->info.eta_epoch_s; }
  // B: the largest support of the centres, minus one.
  int max_per_epoch() const;
  // Index of `name`, or -1.
  int find(const std::string& name) const;

 private:
  std::string dir_;
  std::vector<LibraryModel> models_;
};

}  // namespace fleetplay
