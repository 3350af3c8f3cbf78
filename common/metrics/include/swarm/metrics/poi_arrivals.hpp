// When has the swarm reached a point of interest? One rule for the ground
// station's accounting (report.md, prize collected) and the monitor's
// progress view.
//
// The UAV acting as central reaches POI i when it is within the arrival
// radius of it. Every POI is judged on its own: a POI the central passed
// too far away (a detour round a trunk) costs its own prize, not the prize of
// every POI after it in the route. The first arrival is kept, unless it fell
// outside the POI's window and a later one falls inside it: flying past a
// POI early on the way to another must not spoil its visit in time.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace swarm::metrics {

struct PoiTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world frame
  double window_open_s = 0.0;                          // mission time
  double window_close_s = 0.0;                         // mission time, >= open
  bool in_window(double t) const { return t >= window_open_s && t <= window_close_s; }
};

class PoiArrivals {
 public:
  explicit PoiArrivals(std::vector<PoiTarget> targets);

  // The central is at `position` at time `t`: records t for every POI within
  // `radius_m` that has no arrival yet, or whose arrival was outside its
  // window while t is inside it. Returns the indices recorded, ascending.
  std::vector<std::size_t> observe(const Eigen::Vector3d& position, double radius_m, double t);

  std::size_t size() const { return targets_.size(); }
  std::optional<double> arrival(std::size_t i) const { return arrivals_.at(i); }
  bool in_window(std::size_t i) const;
  std::size_t reached_count() const;
  // The POI the route goes to next: the first one without an arrival after
  // the last POI reached (route order); nullopt when none is left after it.
  std::optional<std::size_t> next() const;

 private:
  std::vector<PoiTarget> targets_;
  std::vector<std::optional<double>> arrivals_;
};

}  // namespace swarm::metrics
