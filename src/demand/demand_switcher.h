#pragma once
// The switching rule of Sec. III-C on its own (no networks): representative demands with
// their p_eta as centres, the q-valid radius theta, and the current estimate from the
// observed arrivals (RecentDemand). The active model is kept while
//   d_W(estimate, active centre) < theta;
// outside, the model with the nearest centre is called for, and switched to once it has been
// called for `confirm_epochs` epochs in a row (hysteresis; 0: at once), and no sooner than
// `hold_epochs` after the previous switch (against flapping between overlapping sets when
// the estimate hovers at a boundary). Centres are compared
// smoothed like the estimate, so the smoothing itself is never a change of demand.
#include <optional>
#include <string>
#include <vector>

#include "demand/recent_demand.h"
#include "demand/model_switch.h"

namespace fleetplay {

struct SwitcherOptions {
  int window_epochs = 30;      // W, in epochs of the centres' length
  double confirm_epochs = 0;   // hysteresis
  double radius = 0.111;       // theta
  double hold_epochs = 0;      // the least time on a model after a switch
};

class DemandSwitcher {
 public:
  // centres[i] over {0..B_i} for epochs of epoch_s seconds; names for the switch records.
  // Throws std::invalid_argument for no centres or mismatched names.
  DemandSwitcher(std::vector<std::vector<double>> centres, std::vector<std::string> names, double epoch_s,
                 const SwitcherOptions& options);

  // A new episode on model `initial`: the estimate starts at its centre.
  void reset(int initial);
  // Proactive switching: the estimate reaches lead_epochs ahead, counted with forecast(t)
  // (RecentDemand::set_forecast). Kept over reset().
  void set_forecast(std::function<std::vector<double>(double time_s)> forecast, int lead_epochs) {
    recent_.set_forecast(std::move(forecast), lead_epochs);
  }
  // `count` requests entered at time_s.
  void observe(double time_s, int count) { recent_.add(time_s, count); }
  // Re-estimates at now_s (decision epoch `epoch`); returns the switch when one is made.
  std::optional<ModelSwitch> update(int epoch, double now_s);

  int active() const { return active_; }
  double radius() const { return options_.radius; }
  // W1 of the last estimate to centre i (smoothed like it).
  double distance(int i) const;

 private:
  std::vector<std::vector<double>> raw_, centres_;  // as given; smoothed like the estimate
  std::vector<std::string> names_;
  SwitcherOptions options_;
  RecentDemand recent_;
  int active_ = 0;
  std::vector<double> estimate_;
  int pending_ = -1;  // the model called for, not yet switched to
  double last_switch_s_ = -1e300;
  double pending_since_s_ = 0;
};

}  // namespace fleetplay
