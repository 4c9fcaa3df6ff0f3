#include "demand/cabspotting.h"

#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "util/input_error.h"
#include "util/thread_pool.h"
#include "util/progress.h"

namespace fleetplay {
namespace fs = std::filesystem;
namespace {

constexpr size_t kMaxExamples = 20;

struct Point {
  double lat, lon;
  int64_t time;
  int occupied;
  int64_t line;
};

std::string read_trace(const fs::path& path) {
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files too
  if (!f) throw InputError(path.string(), 0, "cannot open the trace");
  std::string text;
  char buf[1 << 16];
  for (int n; (n = gzread(f, buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(n));
  int err = 0;
  const char* msg = gzerror(f, &err);
  const std::string message = msg ? msg : "";
  gzclose(f);
  if (err != Z_OK && err != Z_STREAM_END) throw InputError(path.string(), 0, "cannot read the trace: " + message);
  return text;
}

void bad(TripImportReport& r, int64_t& counter, const std::string& name, int64_t line, const std::string& why) {
  ++counter;
  if (r.examples.size() < kMaxExamples) r.examples.push_back(name + ":" + std::to_string(line) + ": " + why);
}

// Splits one line into fields; returns the count (stops counting at 5).
int split(const char* b, const char* e, const char* (&start)[5], const char* (&end)[5]) {
  int n = 0;
  const char* p = b;
  while (p < e) {
    while (p < e && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    if (p >= e) break;
    const char* s = p;
    while (p < e && *p != ' ' && *p != '\t' && *p != '\r') ++p;
    if (n < 5) start[n] = s, end[n] = p;
    ++n;
    if (n > 5) break;
  }
  return n;
}

template <class T>
bool number(const char* b, const char* e, T* out) {
  const auto r = std::from_chars(b, e, *out);
  return r.ec == std::errc() && r.ptr == e;
}

int map_end(const StreetGraph& g, const NetProjection& proj, double lat, double lon, double max_distance_m) {
  double x, y, d;
  proj.to_net(lon, lat, &x, &y);
  const int node = g.nearest_node(x, y, &d);
  return d <= max_distance_m ? node : -1;
}

}  // namespace

void trips_of_trace(const std::string& text, const std::string& name, const StreetGraph& graph,
                    const NetProjection& projection, double max_distance_m, std::vector<Trip>& out,
                    TripImportReport& report) {
  std::vector<Point> points;
  const char* p = text.data();
  const char* end = p + text.size();
  int64_t line = 0;
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    const char* e = nl ? nl : end;
    ++line;
    const char *fs_[5], *fe[5];
    const int n = split(p, e, fs_, fe);
    p = nl ? nl + 1 : end;
    if (n == 0) continue;  // blank line
    ++report.lines;
    if (n != 4) {
      bad(report, report.bad_fields, name, line, "expected 4 fields (latitude longitude occupancy time), got " + std::to_string(n));
      continue;
    }
    Point pt;
    pt.line = line;
    if (!number(fs_[0], fe[0], &pt.lat) || !number(fs_[1], fe[1], &pt.lon) || !number(fs_[2], fe[2], &pt.occupied) ||
        !number(fs_[3], fe[3], &pt.time) || (pt.occupied != 0 && pt.occupied != 1) || !(pt.time > 0 && pt.time < 1e11)) {
      bad(report, report.bad_numbers, name, line, "expected numbers: latitude longitude occupancy(0/1) unix_time (seconds after 1970)");
      continue;
    }
    if (!(pt.lat >= -90 && pt.lat <= 90 && pt.lon >= -180 && pt.lon <= 180)) {
      bad(report, report.bad_coordinates, name, line, "coordinates outside the planet");
      continue;
    }
    points.push_back(pt);
  }
  if (points.size() >= 2 && points.front().time > points.back().time) std::reverse(points.begin(), points.end());
  // Drop points whose time runs against the file's direction.
  std::vector<Point> series;
  series.reserve(points.size());
  for (const Point& pt : points) {
    if (!series.empty() && pt.time < series.back().time) {
      bad(report, report.time_backwards, name, pt.line, "time goes backwards");
      continue;
    }
    series.push_back(pt);
  }
  report.points += static_cast<int64_t>(series.size());
  int previous = -1;  // unknown before the first point: a trace starting occupied has no pickup
  const Point* start = nullptr;
  for (const Point& pt : series) {
    if (previous == 0 && pt.occupied == 1) start = &pt;
    if (previous == 1 && pt.occupied == 0 && start) {
      ++report.trips;
      Trip t;
      t.request_time_s = static_cast<double>(start->time);
      t.dropoff_time_s = static_cast<double>(pt.time);
      t.pickup_lat = start->lat, t.pickup_lon = start->lon;
      t.dropoff_lat = pt.lat, t.dropoff_lon = pt.lon;
      t.pickup_node = map_end(graph, projection, start->lat, start->lon, max_distance_m);
      t.dropoff_node = map_end(graph, projection, pt.lat, pt.lon, max_distance_m);
      if (t.pickup_node >= 0 || t.dropoff_node >= 0) {
        ++report.in_map;
        if (t.pickup_node >= 0 && t.dropoff_node >= 0) ++report.both_ends;
        else if (t.pickup_node >= 0) ++report.pickup_only;
        else ++report.dropoff_only;
        out.push_back(t);
      }
      start = nullptr;
    }
    previous = pt.occupied;
  }
}

std::vector<Trip> import_cabspotting(const StreetGraph& graph, const NetProjection& projection,
                                     const TripImportOptions& options, TripImportReport* report) {
  if (!projection.georeferenced()) throw InputError(graph.source(), 0, "cannot place GPS points: " + projection.why_not());
  if (!fs::is_directory(options.dir)) throw InputError(options.dir, 0, "not a folder of cabspotting traces");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(options.dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.rfind("new_", 0) == 0 &&
        (name.size() > 4 && (name.substr(name.size() - 4) == ".txt" || name.substr(name.size() - 7) == ".txt.gz")))
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(options.dir, 0, "no trace files new_*.txt or new_*.txt.gz");
  std::vector<std::vector<Trip>> per_file(files.size());
  std::vector<TripImportReport> per_report(files.size());
  std::vector<std::string> errors(files.size());
  Progress progress("import-trips", static_cast<int>(files.size()), options.progress);
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i; (i = next.fetch_add(1)) < files.size();) {
      try {
        trips_of_trace(read_trace(files[i]), files[i].string(), graph, projection, options.max_distance_m,
                       per_file[i], per_report[i]);
      } catch (const InputError& e) {
        errors[i] = e.what();
      }
      progress.tick();
    }
  };
  ThreadPool(std::max(1, options.threads)).run_on_all([&](int) { worker(); });
  progress.finish();
  for (const auto& e : errors)
    if (!e.empty()) throw InputError(e);
  TripImportReport total;
  std::vector<Trip> trips;
  for (size_t i = 0; i < files.size(); ++i) {
    const TripImportReport& r = per_report[i];
    total.lines += r.lines, total.points += r.points;
    total.bad_fields += r.bad_fields, total.bad_numbers += r.bad_numbers;
    total.bad_coordinates += r.bad_coordinates, total.time_backwards += r.time_backwards;
    for (const auto& x : r.examples)
      if (total.examples.size() < kMaxExamples) total.examples.push_back(x);
    total.trips += r.trips, total.in_map += r.in_map, total.both_ends += r.both_ends;
    total.pickup_only += r.pickup_only, total.dropoff_only += r.dropoff_only;
    trips.insert(trips.end(), per_file[i].begin(), per_file[i].end());
  }
  total.files = static_cast<int>(files.size());
  std::stable_sort(trips.begin(), trips.end(),
                   [](const Trip& a, const Trip& b) { return a.request_time_s < b.request_time_s; });
  if (report) *report = total;
  return trips;
}

void write_trips_csv(const std::string& path, const std::vector<Trip>& trips) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, std::string("cannot write trips: ") + std::strerror(errno));
  out << "request_time_s,dropoff_time_s,pickup_node,dropoff_node,pickup_lat,pickup_lon,dropoff_lat,dropoff_lon\n";
  char buf[256];
  for (const Trip& t : trips) {
    std::snprintf(buf, sizeof buf, "%.0f,%.0f,%d,%d,%.5f,%.5f,%.5f,%.5f\n", t.request_time_s, t.dropoff_time_s,
                  t.pickup_node, t.dropoff_node, t.pickup_lat, t.pickup_lon, t.dropoff_lat, t.dropoff_lon);
    out << buf;
  }
  out.flush();  // a full disk shows here, not in the destructor
  if (!out) throw InputError(path, 0, "error while writing trips");
}

