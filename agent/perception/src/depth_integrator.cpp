#include "swarm/perception/depth_integrator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace swarm::perception {
namespace {

// A half-space n . p_camera >= offset bounding the camera frustum.
struct HalfSpace {
  Eigen::Vector3d normal;
  double offset;
};

// Range [lo, hi] of integer steps k with n . (start + k * step) >= offset,
// intersected with the incoming range.
void clip_steps(const HalfSpace& h, const Eigen::Vector3d& start, const Eigen::Vector3d& step,
                int& lo, int& hi) {
  // Slack in steps so that rounding never drops a voxel on the boundary; the
  // per-voxel checks that follow are exact.
  constexpr double kSlackSteps = 1e-6;
  // A plane parallel to the line (within rounding) clips all or nothing.
  constexpr double kParallelSlope = 1e-12;
  const double a = h.normal.dot(start) - h.offset;
  const double s = h.normal.dot(step);
  if (std::abs(s) < kParallelSlope) {
    if (a < 0.0) hi = lo - 1;
    return;
  }
  const double bound = -a / s;
  if (s > 0.0) {
    lo = std::max(lo, static_cast<int>(std::ceil(bound - kSlackSteps)));
  } else {
    hi = std::min(hi, static_cast<int>(std::floor(bound + kSlackSteps)));
  }
}

}  // namespace

DepthIntegrator::DepthIntegrator(const IntegrationParams& params) : params_(params) {
  params_.validate();
}

IntegrationStats DepthIntegrator::integrate(const DepthImage& image, OccupancyGrid& grid,
                                            std::vector<std::uint32_t>& changed) {
  IntegrationStats stats;
  if (auto error = check_depth_image(image)) {
    stats.ok = false;
    stats.error = *error;
    return stats;
  }
  const Eigen::Matrix3d camera_to_world = image.camera_orientation.normalized().toRotationMatrix();
  const std::size_t changed_before = changed.size();

  integrate_hits(image, camera_to_world, grid);
  for (const std::uint32_t index : hits_) {
    if (grid.observe_hit(index)) changed.push_back(index);
  }
  stats.hit_voxels = hits_.size();

  integrate_free_space(image, camera_to_world, grid, changed, stats);
  pad_occluded(grid, changed, stats);

  for (const std::uint32_t index : hits_) grid.clear_mark(index);
  hits_.clear();
  stats.changed_voxels = changed.size() - changed_before;
  return stats;
}

void DepthIntegrator::integrate_hits(const DepthImage& image,
                                     const Eigen::Matrix3d& camera_to_world, OccupancyGrid& grid) {
  const WindowGeometry& geometry = grid.geometry();
  const int stride = params_.pixel_stride;
  // Half-voxel steps along the ray so that no voxel behind the surface is skipped.
  const double padding_step = 0.5 * geometry.resolution();
  const bool padding = padding_steps(geometry) > 0;
  for (int v = 0; v < image.height; v += stride) {
    const double ray_y = (v - image.cy) / image.fy;
    for (int u = 0; u < image.width; u += stride) {
      const std::uint16_t raw = image.at(u, v);
      if (raw == 0) continue;
      const double z = raw * kMetresPerDepthUnit;
      if (z < params_.min_range_m || z > params_.max_range_m) continue;
      const Eigen::Vector3d p_camera((u - image.cx) / image.fx * z, ray_y * z, z);
      const Eigen::Vector3d p_world = camera_to_world * p_camera + image.camera_position;
      if (padding) {
        padding_rays_.push_back(
            {p_world, Eigen::Vector3d(camera_to_world * p_camera.normalized() * padding_step)});
      }
      const Eigen::Vector3i g = geometry.global_index(p_world);
      if (!geometry.contains(g)) continue;
      const std::size_t index = geometry.index(g);
      if (grid.marked(index)) continue;
      grid.set_mark(index);
      hits_.push_back(static_cast<std::uint32_t>(index));
    }
  }
}

int DepthIntegrator::padding_steps(const WindowGeometry& geometry) const {
  const double padding_step = 0.5 * geometry.resolution();
  return static_cast<int>(std::floor(params_.occlusion_padding_m / padding_step));
}

