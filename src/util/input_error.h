#pragma once
// Errors in what the user gave us (files, options, configs). The CLI turns these into
// exit code 2 with a message of the form "FILE:LINE: what was expected".
#include <stdexcept>
#include <string>

namespace fleetplay {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  // "file:line: message" (line omitted when 0).
  InputError(const std::string& file, long line, const std::string& message)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                           message) {}
};

}  // namespace fleetplay
