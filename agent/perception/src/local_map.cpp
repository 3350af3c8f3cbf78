#include "swarm/perception/local_map.hpp"

#include <cmath>

namespace swarm::perception {
namespace {

WindowGeometry make_geometry(const LocalMapParams& params, const Eigen::Vector3d& center) {
  params.validate();
  WindowGeometry geometry(params.window.resolution_m, params.window.size_cells());
  geometry.set_origin(geometry.origin_for_center(center));
  return geometry;
}

}  // namespace

LocalMap::LocalMap(const LocalMapParams& params, const Eigen::Vector3d& initial_center)
    : params_(params),
      occupancy_(make_geometry(params, initial_center), LogOddsModel::from(params.integration)),
      esdf_(occupancy_.geometry(), params.esdf.unknown_policy == UnknownPolicy::kOccupied,
            params.esdf.max_distance_m),
      integrator_(params.integration) {}

FrameUpdate LocalMap::integrate_frame(const DepthImage& frame) {
  FrameUpdate update;
  if (auto error = check_depth_image(frame)) {
    update.ok = false;
    update.error = *error;
    return update;
  }
  update.recentered = recenter_if_needed(frame.camera_position);
  update.integration = integrate_depth(frame);
  update.esdf = update_esdf();
  return update;
}

bool LocalMap::recenter(const Eigen::Vector3d& center) {
  return move_window(occupancy_.geometry().origin_for_center(center));
}

bool LocalMap::move_window(const Eigen::Vector3i& origin) {
  if (origin == occupancy_.geometry().origin()) return false;
  occupancy_.shift_to(origin);
  esdf_.shift_to(origin, edt_occupied(VoxelClass::kUnknown));
  // The voxels entering the window are unknown, so a held peer voxel among
  // them always takes its class.
  const WindowGeometry& geometry = occupancy_.geometry();
  hold_.release(geometry, [&](const Eigen::Vector3i& g, VoxelClass voxel_class) {
    apply_peer(geometry.index(g), voxel_class);
  });
  return true;
}

bool LocalMap::recenter_if_needed(const Eigen::Vector3d& position) {
  // Only the axes beyond the threshold move: a domain change along an axis
  // costs the ESDF a full pass along it, so level flight must not move z.
  const WindowGeometry& geometry = occupancy_.geometry();
  const Eigen::Vector3d offset = position - geometry.center();
  const Eigen::Vector3i centred = geometry.origin_for_center(position);
  Eigen::Vector3i origin = geometry.origin();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(offset[axis]) > params_.window.recenter_threshold_m) origin[axis] = centred[axis];
  }
  return move_window(origin);
}

IntegrationStats LocalMap::integrate_depth(const DepthImage& frame) {
  changed_.clear();
  IntegrationStats stats = integrator_.integrate(frame, occupancy_, changed_);
  forward_changes();
  return stats;
}

EsdfUpdateStats LocalMap::update_esdf() { return esdf_.update(); }

void LocalMap::forward_changes() {
  for (const std::uint32_t index : changed_) {
    esdf_.set_occupied(index, edt_occupied(occupancy_.voxel_class(index)));
  }
  const WindowGeometry& geometry = occupancy_.geometry();
  if (change_log_on_) {
    for (const std::uint32_t index : changed_)
      change_log_.push_back(geometry.global_of_index(index));
  }
  if (occupied_log_on_) {
    for (const std::uint32_t index : changed_) {
      if (occupancy_.voxel_class(index) == VoxelClass::kOccupied) {
        occupied_log_.push_back({geometry.global_of_index(index), false});
      }
    }
  }
  changed_.clear();
}

bool LocalMap::apply_peer(std::size_t index, VoxelClass voxel_class) {
  if (!occupancy_.set_peer_class(index, voxel_class)) return false;
  esdf_.set_occupied(index, edt_occupied(voxel_class));
  if (occupied_log_on_ && voxel_class == VoxelClass::kOccupied) {
    occupied_log_.push_back({occupancy_.geometry().global_of_index(index), true});
  }
  return true;
}

FuseStats LocalMap::fuse(const mapshare::DecodedUpdate& voxels, const mapshare::VoxelBox& box,
                         double resolution_m) {
  FuseStats stats;
  const WindowGeometry& geometry = occupancy_.geometry();
  // Grids of different resolution do not share voxels; a relative tolerance
  // absorbs the float round trip of the configured value.
  constexpr double kResolutionTolerance = 1e-9;
  if (!(std::abs(resolution_m - geometry.resolution()) <=
        kResolutionTolerance * geometry.resolution())) {
    stats.ok = false;
    stats.error = "resolution " + std::to_string(resolution_m) + " m differs from the window's " +
                  std::to_string(geometry.resolution()) + " m";
    return stats;
  }
  const Eigen::Vector3d center = geometry.center();
  auto apply = [&](const std::vector<std::uint32_t>& list, VoxelClass voxel_class) {
    for (const std::uint32_t local : list) {
      const Eigen::Vector3i g = box.global(local);
      if (!geometry.contains(g)) {
        if (hold_.hold(g, voxel_class, center, geometry.resolution())) ++stats.held;
        continue;
      }
      ++stats.in_window;
      const std::size_t index = geometry.index(g);
      if (occupancy_.own_observed(index)) continue;
      ++stats.applied;
      if (apply_peer(index, voxel_class)) ++stats.changed;
    }
  };
  apply(voxels.occupied, VoxelClass::kOccupied);
  apply(voxels.free, VoxelClass::kFree);
  return stats;
}

VoxelClass LocalMap::voxel_class(const Eigen::Vector3d& p) const {
  const WindowGeometry& geometry = occupancy_.geometry();
  const Eigen::Vector3i g = geometry.global_index(p);
  if (!geometry.contains(g)) return VoxelClass::kUnknown;
  return occupancy_.voxel_class(geometry.index(g));
}

void LocalMap::set_voxel_class(const Eigen::Vector3d& p, VoxelClass voxel_class) {
  const WindowGeometry& geometry = occupancy_.geometry();
  const Eigen::Vector3i g = geometry.global_index(p);
  if (!geometry.contains(g)) return;
  const std::size_t index = geometry.index(g);
  if (occupancy_.set_class(index, voxel_class)) {
    esdf_.set_occupied(index, edt_occupied(voxel_class));
  }
}

}  // namespace swarm::perception
