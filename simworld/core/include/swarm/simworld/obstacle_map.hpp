// The world's obstacles with point-distance queries, accelerated by a uniform
// 2D grid in x-y: each cell lists every obstacle whose footprint comes within
// `query_radius_m` of the cell, so one cell lookup returns every obstacle that
// can be that close to a point in it.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "swarm/world/world_spec.hpp"

namespace swarm::simworld {

// Signed distance from a point to a solid obstacle's surface: positive
// outside, negative inside (minus the penetration depth).
double distance_to_cylinder(const Eigen::Vector3d& p, const world::Cylinder& c);
double distance_to_box(const Eigen::Vector3d& p, const world::Box& b);

class ObstacleMap {
 public:
  ObstacleMap(const world::WorldSpec& world, double query_radius_m);

  // Indices (cylinders first, then boxes) of every obstacle whose surface may
  // be within query_radius_m of a point at (x, y); possibly more.
  std::span<const int> candidates(double x, double y) const;
  double distance(int obstacle_index, const Eigen::Vector3d& p) const;
  int size() const { return static_cast<int>(cylinders_.size() + boxes_.size()); }

 private:
  std::vector<world::Cylinder> cylinders_;
  std::vector<world::Box> boxes_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cell_size_m_ = 1.0;
  int cells_x_ = 0;
  int cells_y_ = 0;
  std::vector<int> cell_begin_;  // CSR offsets into cell_items_, size cells + 1
  std::vector<int> cell_items_;
};

}  // namespace swarm::simworld
