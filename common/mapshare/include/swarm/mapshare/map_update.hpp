// One agent's map update for its peers (swarm/map_update, idl/swarm.idl):
// the voxels its own depth camera turned occupied or free since its previous
// update, as run streams (run_codec.hpp) over a box of the world voxel grid.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace swarm::mapshare {

// Most voxels a box of an update may hold: 16.7 M, forty times the default
// 10 x 10 x 4 m window at 0.1 m; bounds what a receiver decodes.
inline constexpr std::uint64_t kMaxBoxVoxels = std::uint64_t{1} << 24;

// Voxels origin .. origin + size - 1 of the world grid; local index of
// voxel g is ((g.x - origin.x) * size.y + (g.y - origin.y)) * size.z + (g.z - origin.z).
struct VoxelBox {
  Eigen::Vector3i origin = Eigen::Vector3i::Zero();
  Eigen::Vector3i size = Eigen::Vector3i::Zero();

  std::uint64_t voxel_count() const {
    return static_cast<std::uint64_t>(size.x()) * static_cast<std::uint64_t>(size.y()) *
           static_cast<std::uint64_t>(size.z());
  }
  bool contains(const Eigen::Vector3i& g) const {
    const Eigen::Vector3i l = g - origin;
    return (l.array() >= 0).all() && (l.array() < size.array()).all();
  }
  // Requires contains(g).
  std::uint32_t local_index(const Eigen::Vector3i& g) const {
    const Eigen::Vector3i l = g - origin;
    return static_cast<std::uint32_t>(
        (static_cast<std::uint64_t>(l.x()) * size.y() + l.y()) * size.z() + l.z());
  }
  // Requires local < voxel_count().
  Eigen::Vector3i global(std::uint32_t local) const {
    const auto nz = static_cast<std::uint32_t>(size.z());
    const auto ny = static_cast<std::uint32_t>(size.y());
    const auto z = static_cast<int>(local % nz);
    const auto y = static_cast<int>((local / nz) % ny);
    const auto x = static_cast<int>(local / nz / ny);
    return origin + Eigen::Vector3i(x, y, z);
  }
};

// CDR bytes of a swarm_msgs_MapUpdate sample besides the two streams'
// contents (fields, alignment, the two sequence lengths; up to 3 bytes of
// padding between the streams on top); RTPS/UDP/IP headers come on top.
inline constexpr std::size_t kFixedSampleBytes = 124;

struct MapUpdate {
  std::uint16_t uav_id = 0;
  std::uint32_t seq = 0;   // per UAV, starts at 1
  std::uint64_t tick = 0;  // lockstep tick it was written at (0 in real time)
  double stamp_s = 0.0;    // capture time of the newest depth frame it holds
  Eigen::Vector3d camera_position = Eigen::Vector3d::Zero();  // m, world, at stamp_s
  Eigen::Quaterniond camera_orientation = Eigen::Quaterniond::Identity();
  double resolution_m = 0.0;  // voxel edge of the sender's grid
  VoxelBox box;
  std::uint32_t occupied_voxels = 0;  // voxels in occupied_runs
  std::uint32_t free_voxels = 0;      // voxels in free_runs
  std::vector<std::uint8_t> occupied_runs;
  std::vector<std::uint8_t> free_runs;

  std::size_t encoded_bytes() const { return occupied_runs.size() + free_runs.size(); }
};

// The voxels of an update as local indices of its box, each list strictly
// increasing.
struct DecodedUpdate {
  std::vector<std::uint32_t> occupied;
  std::vector<std::uint32_t> free;
};

// Decodes both streams. Returns the reason (naming the stream) when the box
// is empty or larger than kMaxBoxVoxels, a stream is malformed, a count
// disagrees with its stream, or a voxel is in both streams.
std::optional<std::string> decode(const MapUpdate& update, DecodedUpdate& out);

// What the sender's map holds at a voxel when the update is built.
enum class SharedClass : std::uint8_t { kUnknown, kFree, kOccupied };

// The voxels of `dirty` (global indices, any order, repeats allowed) inside
// `box`, sorted by local index without repeats, split by what `classify`
// (local index -> SharedClass) says now; unknown ones are dropped.
template <class Classify>
DecodedUpdate collect(std::span<const Eigen::Vector3i> dirty, const VoxelBox& box,
                      Classify&& classify);

struct Built {
  // Everything but the identity and pose fields (uav_id, seq, tick, stamp,
  // camera pose), which the caller fills.
  MapUpdate update;
  // Voxels that did not fit the byte budget (global indices), for the next
  // update.
  std::vector<Eigen::Vector3i> deferred;
};

// Encodes `voxels` (local indices of `box`) within `max_bytes`: the occupied
// voxels first (what a peer must not fly into), the free ones with what is
// left.
Built build(const DecodedUpdate& voxels, const VoxelBox& box, double resolution_m,
            std::size_t max_bytes);

// --- implementation ---------------------------------------------------------

void sort_unique(std::vector<std::uint32_t>& v);

template <class Classify>
DecodedUpdate collect(std::span<const Eigen::Vector3i> dirty, const VoxelBox& box,
                      Classify&& classify) {
  std::vector<std::uint32_t> local;
  local.reserve(dirty.size());
  for (const Eigen::Vector3i& g : dirty) {
    if (box.contains(g)) local.push_back(box.local_index(g));
  }
  sort_unique(local);
  DecodedUpdate out;
  for (const std::uint32_t index : local) {
    switch (classify(index)) {
      case SharedClass::kOccupied:
        out.occupied.push_back(index);
        break;
      case SharedClass::kFree:
        out.free.push_back(index);
        break;
      case SharedClass::kUnknown:
        break;
    }
  }
  return out;
}

}  // namespace swarm::mapshare
