#include "learn/model_library.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "learn/gnn_policy.h"
#include "util/input_error.h"

namespace fleetplay {

ModelLibrary ModelLibrary::load(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw InputError(dir + ": no such model library (a folder of model directories)");
  if (fs::exists(fs::path(dir) / "model.toml"))
    throw InputError(dir + ": this is one model, not a library; a library is a folder of model directories");
  ModelLibrary library;
  library.dir_ = dir;
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(dir))
    if (fs::is_directory(entry.path()) && fs::exists(entry.path() / "model.toml")) dirs.push_back(entry.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& d : dirs)
    library.models_.push_back({d.filename().string(), d.string(), shared_gnn_model(d.string())});
  if (library.models_.empty()) throw InputError(dir + ": the model library holds no model (DIR/NAME/model.toml)");
  const LibraryModel& first = library.models_.front();
  for (const auto& m : library.models_)
    if (std::abs(m.model->info.eta_epoch_s - first.model->info.eta_epoch_s) > 1e-9)
      throw InputError(dir + ": models " + first.name + " and " + m.name + " count requests over different epochs (" +
                       std::to_string(first.model->info.eta_epoch_s) + " s and " + std::to_string(m.model->info.eta_epoch_s) +
                       " s): their demands cannot be compared");
  std::stable_sort(library.models_.begin(), library.models_.end(), [](const LibraryModel& a, const LibraryModel& b) {
    return a.model->info.requests_per_hour < b.model->info.requests_per_hour;
  });
  return library;
}

int ModelLibrary::max_per_epoch() const {
  size_t n = 1;
  for (const auto& m : models_) n = std::max(n, m.centre().size());
  return static_cast<int>(n) - 1;
}

int ModelLibrary::find(const std::string& name) const {
  for (size_t i = 0; i < models_.size(); ++i)
    if (models_[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace fleetplay
