#pragma once
// The folder a command writes into (--out), made once its inputs have been checked: a
// command that stops on bad input leaves nothing behind.
#include <filesystem>
#include <string>
#include <system_error>

#include "util/input_error.h"

namespace fleetplay {

inline void create_output_dir(const std::string& path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) throw InputError(path, 0, "cannot create the output folder: " + error.message());
  if (!std::filesystem::is_directory(path)) throw InputError(path, 0, "is a file, not a folder for the outputs");
}

}  // namespace fleetplay
