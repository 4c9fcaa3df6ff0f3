#include "graph/map_import.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "util/input_error.h"
#include "util/subprocess.h"

namespace fleetplay {
namespace fs = std::filesystem;
namespace {

bool attribute(const std::string& line, const char* name, double* value) {
  const std::string key = std::string(" ") + name + "=\"";
  const auto p = line.find(key);
  if (p == std::string::npos) return false;
  *value = std::strtod(line.c_str() + p + key.size(), nullptr);
  return true;
}

std::string box_text(const GeoBox& b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.7f,%.7f,%.7f,%.7f", b.min_lon, b.min_lat, b.max_lon, b.max_lat);
  return buf;
}

void run_netconvert(const MapImportOptions& o, const std::vector<std::string>& args, const std::string& what) {
  std::vector<std::string> argv = {o.netconvert};
  argv.insert(argv.end(), args.begin(), args.end());
  const SubprocessResult r = run_subprocess(argv);
  if (!r.started)
    throw InputError("cannot run '" + o.netconvert + "': is SUMO installed (Debian package sumo)?");
  if (r.exit_code != 0) {
    std::string tail = r.output.size() > 1500 ? r.output.substr(r.output.size() - 1500) : r.output;
    throw InputError(o.osm_path, 0, what + " failed (netconvert exit code " + std::to_string(r.exit_code) + "):\n" + tail);
  }
}

// What an import creates (the folder of --out where it was missing, the intermediate files,
// the net), removed again when the import fails: a failed import leaves nothing behind.
class RemovedUnlessKept {
 public:
  void add(fs::path p) { paths_.push_back(std::move(p)); }
  void keep() { kept_ = true; }
  ~RemovedUnlessKept() {
    if (kept_) return;
    std::error_code ignored;
    for (auto it = paths_.rbegin(); it != paths_.rend(); ++it) fs::remove_all(*it, ignored);
  }

 private:
  std::vector<fs::path> paths_;
  bool kept_ = false;
};

}  // namespace

GeoBox parse_geo_box(const std::string& text) {
  GeoBox b;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &b.min_lon, &b.min_lat, &b.max_lon, &b.max_lat, &tail) != 4)
    throw InputError("--bbox expects minLon,minLat,maxLon,maxLat, got '" + text + "'");
  if (!(b.min_lon < b.max_lon && b.min_lat < b.max_lat))
    throw InputError("--bbox: the minimum must be below the maximum, got '" + text + "'");
  if (b.min_lon < -180 || b.max_lon > 180 || b.min_lat < -90 || b.max_lat > 90)
    throw InputError("--bbox: longitudes lie in [-180, 180] and latitudes in [-90, 90], got '" + text + "'");
  return b;
}

GeoBox osm_data_bounds(const std::string& osm_path) {
  std::ifstream in(osm_path);
  if (!in) throw InputError(osm_path, 0, "cannot open the OSM file");
  GeoBox b{1e9, 1e9, -1e9, -1e9};
  bool any = false;
  long line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.find("<bounds") != std::string::npos) {
      GeoBox d;
      if (attribute(line, "minlon", &d.min_lon) && attribute(line, "minlat", &d.min_lat) &&
          attribute(line, "maxlon", &d.max_lon) && attribute(line, "maxlat", &d.max_lat))
        return d;
    }
    if (line.find("<node") == std::string::npos) continue;
    double lat, lon;
    if (!attribute(line, "lat", &lat) || !attribute(line, "lon", &lon)) continue;
    any = true;
    b.min_lon = std::min(b.min_lon, lon), b.max_lon = std::max(b.max_lon, lon);
    b.min_lat = std::min(b.min_lat, lat), b.max_lat = std::max(b.max_lat, lat);
  }
  if (!any) throw InputError(osm_path, line_no, "no OpenStreetMap <node> with lat/lon found");
  return b;
}

MapImportReport import_map(const MapImportOptions& o) {
  MapImportReport report;
  report.data_bounds = osm_data_bounds(o.osm_path);
  const GeoBox& d = report.data_bounds;
  if (o.box.max_lon < d.min_lon || o.box.min_lon > d.max_lon || o.box.max_lat < d.min_lat || o.box.min_lat > d.max_lat)
    throw InputError(o.osm_path, 0, "the box " + box_text(o.box) + " lies outside the data, which covers " + box_text(d));
  const fs::path out(o.out_path);
  RemovedUnlessKept made;
  if (out.has_parent_path()) {
    fs::path missing;  // the outermost folder that does not exist yet
    for (fs::path p = out.parent_path(); !p.empty() && !fs::exists(p); p = p.parent_path()) missing = p;
    if (!missing.empty()) made.add(missing);
    fs::create_directories(out.parent_path());
  }
  const std::string cut = o.out_path + ".cut.net.xml", keep = o.out_path + ".keep.txt";
  made.add(o.out_path);
  made.add(cut);
  made.add(keep);
  run_netconvert(o,
                 {"--osm-files", o.osm_path, "--output-file", cut, "--keep-edges.in-geo-boundary", box_text(o.box),
                  "--keep-edges.by-vclass", "passenger", "--remove-edges.isolated", "true", "--junctions.join", "true",
                  "--geometry.remove", "true", "--roundabouts.guess", "true", "--tls.guess-signals", "true",
                  "--osm.all-attributes", "false", "--output.street-names", "true", "--no-warnings", "true",
                  "--xml-validation", "never"},
                 "cutting the map");
  std::unique_ptr<StreetGraph> graph;
  try {
    graph = std::make_unique<StreetGraph>(read_sumo_net(cut), GraphOptions{});
  } catch (const InputError& e) {
    fs::remove(cut);
    throw InputError(o.osm_path, 0, "the box " + box_text(o.box) + " holds no usable street network: " + e.what());
  }
  report.cut = graph->report();
  {
    std::ofstream k(keep);
    for (const auto& e : graph->edges()) k << e.id << '\n';
  }
  run_netconvert(o,
                 {"--sumo-net-file", cut, "--keep-edges.input-file", keep, "--output-file", o.out_path,
                  "--no-warnings", "true", "--xml-validation", "never"},
                 "keeping the largest strongly connected component");
  fs::remove(cut);
  fs::remove(keep);
  const StreetGraph kept(read_sumo_net(o.out_path), GraphOptions{});
  report.nodes = kept.num_nodes();
  report.edges = kept.num_edges();
  made.keep();
  return report;
}

}  // namespace fleetplay