std::vector<Trip> read_trips_csv(const std::string& path, int num_nodes) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the trips file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("request_time_s,dropoff_time_s,pickup_node,dropoff_node", 0) != 0)
    throw InputError(path, 1, "expected the trips.csv header (request_time_s,dropoff_time_s,pickup_node,...)");
  std::vector<Trip> trips;
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    Trip t;
    if (std::sscanf(line.c_str(), "%lf,%lf,%d,%d,%lf,%lf,%lf,%lf", &t.request_time_s, &t.dropoff_time_s, &t.pickup_node,
                    &t.dropoff_node, &t.pickup_lat, &t.pickup_lon, &t.dropoff_lat, &t.dropoff_lon) != 8)
      throw InputError(path, line_no, "expected 8 comma-separated numbers");
    if (!std::isfinite(t.request_time_s) || !std::isfinite(t.dropoff_time_s) || t.dropoff_time_s < t.request_time_s)
      throw InputError(path, line_no, "expected finite unix times with the dropoff not before the pickup");
    if (t.pickup_node < -1 || t.pickup_node >= num_nodes || t.dropoff_node < -1 || t.dropoff_node >= num_nodes)
      throw InputError(path, line_no, "node index outside the network's " + std::to_string(num_nodes) +
                                          " nodes: were these trips imported for another net?");
    trips.push_back(t);
  }
  return trips;
}

}  // namespace fleetplay
