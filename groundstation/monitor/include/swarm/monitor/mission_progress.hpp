// Mission progress as far as the monitor can tell it. No topic carries the
// ground station's progress or the POIs' prizes (gs/mission's waypoints have
// no prize), so the monitor redoes the ground station's rule
// (swarm/metrics/poi_arrivals.hpp): the central UAV within `arrival_radius_m`
// of a POI arrives there, every POI judged on its own; mission time 0 is the
// EXECUTE command's effective time.
//
// A monitor started mid-mission has not seen the earlier arrivals: if its
// first odometry of the central UAV comes after the route has begun
// (effective time + takeoff duration), the first arrival may be at any POI of
// the route and the POIs before it count as passed, arrival unknown.
// Unlike the ground station, the monitor does not widen the radius by the
// slot offset of a central elected after a loss.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "swarm/metrics/poi_arrivals.hpp"
#include "swarm/monitor/inputs.hpp"

namespace swarm::monitor {

struct PoiStatus {
  uint32_t poi_id = 0;
  double window_open = 0.0;   // s, mission time
  double window_close = 0.0;  // s
  double planned_arrival = 0.0;
  std::optional<double> arrival;  // s, mission time; nullopt: not (seen) reached
  bool passed = false;            // reached, or before a POI seen reached
  bool in_window() const { return arrival && *arrival >= window_open && *arrival <= window_close; }
};

class MissionProgress {
 public:
  explicit MissionProgress(double arrival_radius_m) : arrival_radius_m_(arrival_radius_m) {}

  // A new mission replaces the route and forgets every arrival.
  void on_mission(const MissionPlan& mission);
  void on_execute(double effective_time) { execute_time_ = effective_time; }
  // Odometry of the UAV currently acting as central.
  void on_central_odometry(double stamp, const Eigen::Vector3d& position);

  bool has_mission() const { return have_mission_; }
  bool executing() const { return execute_time_.has_value(); }
  std::optional<double> execute_time() const { return execute_time_; }
  const std::vector<PoiStatus>& pois() const { return pois_; }
  int passed_count() const;
  int in_window_count() const;
  // Fraction of POIs passed, in [0, 1]; nullopt without a route.
  std::optional<double> fraction() const;
  // Id of the next POI to reach; nullopt when all are passed or no route.
  std::optional<uint32_t> next_poi() const;
  // True if arrivals before the monitor started may be unknown.
  bool joined_late() const { return joined_late_; }

 private:
  double arrival_radius_m_;
  double takeoff_duration_s_ = 0.0;
  bool have_mission_ = false;
  std::vector<PoiStatus> pois_;
  metrics::PoiArrivals arrivals_{{}};
  std::optional<double> execute_time_;
  bool first_odometry_seen_ = false;
  bool any_arrival_seen_ = false;
  bool joined_late_ = false;
};

}  // namespace swarm::monitor
