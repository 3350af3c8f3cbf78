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

#include "swarm/mapshare/map_update.hpp"
#include "swarm/perception/depth_image.hpp"
#include "swarm/perception/depth_integrator.hpp"
#include "swarm/perception/esdf.hpp"
#include "swarm/perception/occupancy_grid.hpp"
#include "swarm/perception/peer_hold.hpp"
#include "swarm/perception/perception_params.hpp"

namespace swarm::perception {

struct FrameUpdate {
  bool ok = true;
  std::string error;        // why the frame was rejected when !ok
  bool recentered = false;  // the window moved before integrating
  IntegrationStats integration;
  EsdfUpdateStats esdf;
};

// What fusing one peer update did.
struct FuseStats {
  bool ok = true;
  std::string error;          // why the update was refused when !ok
  std::size_t in_window = 0;  // voxels of the update inside the window
  std::size_t applied = 0;    // of those, not observed by the own camera: took the peer's class
  std::size_t changed = 0;    // of those, whose class changed
  std::size_t held = 0;       // outside the window, kept for when the window reaches them
};

// A voxel that turned occupied, and whether a peer's update or the own
// camera did it (the occupied log).
struct OccupiedEvent {
  Eigen::Vector3i voxel;  // global index
  bool from_peer = false;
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

  // Collective perception (swarm/map_update). With the change log on, every
  // voxel whose class the own depth changes is appended (global index) to
  // change_log(), which the caller drains when it builds an update; peers'
  // voxels never enter it. Off by default: nothing is recorded.
  void set_change_log(bool on) { change_log_on_ = on; }
  std::vector<Eigen::Vector3i>& change_log() { return change_log_; }
  // Takes a peer's voxels (local indices of `box`, as decoded) where the own
  // camera has not observed the voxel: own observations win, and the first
  // own observation of a peer's voxel replaces it. Voxels outside the window
  // are held as set_peer_hold says (dropped without it). Refused (nothing
  // changes) when the resolution differs from the window's. Takes effect in
  // the ESDF at update_esdf().
  FuseStats fuse(const mapshare::DecodedUpdate& voxels, const mapshare::VoxelBox& box,
                 double resolution_m);

  // Peers' voxels outside the window are kept (peer_hold.hpp) and fused
  // when the window moves over them, before the frame that moved it is
  // integrated (so that frame's own observations win). Off by default.
  void set_peer_hold(const PeerHoldParams& params) { hold_.set_params(params); }
  const PeerHold& peer_hold() const { return hold_; }

  // With the occupied log on, every voxel that turns occupied (own frame,
  // peer update, held peer voxel reached) is appended to occupied_log(),
  // which the caller drains. Off by default: nothing is recorded.
  void set_occupied_log(bool on) { occupied_log_on_ = on; }
  std::vector<OccupiedEvent>& occupied_log() { return occupied_log_; }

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
  // A peer's class into an in-window voxel the own camera has not observed;
  // returns true when the class changed.
  bool apply_peer(std::size_t index, VoxelClass voxel_class);

  LocalMapParams params_;
  OccupancyGrid occupancy_;
  Esdf esdf_;
  DepthIntegrator integrator_;
  std::vector<std::uint32_t> changed_;  // scratch: voxels whose class changed
  bool change_log_on_ = false;
  std::vector<Eigen::Vector3i> change_log_;
  PeerHold hold_;
  bool occupied_log_on_ = false;
  std::vector<OccupiedEvent> occupied_log_;
};

}  // namespace swarm::perception
