// Geometry of the rolling window: which global voxels it holds and where each
// is stored.
//
// Global voxel g = floor(p / resolution) covers [g, g + 1) * resolution; its
// centre is (g + 0.5) * resolution. The window holds the voxels
// origin .. origin + size - 1 on each axis. Storage is a ring buffer per axis
// (ring coordinate = g mod size), so moving the window rewrites only the slabs
// that enter it and never copies the rest. Linear index of ring coordinates
// (rx, ry, rz) is (rx * ny + ry) * nz + rz: z is contiguous.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace swarm::perception {

class WindowGeometry {
 public:
  WindowGeometry(double resolution_m, const Eigen::Vector3i& size_cells);

  double resolution() const { return resolution_; }
  double inverse_resolution() const { return inverse_resolution_; }
  const Eigen::Vector3i& size() const { return size_; }
  const Eigen::Vector3i& origin() const { return origin_; }
  std::size_t voxel_count() const { return voxel_count_; }

  // Places the window's lowest voxel at global index `origin`.
  void set_origin(const Eigen::Vector3i& origin);
  // Origin that centres the window on `center` (snapped to the voxel grid).
  Eigen::Vector3i origin_for_center(const Eigen::Vector3d& center) const;
  // Geometric centre of the window [m].
  Eigen::Vector3d center() const;
  Eigen::Vector3d min_corner() const { return origin_.cast<double>() * resolution_; }
  Eigen::Vector3d max_corner() const { return (origin_ + size_).cast<double>() * resolution_; }

  Eigen::Vector3i global_index(const Eigen::Vector3d& p) const {
    return Eigen::Vector3i(floor_to_int(p.x() * inverse_resolution_),
                           floor_to_int(p.y() * inverse_resolution_),
                           floor_to_int(p.z() * inverse_resolution_));
  }
  // floor for finite values within int range; inlined, unlike std::floor on
  // the baseline x86-64 target (no SSE4.1 round instruction).
  static int floor_to_int(double x) {
    const int truncated = static_cast<int>(x);
    return truncated - (x < truncated ? 1 : 0);
  }
  Eigen::Vector3d voxel_center(const Eigen::Vector3i& g) const {
    return (g.cast<double>() + Eigen::Vector3d::Constant(0.5)) * resolution_;
  }
  bool contains(const Eigen::Vector3i& g) const {
    const Eigen::Vector3i local = g - origin_;
    return local.x() >= 0 && local.y() >= 0 && local.z() >= 0 && local.x() < size_.x() &&
           local.y() < size_.y() && local.z() < size_.z();
  }
  // Ring coordinate of window-local coordinate `local` (0 <= local < size) on `axis`.
  int ring(int axis, int local) const {
    const int r = local + ring_offset_[axis];
    return r >= size_[axis] ? r - size_[axis] : r;
  }
  std::size_t linear(int rx, int ry, int rz) const {
    return (static_cast<std::size_t>(rx) * size_.y() + ry) * size_.z() + rz;
  }
  // Storage index of a global voxel; requires contains(g).
  std::size_t index(const Eigen::Vector3i& g) const {
    const Eigen::Vector3i local = g - origin_;
    return linear(ring(0, local.x()), ring(1, local.y()), ring(2, local.z()));
  }
  // Storage index of window-local coordinates.
  std::size_t index_local(int lx, int ly, int lz) const {
    return linear(ring(0, lx), ring(1, ly), ring(2, lz));
  }
  // Global voxel stored at a storage index.
  Eigen::Vector3i global_of_index(std::size_t index) const;

  // Calls fn(storage_index) for every voxel of the window at `new_origin`
  // that the window at `old_origin` did not hold (the slabs entering).
  template <class Fn>
  void for_each_entering(const Eigen::Vector3i& old_origin, const Eigen::Vector3i& new_origin,
                         Fn&& fn) const;

 private:
  double resolution_;
  double inverse_resolution_;
  Eigen::Vector3i size_;
  Eigen::Vector3i origin_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i ring_offset_ = Eigen::Vector3i::Zero();
  std::size_t voxel_count_;
};

template <class Fn>
void WindowGeometry::for_each_entering(const Eigen::Vector3i& old_origin,
                                       const Eigen::Vector3i& new_origin, Fn&& fn) const {
  // Storage slots are a property of the global index (g mod size), so the
  // enumeration below is valid whatever origin the geometry currently holds.
  auto slot = [this](int axis, int g) {
    const int m = g % size_[axis];
    return m < 0 ? m + size_[axis] : m;
  };
  auto was_held = [&](int axis, int g) {
    return g >= old_origin[axis] && g < old_origin[axis] + size_[axis];
  };
  const int nz = size_.z();
  // Along a z line whose (x, y) was held, the entering cells are the z range
  // outside the old window: below it or above it (one of them is empty).
  const int z_lo = new_origin.z();
  const int z_hi = new_origin.z() + nz;  // exclusive
  const int held_lo = std::max(z_lo, old_origin.z());
  const int held_hi = std::min(z_hi, old_origin.z() + nz);
  const bool z_overlap = held_lo < held_hi;
  auto visit_z = [&](std::size_t line, int from, int to) {
    int sz = slot(2, from);
    for (int gz = from; gz < to; ++gz) {
      fn(line + sz);
      if (++sz == nz) sz = 0;
    }
  };
  for (int gx = new_origin.x(); gx < new_origin.x() + size_.x(); ++gx) {
    const bool x_held = was_held(0, gx);
    const int sx = slot(0, gx);
    for (int gy = new_origin.y(); gy < new_origin.y() + size_.y(); ++gy) {
      const std::size_t line = linear(sx, slot(1, gy), 0);
      if (x_held && was_held(1, gy) && z_overlap) {
        visit_z(line, z_lo, held_lo);
        visit_z(line, held_hi, z_hi);
      } else {
        visit_z(line, z_lo, z_hi);
      }
    }
  }
}

}  // namespace swarm::perception
