// import-map, import-trips and demand: bringing a city's map and taxi data into fleetplay.
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <unordered_map>

#include "app/commands.h"
#include "demand/cabspotting.h"
#include "demand/hourly_demand.h"
#include "sumo_files/taxi_rides.h"
#include "graph/map_import.h"
#include "graph/projection.h"
#include "util/input_error.h"
#include "util/progress.h"

namespace fleetplay {

Command add_import_map_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("import-map", "Cut an OpenStreetMap extract to a box and build a SUMO network for taxis");
  auto o = std::make_shared<MapImportOptions>();
  auto bbox = std::make_shared<std::string>();
  cmd->add_option("--osm", o->osm_path, "OpenStreetMap XML file (.osm)")->required();
  cmd->add_option("--bbox", *bbox, "minLon,minLat,maxLon,maxLat of the cut (WGS84 degrees)")->required();
  cmd->add_option("--out", o->out_path, "SUMO network to write (.net.xml)")->required();
  cmd->add_option("--netconvert", o->netconvert, "netconvert program (default: netconvert on PATH)");
  return [=] {
    o->box = parse_geo_box(*bbox);
    const MapImportReport r = import_map(*o);
    std::printf("cut          %d junctions, %d edges in the box\n", r.cut.junctions_read, r.cut.edges_read);
    std::printf("components   %d strongly connected; the largest has %d junctions\n", r.cut.components,
                r.cut.component_sizes.empty() ? 0 : r.cut.component_sizes[0]);
    std::printf("dropped      %d junctions and %d edges outside it\n", r.cut.dropped_nodes + r.cut.isolated_junctions,
                r.cut.dropped_edges);
    std::printf("kept         %d nodes, %d directed edges\nwrote        %s\n", r.nodes, r.edges, o->out_path.c_str());
    return 0;
  };
}

Command add_import_trips_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("import-trips", "Extract taxi trips from cabspotting GPS traces onto a network's nodes");
  auto o = std::make_shared<TripImportOptions>();
  auto net = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--cabspotting", o->dir, "folder of cabspotting traces (new_*.txt[.gz])")->required();
  cmd->add_option("--net", *net, "SUMO network made by import-map (georeferenced)")->required();
  cmd->add_option("--out", *out, "trips.csv to write")->required();
  cmd->add_option("--max-distance", o->max_distance_m, "an end farther than this from every node (m) lies outside the map")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", o->threads, "files read at once")->check(CLI::Range(1, 64));
  return [=] {
    o->progress = Progress::stderr_is_terminal();
    const StreetGraph graph = load_street_graph(*net);
    const NetProjection projection(graph.location());
    TripImportReport r;
    const std::vector<Trip> trips = import_cabspotting(graph, projection, *o, &r);
    if (r.points == 0) {
      std::string examples;
      for (const auto& e : r.examples) examples += "\n  " + e;
      throw InputError(o->dir, 0, "no usable GPS point in its " + std::to_string(r.files) + " trace file(s) (" +
                                      std::to_string(r.bad_lines()) + " bad lines), nothing written; the first:" + examples);
    }
    write_trips_csv(*out, trips);
    std::printf("read         %d files, %lld lines, %lld points\n", r.files, static_cast<long long>(r.lines),
                static_cast<long long>(r.points));
    std::printf("skipped      %lld bad lines: %lld wrong field count, %lld not numbers, %lld outside the planet, %lld time backwards\n",
                static_cast<long long>(r.bad_lines()), static_cast<long long>(r.bad_fields),
                static_cast<long long>(r.bad_numbers), static_cast<long long>(r.bad_coordinates),
                static_cast<long long>(r.time_backwards));
    for (const auto& e : r.examples) std::printf("             %s\n", e.c_str());
    std::printf("trips        %lld in all; %lld with an end in the map: %lld both ends, %lld pickup only, %lld dropoff only\n",
                static_cast<long long>(r.trips), static_cast<long long>(r.in_map), static_cast<long long>(r.both_ends),
                static_cast<long long>(r.pickup_only), static_cast<long long>(r.dropoff_only));
    std::printf("wrote        %s\n", out->c_str());
    return 0;
  };
}

