#include "swarm/metrics/clearance.hpp"

#include <algorithm>
#include <cmath>

#include "time_key.hpp"

namespace swarm::metrics {

double distance_to_cylinder(const Eigen::Vector3d& p, const CylinderObstacle& c) {
  const double radial = std::max(0.0, (p.head<2>() - c.centre).norm() - c.radius_m);
  const double vertical = std::max({0.0, c.base_z_m - p.z(), p.z() - c.top_z_m});
  return std::hypot(radial, vertical);
}

double distance_to_box(const Eigen::Vector3d& p, const BoxObstacle& b) {
  const Eigen::Vector3d outside = (b.min - p).cwiseMax(p - b.max).cwiseMax(Eigen::Vector3d::Zero());
  return outside.norm();
}

ClearanceResult compute_clearance(const truthlog::TruthLog& truth, const ObstacleSet& obstacles,
                                  double uav_radius_m) {
  ClearanceResult r;
  auto note_uav = [&](uint16_t id, double clearance) {
    auto [it, inserted] = r.per_uav_min_m.emplace(id, clearance);
    if (!inserted) it->second = std::min(it->second, clearance);
  };
  // Positions at each instant, for the pairs.
  std::map<long long, std::vector<const truthlog::StateRecord*>> by_time;
  for (const truthlog::StateRecord& s : truth.states) {
    by_time[time_key(s.time)].push_back(&s);
    double best = ClearanceResult::kNone;
    int best_index = -1;
    int index = 0;
    for (const CylinderObstacle& c : obstacles.cylinders) {
      const double d = distance_to_cylinder(s.position, c) - uav_radius_m;
      if (d < best) {
        best = d;
        best_index = index;
      }
      ++index;
    }
    for (const BoxObstacle& b : obstacles.boxes) {
      const double d = distance_to_box(s.position, b) - uav_radius_m;
      if (d < best) {
        best = d;
        best_index = index;
      }
      ++index;
    }
    if (best_index < 0) {
      note_uav(s.uav_id, ClearanceResult::kNone);
      continue;
    }
    note_uav(s.uav_id, best);
    if (best < 0.0) ++r.obstacle_contact_samples;
    if (best < r.min_obstacle_clearance_m) {
      r.min_obstacle_clearance_m = best;
      r.obstacle_time_s = s.time;
      r.obstacle_uav_id = s.uav_id;
      r.obstacle_index = best_index;
    }
  }
  for (const auto& [key, states] : by_time) {
    bool contact = false;
    for (std::size_t i = 0; i < states.size(); ++i) {
      for (std::size_t j = i + 1; j < states.size(); ++j) {
        if (states[i]->uav_id == states[j]->uav_id) continue;
        const double d = (states[i]->position - states[j]->position).norm() - 2.0 * uav_radius_m;
        note_uav(states[i]->uav_id, d);
        note_uav(states[j]->uav_id, d);
        contact = contact || d < 0.0;
        if (d < r.min_uav_clearance_m) {
          r.min_uav_clearance_m = d;
          r.uav_time_s = states[i]->time;
          r.uav_pair_first = std::min(states[i]->uav_id, states[j]->uav_id);
          r.uav_pair_second = std::max(states[i]->uav_id, states[j]->uav_id);
        }
      }
    }
    if (contact) ++r.uav_contact_samples;
  }
  return r;
}

}  // namespace swarm::metrics