void DepthIntegrator::pad_occluded(OccupancyGrid& grid, std::vector<std::uint32_t>& changed,
                                   IntegrationStats& stats) {
  // After this frame's hits and misses: a voxel observed now or before is
  // no longer unknown, and the first padding hit makes it occupied, so each
  // voxel is padded at most once however many rays pass behind it. Rays are
  // walked in pixel order, samples in order along each ray.
  const WindowGeometry& geometry = grid.geometry();
  const int steps = padding_steps(geometry);
  const Eigen::Vector3i last_cell = geometry.size() - Eigen::Vector3i::Ones();
  // The last box found to hold no unknown voxel (initially empty). Padding
  // only turns unknown voxels occupied, so it stays so for the whole walk,
  // and so does every box inside it: neighbouring pixels' rays mostly need
  // no query.
  Eigen::Vector3i known_lo = Eigen::Vector3i::Ones();
  Eigen::Vector3i known_hi = Eigen::Vector3i::Zero();
  for (const PaddingRay& ray : padding_rays_) {
    auto sample = [&ray, &geometry](int k) {
      return geometry.global_index(ray.start + k * ray.step);
    };
    // Each coordinate of start + k * step, hence its floor, is monotonic in
    // k (every rounding step is), so every sample lies in the box spanned by
    // the first and the last. If the part of that box inside the window holds
    // no unknown voxel, no sample would pad anything: the ray is skipped.
    const Eigen::Vector3i first = sample(1) - geometry.origin();
    const Eigen::Vector3i last = sample(steps) - geometry.origin();
    const Eigen::Vector3i lo = first.cwiseMin(last).cwiseMax(0);
    const Eigen::Vector3i hi = first.cwiseMax(last).cwiseMin(last_cell);
    if ((lo.array() > hi.array()).any()) continue;
    if ((lo.array() >= known_lo.array()).all() && (hi.array() <= known_hi.array()).all()) continue;
    if (!grid.any_unknown(lo, hi)) {
      known_lo = lo;
      known_hi = hi;
      continue;
    }
    for (int k = 1; k <= steps; ++k) {
      const Eigen::Vector3i behind = sample(k);
      if (!geometry.contains(behind)) continue;
      const std::size_t index = geometry.index(behind);
      if (grid.voxel_class(index) != VoxelClass::kUnknown) continue;
      ++stats.padded_voxels;
      if (grid.observe_hit(index)) changed.push_back(static_cast<std::uint32_t>(index));
    }
  }
  padding_rays_.clear();
}

