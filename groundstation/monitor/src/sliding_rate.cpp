#include "swarm/monitor/sliding_rate.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarm::monitor {

SlidingRate::SlidingRate(double window_s, double observation_start_s)
    : window_s_(window_s), observation_start_s_(observation_start_s) {
  if (!(window_s > 0.0)) throw std::invalid_argument("SlidingRate: window must be > 0");
}

void SlidingRate::record(double t_s, double amount) {
  arrivals_.push_back({t_s, amount});
  newest_s_ = t_s;
  ++total_;
  drop_older_than(t_s - window_s_);
}

void SlidingRate::drop_older_than(double t_s) const {
  while (!arrivals_.empty() && arrivals_.front().t_s <= t_s) arrivals_.pop_front();
}

double SlidingRate::observed_s(double now_s) const {
  drop_older_than(now_s - window_s_);
  return std::max(0.0, std::min(window_s_, now_s - observation_start_s_));
}

double SlidingRate::rate_hz(double now_s) const {
  const double observed = observed_s(now_s);
  if (observed <= 0.0) return 0.0;
  std::size_t count = 0;
  for (const Arrival& a : arrivals_) count += a.t_s <= now_s ? 1 : 0;
  return static_cast<double>(count) / observed;
}

double SlidingRate::amount_per_s(double now_s) const {
  const double observed = observed_s(now_s);
  if (observed <= 0.0) return 0.0;
  double sum = 0.0;
  for (const Arrival& a : arrivals_) sum += a.t_s <= now_s ? a.amount : 0.0;
  return sum / observed;
}

std::optional<double> SlidingRate::age_s(double now_s) const {
  if (!newest_s_) return std::nullopt;
  return now_s - *newest_s_;
}

}  // namespace swarm::monitor
