// Synthetic stereo depth camera. Each pixel's ray (through the pixel centre)
// is intersected analytically with the ground plane, every cylinder, box and
// UAV sphere; the nearest hit gives the depth along the optical axis. Objects
// are culled against the view and visited front to back, each only over its
// projected bounding rectangle, so a frame costs about one intersection per
// pixel per visible object. Optional stereo noise sigma(z) = z^2 s_d / (f b).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "swarm/simworld/seeded_random.hpp"
#include "swarm/simworld/sim_types.hpp"
#include "swarm/simworld/simulation_params.hpp"
#include "swarm/world/world_spec.hpp"

namespace swarm::simworld {

struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // m, world
  double radius = 0.3;                               // m
};

class DepthRenderer {
 public:
  DepthRenderer(const CameraParams& camera, const world::WorldSpec& world);

  // Rotation from the optical frame (z forward, x right, y down) to the body
  // frame (FLU) for a camera pitched down by `pitch_rad`.
  static Eigen::Quaterniond optical_to_body(double pitch_rad);

  // Fills frame.width ... frame.depth_mm for a camera at `position` with
  // optical->world rotation `orientation`; `noise` is drawn from only when
  // the camera's noise is enabled. Leaves uav_id and stamp untouched.
  void render(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
              std::span<const Sphere> spheres, SeededRandom& noise, DepthImage& frame);

  const CameraParams& camera() const { return camera_; }

 private:
  enum class Shape { kCylinder, kBox, kSphere };
  struct Candidate {
    Shape shape;
    int index;
    double nearest_depth;  // lower bound of the optical-axis depth of any hit
    int u0, u1, v0, v1;    // pixel rectangle to test (inclusive)
  };
  // Projects an axis-aligned box; false if it cannot appear in range.
  bool project(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Candidate& out) const;

  CameraParams camera_;
  std::vector<world::Cylinder> cylinders_;
  std::vector<world::Box> boxes_;
  double ground_z_ = 0.0;
  double fx_ = 0.0, fy_ = 0.0, cx_ = 0.0, cy_ = 0.0;
  std::vector<double> column_x_;  // (u - cx) / fx
  std::vector<double> row_y_;     // (v - cy) / fy
  // Per-frame scratch, kept to avoid reallocation.
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();  // optical -> world
  std::vector<double> depth_;
  std::vector<Candidate> candidates_;
};

}  // namespace swarm::simworld
