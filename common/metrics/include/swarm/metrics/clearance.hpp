// Safety metrics of DESIGN.md from the ground truth: the clearance of every
// UAV to the obstacles and to the other UAVs over the whole run.
//
//   obstacle clearance = distance(UAV centre, obstacle surface) - r_uav
//   UAV-UAV clearance  = ||p_i - p_j|| - 2 r_uav
//
// so that a clearance below zero is exactly DESIGN.md's collision condition.
// Obstacles are the world's solid vertical cylinders and axis-aligned boxes
// (the world file, swarm::world::WorldSpec; converted by the caller so that the
// metrics do not depend on the simulator).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <map>
#include <vector>

#include "swarm/truthlog/records.hpp"

namespace swarm::metrics {

struct CylinderObstacle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m, axis (x, y)
  double radius_m = 0.5;
  double base_z_m = 0.0;  // m, bottom face
  double top_z_m = 1.0;   // m, top face
};

struct BoxObstacle {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d max = Eigen::Vector3d::Ones();  // m
};

// Index order as in the world file and the events: cylinders, then boxes.
struct ObstacleSet {
  std::vector<CylinderObstacle> cylinders;
  std::vector<BoxObstacle> boxes;
};

// Euclidean distance from p to the solid (0 inside).
double distance_to_cylinder(const Eigen::Vector3d& p, const CylinderObstacle& c);
double distance_to_box(const Eigen::Vector3d& p, const BoxObstacle& b);

struct ClearanceResult {
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  double min_obstacle_clearance_m = kNone;  // +inf: no obstacle in the world
  double min_uav_clearance_m = kNone;       // +inf: fewer than two UAVs
  // Where the minima happened.
  double obstacle_time_s = 0.0;
  uint16_t obstacle_uav_id = 0;
  int obstacle_index = -1;
  double uav_time_s = 0.0;
  uint16_t uav_pair_first = 0;
  uint16_t uav_pair_second = 0;
  // Smallest of both clearances of each UAV.
  std::map<uint16_t, double> per_uav_min_m;
  // Samples (UAV and instant) with a negative obstacle clearance, and
  // instants with a UAV pair closer than 2 r: contact time, not episodes.
  std::size_t obstacle_contact_samples = 0;
  std::size_t uav_contact_samples = 0;

  double min_clearance_m() const { return std::min(min_obstacle_clearance_m, min_uav_clearance_m); }
};

// Over every state record of the truth log; UAV pairs are compared at equal
// times (the truth log writes all UAVs at each instant).
ClearanceResult compute_clearance(const truthlog::TruthLog& truth, const ObstacleSet& obstacles,
                                  double uav_radius_m);

}  // namespace swarm::metrics
