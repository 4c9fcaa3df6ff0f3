#pragma once
// `fleetplay report`: one Markdown page with pictures for an evaluation's folder, what a
// person reads instead of the CSV files:
//   the normalised table and its bar chart (results.csv);
//   each policy's distribution of waits and its quantiles (requests.csv);
//   the mean wait by hour when the episodes span hours;
//   a map of the junctions where requests waited longest (the net's coordinates);
//   the decision times per episode; the model switches (switches.csv), when there are any.
// Written as DIR/report.md with its pictures (and their gnuplot data and scripts) in
// DIR/report/.
#include <string>
#include <vector>

namespace fleetplay {

class StreetGraph;

struct ReportOutcome {
  std::string page;                  // DIR/report.md
  std::vector<std::string> pictures;  // the PNGs drawn
  std::vector<std::string> notes;     // what could not be drawn, and why
};

// `graph`: the map the requests' junction ids name (nullptr: no map section). Throws
// InputError for a missing or damaged results.csv or requests.csv.
ReportOutcome write_report(const std::string& dir, const StreetGraph* graph);

}  // namespace fleetplay
