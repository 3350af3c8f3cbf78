// The agent's local map: rolling log-odds occupancy window + exact signed
// distance field, fed by depth frames and queried by the planner. This is the
// whole public surface the agent node needs (no DDS here).
//
//   LocalMap map(params);
//   map.integrate_frame(frame);          // per sim/depth frame
//   double d = map.distance(p);          // planner queries
//   DistanceSample s = map.distance_and_gradient(p);
//
// Not internally synchronised: const queries may run concurrently with each
// other, but not with integrate_frame / recenter / update_esdf.
#pragma once

#include <cstdint>
#include <vector>

#include "swarm/perception/depth_image.hpp"
#include "swarm/perception/depth_integrator.hpp"
#include "swarm/perception/esdf.hpp"
#include "swarm/perception/occupancy_grid.hpp"
#include "swarm/perception/perception_params.hpp"

namespace swarm::perception {

struct FrameUpdate {
  bool ok = true;
  std::string error;        // why the frame was rejected when !ok
  bool recentered = false;  // the window moved before integrating
  IntegrationStats integration;
  EsdfUpdateStats esdf;
};

class LocalMap {
 public:
  // Throws ConfigError on invalid parameters. The window starts centred on
  // `initial_center` with every voxel unknown.
  explicit LocalMap(const LocalMapParams& params,
                    const Eigen::Vector3d& initial_center = Eigen::Vector3d::Zero());

  // Recentres the window on the camera if it drifted beyond the recentre
  // threshold, integrates the frame and brings the ESDF up to date.
  FrameUpdate integrate_frame(const DepthImage& frame);

  // Lower-level steps of integrate_frame, for callers that batch frames.
  // recenter moves the window so that it is centred on `center` (snapped to
  // the voxel grid); returns true if the window moved.
  bool recenter(const Eigen::Vector3d& center);
  // Moves only the axes along which `position` is farther than the
  // recentre threshold from the window centre.
  bool recenter_if_needed(const Eigen::Vector3d& position);
  IntegrationStats integrate_depth(const DepthImage& frame);
  EsdfUpdateStats update_esdf();

  // Signed distance [m] and gradient by trilinear interpolation (see esdf.hpp
  // for the convention, outside-window behaviour and units).
  double distance(const Eigen::Vector3d& p) const { return esdf_.distance(p); }
  DistanceSample distance_and_gradient(const Eigen::Vector3d& p) const {
    return esdf_.distance_and_gradient(p);
  }

  // Class of the voxel containing p; kUnknown outside the window.
  VoxelClass voxel_class(const Eigen::Vector3d& p) const;
  // Forces the class of the voxel containing p (tests, prior knowledge); no
  // effect outside the window. Takes effect in the ESDF at update_esdf().
  void set_voxel_class(const Eigen::Vector3d& p, VoxelClass voxel_class);

  const WindowGeometry& window() const { return occupancy_.geometry(); }
  const Esdf& esdf() const { return esdf_; }
  const OccupancyGrid& occupancy() const { return occupancy_; }
  const LocalMapParams& params() const { return params_; }

 private:
  bool edt_occupied(VoxelClass voxel_class) const {
    return voxel_class == VoxelClass::kOccupied ||
           (voxel_class == VoxelClass::kUnknown &&
            params_.esdf.unknown_policy == UnknownPolicy::kOccupied);
  }
  void forward_changes();
  bool move_window(const Eigen::Vector3i& origin);

  LocalMapParams params_;
  OccupancyGrid occupancy_;
  Esdf esdf_;
  DepthIntegrator integrator_;
  std::vector<std::uint32_t> changed_;  // scratch: voxels whose class changed
};

}  // namespace swarm::perception
