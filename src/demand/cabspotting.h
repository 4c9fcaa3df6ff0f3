#pragma once
// `fleetplay import-trips`: taxi trips from the CRAWDAD cabspotting GPS traces
// (one file per cab, lines "latitude longitude occupancy unix_time", plain or .gz).
//
// Each file is a time series, newest first in the originals; either direction is read
// (told by its first and last valid times). A pickup is an occupancy change 0 -> 1 (the
// first occupied point), the dropoff the next change 1 -> 0 (the first free point). An end
// lies in the map when it is within `max_distance_m` of a graph node, and is then mapped to
// the nearest node through the net's projection. Trips with at least one end in the map
// are kept, the other end -1 when outside.
//
// Bad lines are skipped, counted and reported with file and line: a wrong field count,
// non-numbers (a unix time not after 1970 included), an occupancy other than 0/1, coordinates
// outside the planet, and time going backwards (a line whose time runs against its file's
// direction).
#include <cstdint>
#include <string>
#include <vector>

#include "demand/trip.h"
#include "graph/projection.h"
#include "graph/street_graph.h"

namespace fleetplay {

struct TripImportOptions {
  std::string dir;              // a folder of trace files (new_*.txt or new_*.txt.gz)
  double max_distance_m = 100;  // an end farther from every node lies outside the map
  int threads = 2;
  bool progress = false;
};

struct TripImportReport {
  int files = 0;
  int64_t lines = 0, points = 0;
  int64_t bad_fields = 0, bad_numbers = 0, bad_coordinates = 0, time_backwards = 0;
  std::vector<std::string> examples;  // the first bad lines, "file:line: reason"
  int64_t trips = 0;                  // all trips in the traces
  int64_t in_map = 0, both_ends = 0, pickup_only = 0, dropoff_only = 0;
  int64_t bad_lines() const { return bad_fields + bad_numbers + bad_coordinates + time_backwards; }
};

// Trips of every trace in `options.dir`, sorted by request time (ties in file-name order).
std::vector<Trip> import_cabspotting(const StreetGraph& graph, const NetProjection& projection,
                                     const TripImportOptions& options, TripImportReport* report);

// The trips of one trace's text (tests and the importer); `name` for messages.
void trips_of_trace(const std::string& text, const std::string& name, const StreetGraph& graph,
                    const NetProjection& projection, double max_distance_m, std::vector<Trip>& out,
                    TripImportReport& report);

// trips.csv (docs/files.md); node columns are graph node indices, -1 outside.
void write_trips_csv(const std::string& path, const std::vector<Trip>& trips);
std::vector<Trip> read_trips_csv(const std::string& path, int num_nodes);

}  // namespace fleetplay