namespace {

// `demand --from-routes`: the persons' taxi rides of route files (a day each) as trips, and
// the models of every hour of the day from them.
int demand_from_routes(const StreetGraph& graph, const std::vector<std::string>& files, const std::string& out,
                       DemandEstimateOptions options) {
  std::unordered_map<std::string, int> edge;
  for (int e = 0; e < graph.num_edges(); ++e) edge.emplace(graph.edge(e).id, e);
  std::vector<Trip> trips;
  int outside = 0;
  for (size_t day = 0; day < files.size(); ++day) {
    for (const TaxiRide& r : read_taxi_scenario_files({files[day]}).rides) {
      const auto from = edge.find(r.from_edge), to = edge.find(r.to_edge);
      if (from == edge.end() || to == edge.end()) {
        ++outside;
        continue;
      }
      Trip t;
      t.request_time_s = static_cast<double>(day) * 86400.0 + r.depart_s;
      t.dropoff_time_s = t.request_time_s;
      t.pickup_node = graph.edge(from->second).from;  // persons wait near a street's start
      t.dropoff_node = graph.edge(to->second).to;
      trips.push_back(t);
    }
  }
  if (trips.empty()) throw InputError(files.front(), 0, "no person of these route files rides a taxi on this net");
  options.utc_offset_h = 0;  // the files' seconds are the time of day
  int days = 0;
  const std::vector<DemandModel> hourly = estimate_hourly(trips, graph.num_nodes(), options, &days);
  std::ostringstream comment;
  comment << "estimated by fleetplay demand --from-routes from " << files.size() << " route file(s), " << trips.size()
          << " taxi rides";
  write_demand_file(out, graph, hourly, comment.str());
  std::printf("%zu taxi rides of %zu route file(s)%s\n", trips.size(), files.size(),
              outside ? (" (" + std::to_string(outside) + " on streets the net's taxis cannot use: left out)").c_str() : "");
  for (const DemandModel& m : hourly)
    if (m.requests_per_hour() > 0.05) std::printf("  %s  %8.2f requests/h\n", m.name.c_str(), m.requests_per_hour());
  std::printf("wrote    %s (%zu models, one per hour of the day)\n", out.c_str(), hourly.size());
  return 0;
}

}  // namespace

