#pragma once
// A PNG bar chart of table.md's numbers (normalised wait per policy, grouped by demand
// level), drawn by gnuplot: people compare bars faster than digits.
#include <string>
#include <vector>

#include "run/evaluation.h"

namespace fleetplay {

// Writes DIR/chart.dat, DIR/chart.gp and, when gnuplot is installed, DIR/chart.png.
// Returns false (and says why in `message`) when no PNG could be drawn.
bool write_chart(const std::vector<ResultRow>& rows, const std::string& dir, const std::string& title,
                 std::string* message);

}  // namespace fleetplay
