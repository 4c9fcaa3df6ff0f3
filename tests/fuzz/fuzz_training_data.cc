// A training-data file (`gen-data`'s output, `train`'s input): header and labelled states.
#include "fuzz_support.h"
#include "learn/training_data.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fleetplay;
  const std::string path = fuzz::input_file(data, size, "training.txt");
  try {
    (void)read_training_data(path);
  } catch (const InputError&) {
  }
  return 0;
}