Command add_demand_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("demand", "Estimate per-hour demand models from trips (Sec. IV-B) and pick low/medium/high hours");
  auto trips_path = std::make_shared<std::string>();
  auto net = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto hours = std::make_shared<std::string>("0-23");
  auto levels = std::make_shared<std::string>();
  auto targets = std::make_shared<std::string>("3,9,25");
  auto day = std::make_shared<std::string>();
  auto hour = std::make_shared<int>(-1);
  auto o = std::make_shared<DemandEstimateOptions>();
  auto routes = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--trips", *trips_path, "trips.csv made by import-trips");
  cmd->add_option("--from-routes", *routes,
                  "instead of --trips: SUMO route files of other days or runs (one day each), whose persons' taxi "
                  "rides are the trips (seconds of the file are the time of day); writes the models h00..h23")
      ->check(CLI::ExistingFile);
  cmd->add_option("--net", *net, "the SUMO network the trips were imported for")->required();
  cmd->add_option("--out", *out, "demand file to write")->required();
  cmd->add_option("--hours", *hours, "hours of the day A-B to write (local time)");
  cmd->add_option("--levels", *levels, "low=H,medium=H,high=H: the hours for the named levels (default: the hours closest to --targets)");
  cmd->add_option("--targets", *targets, "requests per hour of low,medium,high (the paper's 3,9,25)");
  cmd->add_option("--day", *day, "also a 'current' model from one hour of this day (YYYY-MM-DD, local), with --hour");
  cmd->add_option("--hour", *hour, "the hour of --day (0-23)");
  cmd->add_option("--epoch-s", o->epoch_s, "decision epoch (s): p_eta counts requests per epoch")->check(CLI::PositiveNumber);
  cmd->add_option("--max-per-epoch", o->max_per_epoch, "B, the largest count of p_eta (default: the largest observed)");
  cmd->add_option("--utc-offset", o->utc_offset_h, "local time minus UTC in hours (San Francisco, May 2008: -7)");
  return [=] {
    if (trips_path->empty() == routes->empty()) throw InputError("demand needs --trips or --from-routes (one of them)");
    const StreetGraph graph = load_street_graph(*net);
    if (!routes->empty()) return demand_from_routes(graph, *routes, *out, *o);
    const std::vector<Trip> trips = read_trips_csv(*trips_path, graph.num_nodes());
    int a = 0, b = 23;
    char tail;
    if (std::sscanf(hours->c_str(), "%d-%d%c", &a, &b, &tail) != 2 || a < 0 || b > 23 || a > b)
      throw InputError("--hours expects A-B with 0 <= A <= B <= 23, got '" + *hours + "'");
    int days = 0;
    const std::vector<DemandModel> hourly = estimate_hourly(trips, graph.num_nodes(), *o, &days);
    if (hourly.empty()) throw InputError(*trips_path, 0, "no trip has an end in the map");
    std::vector<double> target;
    for (std::stringstream ss(*targets); ss.good();) {
      std::string item;
      std::getline(ss, item, ',');
      target.push_back(std::stod(item));
    }
    if (target.size() != 3) throw InputError("--targets expects three numbers low,medium,high");
    std::vector<int> chosen = representative_hours(hourly, target);
    if (!levels->empty()) {
      int l, m, h;
      if (std::sscanf(levels->c_str(), "low=%d,medium=%d,high=%d%c", &l, &m, &h, &tail) != 3 || l < 0 || l > 23 ||
          m < 0 || m > 23 || h < 0 || h > 23)
        throw InputError("--levels expects low=H,medium=H,high=H with hours 0-23, got '" + *levels + "'");
      chosen = {l, m, h};
    }
    std::printf("%d days of trips; E[eta] * 60 min per hour of the day (local time, UTC%+.0f):\n", days, o->utc_offset_h);
    std::printf("hour  requests/h  B=%d\n", hourly[0].max_per_epoch());
    for (int h = 0; h < 24; ++h)
      std::printf("  %02d  %8.2f%s\n", h, hourly[h].requests_per_hour(),
                  h == chosen[0] ? "  <- low" : h == chosen[1] ? "  <- medium" : h == chosen[2] ? "  <- high" : "");
    std::vector<DemandModel> models;
    const char* names[3] = {"low", "medium", "high"};
    for (int k = 0; k < 3; ++k) {
      DemandModel m = hourly[chosen[k]];
      m.name = names[k];
      models.push_back(m);
    }
    for (int h = a; h <= b; ++h) models.push_back(hourly[h]);
    if (!day->empty()) {
      if (*hour < 0) throw InputError("--day needs --hour");
      models.push_back(estimate_current(trips, graph.num_nodes(), *day, *hour, *o));
      std::printf("current  %s hour %02d: %.2f requests/h\n", day->c_str(), *hour, models.back().requests_per_hour());
    }
    std::ostringstream comment;
    comment << "estimated by fleetplay demand from " << *trips_path << " (" << trips.size() << " trips, " << days
            << " days)\nlow = h" << chosen[0] << ", medium = h" << chosen[1] << ", high = h" << chosen[2];
    write_demand_file(*out, graph, models, comment.str());
    std::printf("wrote    %s (%zu models)\n", out->c_str(), models.size());
    return 0;
  };
}

}  // namespace fleetplay
