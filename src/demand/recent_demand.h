#pragma once
// The current demand estimate p~_eta,c of Sec. III-C from what a controller has seen: the
// number of requests in each of the last W epochs (of the representative models' length,
// e.g. one minute, whatever the world's decision epoch), as a histogram over {0..B},
// smoothed as in Sec. IV-B so it has full support:
//   p(y) = (s_y + 1/(B+1)) / (1 + W),  s_y = epochs of the window with y requests.
// Before W epochs have been observed, the missing epochs count with the prior's expected
// histogram (W * prior): the estimate starts at what the controller believed and moves
// away from it as fast as a change of demand in mid-run would.
//
// Proactive estimates (the paper's future work): with a forecast, the window reaches
// `lead` epochs past now, those epochs counted with the forecast's p_eta for their time (the
// historical model of the coming hour), so the estimate anticipates a change it has not seen.
#include <deque>
#include <functional>
#include <vector>

namespace fleetplay {

class RecentDemand {
 public:
  // Throws std::invalid_argument unless epoch_s > 0, max_per_epoch >= 0, window_epochs >= 1.
  RecentDemand(double epoch_s, int max_per_epoch, int window_epochs);

  // Forgets every arrival; `prior` (over {0..B}, padded or cut to B+1 and renormalised)
  // fills the window from time 0 on.
  void reset(const std::vector<double>& prior);
  // `count` requests entered at time_s (seconds, not decreasing between calls).
  void add(double time_s, int count);
  // The estimate at now_s from the W whole epochs of the clock before it:
  // [e - W*epoch_s, e), e = now_s rounded down to a multiple of epoch_s.
  std::vector<double> estimate(double now_s) const;
  // The forecast p_eta for the epoch starting at time_s, and how many epochs ahead the
  // window reaches (0: reactive, the default). lead_epochs must be < W.
  void set_forecast(std::function<std::vector<double>(double time_s)> forecast, int lead_epochs);
  int lead_epochs() const { return lead_; }
  // `p` smoothed the way estimate() smooths a window whose histogram is W * p: so that a
  // distance to a representative demand does not count the smoothing as a change.
  std::vector<double> smoothed(const std::vector<double>& p) const;

  int window_epochs() const { return window_; }
  double epoch_s() const { return epoch_s_; }
  int max_per_epoch() const { return max_; }

 private:
  std::vector<double> fit(const std::vector<double>& p) const;

  double epoch_s_;
  int max_, window_;
  int lead_ = 0;
  std::function<std::vector<double>(double)> forecast_;
  std::vector<double> prior_;
  std::deque<std::pair<double, int>> arrivals_;  // (time, count), within the window
};

}  // namespace fleetplay
