// Analytic test world for the perception tests and benchmarks: vertical
// cylinders (like simworld's paper world) and an optional ground plane z = 0,
// a ray caster that renders depth frames of it, and exact distances to it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <random>
#include <vector>

#include "swarm/perception/depth_image.hpp"

namespace swarm::perception::test {

struct Cylinder {
  Eigen::Vector2d center;  // [m]
  double radius;           // [m]
  double z_min;            // [m]
  double z_max;            // [m]
};

struct CameraModel {
  int width = 160;
  int height = 120;
  double horizontal_fov_rad = 1.5707963267948966;  // 90 degrees
  double max_depth_m = 20.0;                       // farther surfaces render as invalid (0)
  DepthImage blank() const;                        // intrinsics filled, square pixels, centred
};

class Scene {
 public:
  Scene(std::vector<Cylinder> cylinders, bool ground);

  // Random cylinders with centres in [lo, hi] (xy), radius 0.5-0.8 m like the
  // paper's world, none closer than `keep_clear` to any point of `clear`.
  static Scene random(std::uint64_t seed, int count, const Eigen::Vector2d& lo,
                      const Eigen::Vector2d& hi, const std::vector<Eigen::Vector3d>& clear,
                      double keep_clear, bool ground);

  // Distance along a unit-free direction to the first surface (parameter t of
  // origin + t * direction), nullopt if none.
  std::optional<double> first_hit(const Eigen::Vector3d& origin,
                                  const Eigen::Vector3d& direction) const;
  // Unsigned distance from a point outside all obstacles to the nearest surface.
  double distance(const Eigen::Vector3d& p) const;
  // Nearest surface point to a point outside all obstacles.
  Eigen::Vector3d nearest_surface_point(const Eigen::Vector3d& p) const;
  bool inside_obstacle(const Eigen::Vector3d& p) const;

  // Renders the depth frame seen by `camera` at the given pose (optical frame
  // convention of depth_image.hpp), depth rounded to millimetres.
  DepthImage render(const CameraModel& camera, const Eigen::Vector3d& position,
                    const Eigen::Quaterniond& orientation) const;

  const std::vector<Cylinder>& cylinders() const { return cylinders_; }

 private:
  std::vector<Cylinder> cylinders_;
  bool ground_;
};

// Orientation of a forward-looking optical camera on a level UAV with the given yaw.
Eigen::Quaterniond camera_orientation_for_yaw(double yaw_rad, double pitch_down_rad = 0.0);

}  // namespace swarm::perception::test
