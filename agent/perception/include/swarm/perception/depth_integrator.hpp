// Depth frame -> log-odds occupancy updates.
//
// Each voxel is updated at most once per frame (as OctoMap's discretised
// insertion does), hits taking precedence over misses:
//  - hit: the voxel holds the surface point of a valid pixel (every
//    pixel_stride-th row and column) with min_range <= depth <= max_range;
//  - miss: the voxel centre lies in the camera frustum between min_range and
//    max_range and at least one voxel in front of the depth measured at the
//    pixel it projects to (or the pixel's depth exceeds max_range, or the
//    pixel is invalid and invalid_as_max_range is set);
//  - padding: a voxel still unknown after the hits and misses, within
//    occlusion_padding_m behind a hit along its ray, gets one hit (the hidden
//    side of the obstacle).
// Free space is found by projecting voxel centres into the image rather than
// by tracing rays: every voxel of the frustum is visited exactly once, in
// storage order, instead of up to thousands of times by overlapping rays near
// the camera, which is what keeps one frame within the time budget.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/perception/depth_image.hpp"
#include "swarm/perception/occupancy_grid.hpp"
#include "swarm/perception/perception_params.hpp"

namespace swarm::perception {

struct IntegrationStats {
  bool ok = true;
  std::string error;  // why the frame was rejected when !ok
  std::size_t hit_voxels = 0;
  // Voxels a miss was applied to; voxels already free at the lower clamp
  // are skipped before their projection (a miss would not change them).
  std::size_t miss_voxels = 0;
  std::size_t changed_voxels = 0;  // voxels whose class changed
  std::size_t padded_voxels = 0;   // unknown voxels behind a surface marked occupied
};

class DepthIntegrator {
 public:
  explicit DepthIntegrator(const IntegrationParams& params);

  // Updates `grid` from one frame and appends the storage index of every voxel
  // whose class changed to `changed`. A malformed frame changes nothing and is
  // reported through the result.
  IntegrationStats integrate(const DepthImage& image, OccupancyGrid& grid,
                             std::vector<std::uint32_t>& changed);

 private:
  void integrate_hits(const DepthImage& image, const Eigen::Matrix3d& camera_to_world,
                      OccupancyGrid& grid);
  void integrate_free_space(const DepthImage& image, const Eigen::Matrix3d& camera_to_world,
                            OccupancyGrid& grid, std::vector<std::uint32_t>& changed,
                            IntegrationStats& stats);
  // Marks the still-unknown voxels along padding_rays_ occupied (occlusion_padding_m).
  void pad_occluded(OccupancyGrid& grid, std::vector<std::uint32_t>& changed,
                    IntegrationStats& stats);
  // Half-voxel samples behind each hit that the padding visits.
  int padding_steps(const WindowGeometry& geometry) const;

  // The padding samples of one hit are start + k * step, k = 1 .. padding_steps [m].
  struct PaddingRay {
    Eigen::Vector3d start;
    Eigen::Vector3d step;
  };

  IntegrationParams params_;
  std::vector<std::uint32_t> hits_;       // scratch: voxels hit in the current frame
  std::vector<float> free_depth_;         // scratch: per pixel, free up to this depth [m]
  std::vector<PaddingRay> padding_rays_;  // scratch: this frame's hits, in pixel order
};

}  // namespace swarm::perception
