// A model's model.toml (metadata: map, fleet, demand p_eta, architectures) next to two
// valid networks: the metadata reader and its consistency checks.
#include "fuzz_support.h"
#include "learn/gnn_model.h"

namespace {

// The seed model's networks (trained on the 3 x 3 grid), copied beside the fuzzed
// model.toml once: the seed passes every check, so mutations reach all of them.
const std::string& model_dir() {
  static const std::string dir = [] {
    const std::string d = fleetplay::fuzz::scratch_dir() + "/model";
    std::filesystem::create_directories(d);
    for (const char* net : {"pickup", "move"})
      std::filesystem::copy_file(std::string(FLEETPLAY_FUZZ_SEEDS) + "/fuzz_gnn_network/grid3-" + net + ".net",
                                 d + "/" + net + ".net", std::filesystem::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fleetplay;
  const std::string dir = model_dir();
  fuzz::input_file(data, size, "model/model.toml");
  try {
    const GnnModel m = load_gnn_model(dir);
    check_model_fits(m, fuzz::grid3(), m.info.agents, dir);
  } catch (const InputError&) {
  }
  return 0;
}
