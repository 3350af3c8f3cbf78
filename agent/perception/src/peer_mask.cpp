#include "swarm/perception/peer_mask.hpp"

namespace swarm::perception {

int mask_spheres(DepthImage& image, const std::vector<Eigen::Vector3d>& centres, double radius_m) {
  if (centres.empty()) return 0;
  const Eigen::Matrix3d r = image.camera_orientation.toRotationMatrix();
  const double r2 = radius_m * radius_m;
  int masked = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      std::uint16_t& d = image.depth_mm[static_cast<std::size_t>(v) * image.width + u];
      if (d == 0) continue;
      const double z = d * kMetresPerDepthUnit;
      const Eigen::Vector3d p_cam((u - image.cx) / image.fx * z, (v - image.cy) / image.fy * z, z);
      const Eigen::Vector3d p = r * p_cam + image.camera_position;
      for (const Eigen::Vector3d& c : centres) {
        if ((p - c).squaredNorm() <= r2) {
          d = 0;
          ++masked;
          break;
        }
      }
    }
  }
  return masked;
}

}  // namespace swarm::perception
