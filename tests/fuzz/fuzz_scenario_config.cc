// The scenario TOML reader (`--config`), with every core policy's parameters.
#include "config/scenario_config.h"
#include "policy/core_policies.h"
#include "scenario/build_scenario.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fleetplay;
  const std::string path = fuzz::input_file(data, size, "scenario.toml");
  try {
    (void)load_scenario_config(path, {&core_policies(), {"model", "sumo", "sumo-scenario"}, {}, {"gnn", "online-play", "switching"}});
  } catch (const InputError&) {
  }
  return 0;
}
