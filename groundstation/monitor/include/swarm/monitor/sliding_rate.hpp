// Arrival rate of a sample stream over a sliding time window, and the age of
// its newest sample. Times are the monitor's own monotonic seconds.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>

namespace swarm::monitor {

class SlidingRate {
 public:
  // `window_s` > 0; `observation_start_s` is when the monitor began to listen
  // (a window reaching before it would under-count).
  SlidingRate(double window_s, double observation_start_s);

  // Records one arrival at `t_s` (non-decreasing) carrying `amount` (e.g.
  // its bytes; 0 when only the rate matters).
  void record(double t_s, double amount = 0.0);
  // Arrivals per second over (now - window, now], divided by the part of the
  // window the monitor has observed. 0 when nothing was observed yet. Queries
  // must come with non-decreasing `now_s` (old arrivals are dropped).
  double rate_hz(double now_s) const;
  // The arrivals' amounts per second over the same window (e.g. bytes/s).
  double amount_per_s(double now_s) const;
  // Seconds since the newest arrival; nullopt before the first.
  std::optional<double> age_s(double now_s) const;
  // True when the window is fully observed (rates are then meaningful).
  bool window_covered(double now_s) const { return now_s - observation_start_s_ >= window_s_; }
  std::size_t total() const { return total_; }

 private:
  struct Arrival {
    double t_s;
    double amount;
  };
  void drop_older_than(double t_s) const;
  // The observed part of the window ending at now_s; 0 before the start.
  double observed_s(double now_s) const;

  double window_s_;
  double observation_start_s_;
  // Arrival times inside the window; pruned lazily (mutable: pruning does not
  // change the observable rate).
  mutable std::deque<Arrival> arrivals_;
  std::optional<double> newest_s_;
  std::size_t total_ = 0;
};

}  // namespace swarm::monitor
