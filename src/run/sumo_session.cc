#include "run/sumo_session.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "graph/street_graph.h"
#include "util/input_error.h"

namespace fleetplay {

SumoSession::~SumoSession() {
  close();
  discard_out();
}

void SumoSession::prepare(const std::string& out_dir) {
  close();
  discard_out();
  out_dir_ = out_dir;
  if (out_dir_.empty()) {
    temporary_out_ = std::make_unique<TemporaryFolder>("fleetplay-sumo");
    out_dir_ = temporary_out_->path();
  }
  std::filesystem::create_directories(out_dir_);
  simulator_s_ = 0;
}

void SumoSession::start(const std::string& kind, const SumoLaunch& launch) {
  sumo_ = make_sumo_bridge(kind);
  try {
    timed([&] { sumo_->start(launch); });
  } catch (const SumoError& e) {
    sumo_.reset();
    throw InputError(std::string("SUMO failed to start: ") + e.what());
  }
}

void SumoSession::close() {
  if (!sumo_) return;
  try {
    timed([&] { sumo_->close(); });
  } catch (const SumoError& e) {
    std::fprintf(stderr, "fleetplay: warning: closing SUMO: %s\n", e.what());
  }
  sumo_.reset();
}

void SumoSession::discard_out() {
  temporary_out_.reset();
  out_dir_.clear();
}

void follow_sumo_street_times(SumoBridge& sumo, const StreetGraph& free_flow_graph, StreetGraph& live) {
  const std::vector<std::string>& streets = live.timed_streets();
  const std::vector<double>& free_flow = free_flow_graph.street_seconds();
  std::vector<double> seconds = live.street_seconds();
  for (size_t f = 0; f < streets.size(); ++f) {
    const double estimate = std::clamp(sumo.edge_travel_time(streets[f]), free_flow[f], 10 * free_flow[f]);
    seconds[f] = 0.5 * (seconds[f] + estimate);
  }
  live.set_street_seconds(seconds);
}

}  // namespace fleetplay
