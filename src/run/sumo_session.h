#pragma once
// One SUMO simulation of a co-simulated episode, for every SUMO world: the bridge, the folder
// SUMO's outputs go to (a temporary one unless the run keeps them), and the wall time spent
// inside SUMO. The temporary folder goes when the episode is measured, and also when it never
// is (SUMO failed, the episode threw, the next episode began first).
#include <chrono>
#include <memory>
#include <string>

#include "sumo/sumo_bridge.h"
#include "util/temporary_folder.h"

namespace fleetplay {

class StreetGraph;

class SumoSession {
 public:
  ~SumoSession();
  // A fresh episode: closes the last simulation, and makes `out_dir` (or a temporary folder).
  void prepare(const std::string& out_dir);
  const std::string& out_dir() const { return out_dir_; }
  // Starts SUMO through bridge `kind` (libsumo, traci); InputError when it does not start.
  void start(const std::string& kind, const SumoLaunch& launch);
  bool running() const { return sumo_ != nullptr; }
  SumoBridge& sumo() { return *sumo_; }
  // Runs f and counts its wall time as time inside SUMO.
  template <typename F>
  auto timed(F&& f) -> decltype(f()) {
    const auto t0 = std::chrono::steady_clock::now();
    struct Add {
      double& total;
      std::chrono::steady_clock::time_point t0;
      ~Add() { total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
    } add{simulator_s_, t0};
    return f();
  }
  void step_to(double time_s) {
    timed([&] { sumo_->step_to(time_s); });
  }
  // Ends the simulation (a failure to close is warned about, not thrown).
  void close();
  // Drops the temporary folder, if one.
  void discard_out();
  double simulator_s() const { return simulator_s_; }

 private:
  std::unique_ptr<SumoBridge> sumo_;
  std::string out_dir_;
  std::unique_ptr<TemporaryFolder> temporary_out_;
  double simulator_s_ = 0;
};

// Street times that follow SUMO's current estimates: halfway from `live`'s times to SUMO's
// estimate of each street, never below free flow (`free_flow`) nor above ten times it (a car
// waiting at a red light makes the estimate spike).
void follow_sumo_street_times(SumoBridge& sumo, const StreetGraph& free_flow, StreetGraph& live);

}  // namespace fleetplay
