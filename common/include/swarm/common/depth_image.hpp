// A depth camera frame as simworld renders it, sim/depth carries it and the
// agent's perception consumes it.
//
// Camera frame (optical convention): z forward along the optical axis, x to
// the right of the image, y down the image. Pixel (u, v) is column u, row v;
// its centre has image coordinates (u, v), so the ray through it has the
// camera-frame direction ((u - cx) / fx, (v - cy) / fy, 1). The depth of a
// pixel is the z coordinate (along the optical axis, not the ray length) of
// the surface seen, in millimetres; 0 means no valid measurement (no return,
// nearer than the minimum or beyond the maximum range).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace swarm {

// Depth unit on the wire: millimetres (DESIGN.md, topic sim/depth).
inline constexpr double kMetresPerDepthUnit = 1e-3;

struct DepthImage {
  double stamp_s = 0.0;  // capture time (simulation time) [s]
  int width = 0;         // [pixels]
  int height = 0;        // [pixels]
  double fx = 0.0;       // focal length along u [pixels]
  double fy = 0.0;       // focal length along v [pixels]
  double cx = 0.0;       // principal point u [pixels]
  double cy = 0.0;       // principal point v [pixels]
  // Pose of the camera frame in the world (ENU) at capture: p_world =
  // camera_orientation * p_camera + camera_position.
  Eigen::Vector3d camera_position = Eigen::Vector3d::Zero();  // [m]
  Eigen::Quaterniond camera_orientation = Eigen::Quaterniond::Identity();
  std::vector<std::uint16_t> depth_mm;  // row-major, width * height, 0 = invalid [mm]

  std::uint16_t at(int u, int v) const { return depth_mm[static_cast<std::size_t>(v) * width + u]; }
};

}  // namespace swarm
