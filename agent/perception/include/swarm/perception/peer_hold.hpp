// Peers' voxels outside the rolling window, kept until the window reaches
// them. A peer's update covers the peer's own window, which a neighbour's
// window overlaps only in part; without this store everything a peer saw
// beyond the receiver's window would be lost, and a UAV flying into space
// only its neighbour has seen would meet it unknown (the use case of
// collective perception).
//
// Bounded twice: a voxel farther than `radius_m` from the window centre is
// not held (and is forgotten once the window moves away from it), and at
// most `max_voxels` are held (new ones are refused beyond that, so the store
// depends only on the order of the updates, which lockstep fixes).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "swarm/perception/occupancy_grid.hpp"
#include "swarm/perception/window_geometry.hpp"

namespace swarm::perception {

struct PeerHoldParams {
  double radius_m = 0.0;       // 0: nothing is held
  std::size_t max_voxels = 0;  // most voxels held at once
};

class PeerHold {
 public:
  void set_params(const PeerHoldParams& params) { params_ = params; }
  const PeerHoldParams& params() const { return params_; }

  // Holds a peer's class (kFree or kOccupied) of global voxel g, which lies
  // outside the window centred at `window_center`; a newer class replaces
  // an older one. Returns false when it is not held (too far, store full,
  // outside the packable range).
  bool hold(const Eigen::Vector3i& g, VoxelClass voxel_class, const Eigen::Vector3d& window_center,
            double resolution_m);

  // After the window moved: calls apply(g, class) for every held voxel that
  // `geometry` now contains and drops it from the store; drops the voxels
  // farther than radius_m from the new centre.
  template <class Apply>
  void release(const WindowGeometry& geometry, Apply&& apply);

  std::size_t size() const { return held_.size(); }
  std::uint64_t refused() const { return refused_; }

  // Global voxel <-> key: 21 bits per axis, |g| < 2^20 (105 km at 0.1 m).
  static std::optional<std::uint64_t> key_of(const Eigen::Vector3i& g);
  static Eigen::Vector3i voxel_of(std::uint64_t key);

 private:
  bool near(const Eigen::Vector3i& g, const Eigen::Vector3d& center, double resolution_m) const;

  PeerHoldParams params_;
  std::unordered_map<std::uint64_t, VoxelClass> held_;
  std::uint64_t refused_ = 0;
};

template <class Apply>
void PeerHold::release(const WindowGeometry& geometry, Apply&& apply) {
  if (held_.empty()) return;
  const Eigen::Vector3d center = geometry.center();
  // Each held voxel is visited once; what is applied or dropped does not
  // depend on the visiting order (every voxel is independent).
  for (auto it = held_.begin(); it != held_.end();) {
    const Eigen::Vector3i g = voxel_of(it->first);
    if (geometry.contains(g)) {
      apply(g, it->second);
      it = held_.erase(it);
    } else if (!near(g, center, geometry.resolution())) {
      it = held_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace swarm::perception
