#include "swarm/monitor/mission_progress.hpp"

namespace swarm::monitor {

void MissionProgress::on_mission(const MissionInput& mission) {
  pois_.clear();
  positions_.clear();
  next_ = 0;
  first_odometry_seen_ = false;
  joined_late_ = false;
  have_mission_ = true;
  takeoff_duration_s_ = mission.takeoff_duration_s;
  // Home is the first and the last waypoint (idl/gs.idl); the POIs are between.
  for (std::size_t i = 1; i + 1 < mission.waypoints.size(); ++i) {
    const WaypointInput& w = mission.waypoints[i];
    PoiStatus p;
    p.poi_id = w.poi_id;
    p.window_open = w.window_open;
    p.window_close = w.window_close;
    p.planned_arrival = w.planned_arrival;
    pois_.push_back(p);
    positions_.push_back(w.position);
  }
}

void MissionProgress::on_central_odometry(double stamp, const Eigen::Vector3d& position) {
  if (!execute_time_ || next_ >= pois_.size()) return;
  const double mission_time = stamp - *execute_time_;
  if (!first_odometry_seen_) {
    first_odometry_seen_ = true;
    joined_late_ = mission_time > takeoff_duration_s_;
  }
  const std::size_t last = joined_late_ && next_ == 0 ? pois_.size() : next_ + 1;
  for (std::size_t i = next_; i < last; ++i) {
    if ((position - positions_[i]).norm() > arrival_radius_m_) continue;
    for (std::size_t k = next_; k < i; ++k) pois_[k].passed = true;  // arrivals not seen
    pois_[i].arrival = mission_time;
    pois_[i].passed = true;
    next_ = i + 1;
    return;
  }
}

int MissionProgress::passed_count() const { return static_cast<int>(next_); }

int MissionProgress::in_window_count() const {
  int n = 0;
  for (const PoiStatus& p : pois_) n += p.in_window() ? 1 : 0;
  return n;
}

std::optional<double> MissionProgress::fraction() const {
  if (!have_mission_) return std::nullopt;
  if (pois_.empty()) return 1.0;
  return static_cast<double>(next_) / static_cast<double>(pois_.size());
}

std::optional<uint32_t> MissionProgress::next_poi() const {
  if (next_ >= pois_.size()) return std::nullopt;
  return pois_[next_].poi_id;
}

}  // namespace swarm::monitor
