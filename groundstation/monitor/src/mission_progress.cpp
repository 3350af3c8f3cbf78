#include "swarm/monitor/mission_progress.hpp"

#include <utility>

namespace swarm::monitor {

void MissionProgress::on_mission(const MissionPlan& mission) {
  pois_.clear();
  first_odometry_seen_ = false;
  any_arrival_seen_ = false;
  joined_late_ = false;
  have_mission_ = true;
  takeoff_duration_s_ = mission.takeoff_duration;
  std::vector<metrics::PoiTarget> targets;
  // Home is the first and the last waypoint (idl/gs.idl); the POIs are between.
  for (std::size_t i = 1; i + 1 < mission.waypoints.size(); ++i) {
    const MissionWaypoint& w = mission.waypoints[i];
    PoiStatus p;
    p.poi_id = w.poi_id;
    p.window_open = w.window_open;
    p.window_close = w.window_close;
    p.planned_arrival = w.planned_arrival;
    pois_.push_back(p);
    targets.push_back({w.position, w.window_open, w.window_close});
  }
  arrivals_ = metrics::PoiArrivals(std::move(targets));
}

void MissionProgress::on_central_odometry(double stamp, const Eigen::Vector3d& position) {
  if (!execute_time_) return;
  const double mission_time = stamp - *execute_time_;
  if (!first_odometry_seen_) {
    first_odometry_seen_ = true;
    joined_late_ = mission_time > takeoff_duration_s_;
  }
  for (const std::size_t i : arrivals_.observe(position, arrival_radius_m_, mission_time)) {
    if (joined_late_ && !any_arrival_seen_) {
      for (std::size_t k = 0; k < i; ++k) pois_[k].passed = true;  // arrivals not seen
    }
    any_arrival_seen_ = true;
    pois_[i].arrival = mission_time;
    pois_[i].passed = true;
  }
}

int MissionProgress::passed_count() const {
  int n = 0;
  for (const PoiStatus& p : pois_) n += p.passed ? 1 : 0;
  return n;
}

int MissionProgress::in_window_count() const {
  int n = 0;
  for (const PoiStatus& p : pois_) n += p.in_window() ? 1 : 0;
  return n;
}

std::optional<double> MissionProgress::fraction() const {
  if (!have_mission_) return std::nullopt;
  if (pois_.empty()) return 1.0;
  return static_cast<double>(passed_count()) / static_cast<double>(pois_.size());
}

std::optional<uint32_t> MissionProgress::next_poi() const {
  // The route goes on after the last POI passed (seen or skipped by a late
  // start); the first POI after it not passed yet is next.
  std::size_t first = 0;
  for (std::size_t i = 0; i < pois_.size(); ++i) {
    if (pois_[i].passed) first = i + 1;
  }
  for (std::size_t i = first; i < pois_.size(); ++i) {
    if (!pois_[i].passed) return pois_[i].poi_id;
  }
  return std::nullopt;
}

}  // namespace swarm::monitor
