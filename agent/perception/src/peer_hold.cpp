#include "swarm/perception/peer_hold.hpp"

namespace swarm::perception {
namespace {

constexpr int kKeyBits = 21;
constexpr std::int64_t kKeyOffset = std::int64_t{1} << (kKeyBits - 1);
constexpr std::uint64_t kKeyMask = (std::uint64_t{1} << kKeyBits) - 1;

}  // namespace

std::optional<std::uint64_t> PeerHold::key_of(const Eigen::Vector3i& g) {
  std::uint64_t key = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const std::int64_t shifted = static_cast<std::int64_t>(g[axis]) + kKeyOffset;
    if (shifted < 0 || shifted > static_cast<std::int64_t>(kKeyMask)) return std::nullopt;
    key = (key << kKeyBits) | static_cast<std::uint64_t>(shifted);
  }
  return key;
}

Eigen::Vector3i PeerHold::voxel_of(std::uint64_t key) {
  Eigen::Vector3i g;
  for (int axis = 2; axis >= 0; --axis) {
    g[axis] = static_cast<int>(static_cast<std::int64_t>(key & kKeyMask) - kKeyOffset);
    key >>= kKeyBits;
  }
  return g;
}

bool PeerHold::near(const Eigen::Vector3i& g, const Eigen::Vector3d& center,
                    double resolution_m) const {
  const Eigen::Vector3d p = (g.cast<double>() + Eigen::Vector3d::Constant(0.5)) * resolution_m;
  return (p - center).squaredNorm() <= params_.radius_m * params_.radius_m;
}

bool PeerHold::hold(const Eigen::Vector3i& g, VoxelClass voxel_class,
                    const Eigen::Vector3d& window_center, double resolution_m) {
  if (params_.radius_m <= 0.0 || voxel_class == VoxelClass::kUnknown) return false;
  const std::optional<std::uint64_t> key = key_of(g);
  if (!key || !near(g, window_center, resolution_m)) return false;
  auto it = held_.find(*key);
  if (it != held_.end()) {
    it->second = voxel_class;
    return true;
  }
  if (held_.size() >= params_.max_voxels) {
    ++refused_;
    return false;
  }
  held_.emplace(*key, voxel_class);
  return true;
}

}  // namespace swarm::perception
