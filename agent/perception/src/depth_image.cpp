#include "swarm/perception/depth_image.hpp"

#include <cmath>

namespace swarm::perception {
namespace {

// How far from 1 a quaternion's norm may be: DDS carries doubles, so a pose
// that was unit before serialisation is unit to ~1e-15; 1e-3 only rejects
// quaternions that are not rotations at all.
constexpr double kUnitQuaternionTolerance = 1e-3;

}  // namespace

std::optional<std::string> check_depth_image(const DepthImage& image) {
  if (image.width <= 0 || image.height <= 0) {
    return "depth image has non-positive size " + std::to_string(image.width) + " x " +
           std::to_string(image.height);
  }
  if (image.depth_mm.size() != static_cast<std::size_t>(image.width) * image.height) {
    return "depth image holds " + std::to_string(image.depth_mm.size()) + " pixels, expected " +
           std::to_string(static_cast<std::size_t>(image.width) * image.height);
  }
  if (!(image.fx > 0.0) || !(image.fy > 0.0) || !std::isfinite(image.cx) ||
      !std::isfinite(image.cy)) {
    return "depth image intrinsics invalid (need fx, fy > 0 and finite cx, cy)";
  }
  if (!image.camera_position.allFinite() || !image.camera_orientation.coeffs().allFinite() ||
      std::abs(image.camera_orientation.norm() - 1.0) > kUnitQuaternionTolerance) {
    return "depth image camera pose is not finite or the quaternion is not unit";
  }
  return std::nullopt;
}

Eigen::Quaterniond optical_to_body_forward() {
  // Columns: optical x (right) = body -y, optical y (down) = body -z,
  // optical z (forward) = body x.
  Eigen::Matrix3d r;
  r << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return Eigen::Quaterniond(r);
}

std::vector<Eigen::Vector3d> backproject_to_world(const DepthImage& image, int stride) {
  std::vector<Eigen::Vector3d> points;
  if (check_depth_image(image) || stride < 1) return points;
  const Eigen::Matrix3d rotation = image.camera_orientation.normalized().toRotationMatrix();
  points.reserve(static_cast<std::size_t>(image.width / stride + 1) * (image.height / stride + 1));
  for (int v = 0; v < image.height; v += stride) {
    for (int u = 0; u < image.width; u += stride) {
      const std::uint16_t raw = image.at(u, v);
      if (raw == 0) continue;
      const double z = raw * kMetresPerDepthUnit;
      const Eigen::Vector3d p_camera((u - image.cx) / image.fx * z, (v - image.cy) / image.fy * z,
                                     z);
      points.push_back(rotation * p_camera + image.camera_position);
    }
  }
  return points;
}

}  // namespace swarm::perception