void DepthIntegrator::integrate_free_space(const DepthImage& image,
                                           const Eigen::Matrix3d& camera_to_world,
                                           OccupancyGrid& grid, std::vector<std::uint32_t>& changed,
                                           IntegrationStats& stats) {
  const WindowGeometry& geometry = grid.geometry();
  const double res = geometry.resolution();
  const double near = params_.min_range_m;
  const double far = params_.max_range_m;
  // A voxel is free only if its centre is at least one voxel in front of the
  // surface, so that a voxel the surface passes through is never cleared.
  const double margin = res;

  // Image borders as ray slopes x/z (left, right) and y/z (top, bottom):
  // pixel centres are at integer coordinates, so the image spans
  // [-0.5, width - 0.5] x [-0.5, height - 0.5].
  const double left = (-0.5 - image.cx) / image.fx;
  const double right = (image.width - 0.5 - image.cx) / image.fx;
  const double top = (-0.5 - image.cy) / image.fy;
  const double bottom = (image.height - 0.5 - image.cy) / image.fy;
  const std::array<HalfSpace, 6> frustum = {{
      {Eigen::Vector3d(0, 0, 1), near},
      {Eigen::Vector3d(0, 0, -1), -far},
      {Eigen::Vector3d(1, 0, -left), 0.0},
      {Eigen::Vector3d(-1, 0, right), 0.0},
      {Eigen::Vector3d(0, 1, -top), 0.0},
      {Eigen::Vector3d(0, -1, bottom), 0.0},
  }};

  // World bounding box of the frustum (apex and far-plane corners), in
  // window-local voxel coordinates.
  Eigen::Vector3d lo_w = image.camera_position;
  Eigen::Vector3d hi_w = image.camera_position;
  for (const double sx : {left, right}) {
    for (const double sy : {top, bottom}) {
      const Eigen::Vector3d corner =
          camera_to_world * Eigen::Vector3d(sx * far, sy * far, far) + image.camera_position;
      lo_w = lo_w.cwiseMin(corner);
      hi_w = hi_w.cwiseMax(corner);
    }
  }
  const Eigen::Vector3i lo = (geometry.global_index(lo_w) - geometry.origin()).cwiseMax(0);
  const Eigen::Vector3i hi = (geometry.global_index(hi_w) - geometry.origin())
                                 .cwiseMin(geometry.size() - Eigen::Vector3i::Ones());
  if ((lo.array() > hi.array()).any()) return;

  // Camera-frame position of voxel centres, affine in the local indices.
  const Eigen::Matrix3d world_to_camera = camera_to_world.transpose();
  const Eigen::Vector3d step_x = world_to_camera.col(0) * res;
  const Eigen::Vector3d step_y = world_to_camera.col(1) * res;
  const Eigen::Vector3d step_z = world_to_camera.col(2) * res;
  const Eigen::Vector3d origin_camera =
      world_to_camera * (geometry.voxel_center(geometry.origin()) - image.camera_position);

  // Per pixel: the largest voxel-centre depth that is free along it. Beyond
  // max range (or invalid, if configured) every depth up to max range is free;
  // otherwise free ends one margin in front of the measured surface.
  free_depth_.resize(image.depth_mm.size());
  for (std::size_t i = 0; i < image.depth_mm.size(); ++i) {
    const std::uint16_t raw = image.depth_mm[i];
    const double measured = raw * kMetresPerDepthUnit;
    double limit = measured - margin;
    if (raw == 0) limit = params_.invalid_as_max_range ? far : -1.0;
    if (measured > far) limit = far;
    free_depth_[i] = static_cast<float>(limit);
  }

  const int width = image.width;
  const int height = image.height;
  // Homogeneous image coordinates (fx x + (cx + 0.5) z, fy y + (cy + 0.5) z)
  // of the voxel centre: u = first / z rounds to the nearest pixel.
  const double u_offset = image.cx + 0.5;
  const double v_offset = image.cy + 0.5;
  const double du_dz = image.fx * step_z.x() + u_offset * step_z.z();
  const double dv_dz = image.fy * step_z.y() + v_offset * step_z.z();
  for (int lx = lo.x(); lx <= hi.x(); ++lx) {
    const int rx = geometry.ring(0, lx);
    for (int ly = lo.y(); ly <= hi.y(); ++ly) {
      const int ry = geometry.ring(1, ly);
      const Eigen::Vector3d line_start = origin_camera + lx * step_x + ly * step_y;
      int z_lo = lo.z();
      int z_hi = hi.z();
      for (const HalfSpace& h : frustum) clip_steps(h, line_start, step_z, z_lo, z_hi);
      if (z_lo > z_hi) continue;
      const std::size_t line_base = geometry.linear(rx, ry, 0);
      const double u0 = image.fx * line_start.x() + u_offset * line_start.z();
      const double v0 = image.fy * line_start.y() + v_offset * line_start.z();
      for (int lz = z_lo; lz <= z_hi; ++lz) {
        const std::size_t index = line_base + geometry.ring(2, lz);
        // Most of a frustum was free at the clamp before this frame: those
        // voxels need no projection.
        if (grid.at_miss_floor(index)) continue;
        const double z = line_start.z() + lz * step_z.z();
        if (z < near || z > far) continue;
        const double inv_z = 1.0 / z;
        // Truncation instead of floor: the two differ only below 0, where the
        // clamp maps both to column 0 (and std::floor is a libm call here).
        const int u = std::clamp(static_cast<int>((u0 + lz * du_dz) * inv_z), 0, width - 1);
        const int v = std::clamp(static_cast<int>((v0 + lz * dv_dz) * inv_z), 0, height - 1);
        if (!(z < free_depth_[static_cast<std::size_t>(v) * width + u])) continue;
        if (grid.marked(index)) continue;
        ++stats.miss_voxels;
        if (grid.observe_miss(index)) changed.push_back(static_cast<std::uint32_t>(index));
      }
    }
  }
}

}  // namespace swarm::perception
