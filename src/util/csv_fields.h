#pragma once
// The comma-separated cells of one line of fleetplay's own CSV files (no quoting: none of
// their cells holds a comma). An empty cell in the middle is kept; a trailing one is not.
#include <sstream>
#include <string>
#include <vector>

namespace fleetplay {

inline std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
  return f;
}

}  // namespace fleetplay
