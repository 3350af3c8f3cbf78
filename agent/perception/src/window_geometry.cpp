#include "swarm/perception/window_geometry.hpp"

namespace swarm::perception {

WindowGeometry::WindowGeometry(double resolution_m, const Eigen::Vector3i& size_cells)
    : resolution_(resolution_m),
      inverse_resolution_(1.0 / resolution_m),
      size_(size_cells),
      voxel_count_(static_cast<std::size_t>(size_cells.x()) * size_cells.y() * size_cells.z()) {}

void WindowGeometry::set_origin(const Eigen::Vector3i& origin) {
  origin_ = origin;
  for (int axis = 0; axis < 3; ++axis) {
    const int m = origin[axis] % size_[axis];
    ring_offset_[axis] = m < 0 ? m + size_[axis] : m;
  }
}

Eigen::Vector3i WindowGeometry::origin_for_center(const Eigen::Vector3d& center) const {
  Eigen::Vector3i origin;
  for (int axis = 0; axis < 3; ++axis) {
    // Lowest voxel such that the window's middle is the grid plane nearest
    // to `center` (for odd sizes, the middle voxel contains `center`).
    const double half_cells = 0.5 * size_[axis];
    origin[axis] =
        static_cast<int>(std::floor(center[axis] * inverse_resolution_ - half_cells + 0.5));
  }
  return origin;
}

Eigen::Vector3d WindowGeometry::center() const {
  return (origin_.cast<double>() + 0.5 * size_.cast<double>()) * resolution_;
}

Eigen::Vector3i WindowGeometry::global_of_index(std::size_t index) const {
  const int rz = static_cast<int>(index % size_.z());
  const int ry = static_cast<int>((index / size_.z()) % size_.y());
  const int rx = static_cast<int>(index / (static_cast<std::size_t>(size_.z()) * size_.y()));
  const Eigen::Vector3i ring_coord(rx, ry, rz);
  Eigen::Vector3i g;
  for (int axis = 0; axis < 3; ++axis) {
    int local = ring_coord[axis] - ring_offset_[axis];
    if (local < 0) local += size_[axis];
    g[axis] = origin_[axis] + local;
  }
  return g;
}

}  // namespace swarm::perception
