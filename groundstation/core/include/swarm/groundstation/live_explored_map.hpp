// The ground station's live explored map: the swarm's swarm/map_update
// samples (what each agent's own camera turned occupied or free in its local
// map) fused into one OctoMap of the area while the mission flies, written
// as explored-merged.bt (docs/architecture.md, "Collective perception").
//
// Per UAV the map keeps the newest class each sender gave each of its voxels
// (a sender voxel lies inside exactly one leaf: the leaf edge is an integer
// multiple, at most kMaxVoxelsPerLeafEdge, of the sender's voxel edge). A
// leaf of that UAV's share is occupied when any of its voxels is, free when
// none is and some is free, unknown otherwise: an obstacle part of a leaf
// makes the leaf an obstacle, as in the agents' explored maps, whose
// discretised insertion lets a hit win over the misses of the same scan.
// The written map is merge_explored_maps (merge.hpp) of the UAVs' shares as
// maximum-likelihood trees in ascending id order: what `groundstation
// merge-maps` makes of explored-<id>.bt files holding the same leaves.
//
// Every sample is checked here too (the DDS layer's validate_sample checks
// fields, not what the voxels mean for this map): a refused update changes
// nothing and is counted by kind.
#pragma once

#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "swarm/common/config.hpp"
#include "swarm/exploredmap/explored_map.hpp"
#include "swarm/mapshare/map_update.hpp"

namespace swarm::groundstation {

// Most sender voxels along a leaf edge: a leaf's voxels are one 64-bit mask
// per class (4 x 4 x 4 = 64).
inline constexpr int kMaxVoxelsPerLeafEdge = 4;

struct LiveMapParams {
  // Leaves (over all UAVs' shares) the map holds at most; an update that
  // would add more is refused. About 60 bytes each with the hash table: the
  // default is 120 MB, 0.2 km^2 of ten 0.4 m layers per UAV for five UAVs.
  int max_leaves = 2'000'000;
  // m: |x|, |y|, |z| of every voxel of an update (the DDS layer's position
  // bound, dds::SampleLimits::max_abs_position_m).
  double max_abs_coordinate_m = 1.0e4;

  void load(const ConfigNode& node);
};

// Why an update was refused.
enum class MapReject : std::uint8_t {
  kUnknownUav,   // uav_id is not a UAV of the mission
  kNotFinite,    // stamp, camera pose or resolution not finite
  kResolution,   // voxel edge not leaf/n (n in 1..4), or not this UAV's earlier one
  kOutOfBounds,  // box beyond max_abs_coordinate_m or the OctoMap key range
  kMalformed,    // run streams that do not decode (mapshare::decode)
  kStale,        // stamp older than an update of this UAV already fused
  kDuplicate,    // seq not newer than a fused update with the same stamp
  kCapacity,     // the map would exceed max_leaves
};
inline constexpr std::size_t kMapRejectKinds = 8;
const char* to_string(MapReject kind);  // "unknown uav", ...

struct FuseResult {
  std::optional<MapReject> rejected;  // nullopt: fused
  std::string reason;                 // with the offending values, when rejected
};

struct LiveMapStats {
  std::uint64_t updates_fused = 0;
  std::uint64_t voxels_fused = 0;  // occupied + free voxels of the fused updates
  std::uint64_t bytes_fused = 0;   // CDR size of the fused samples (kFixedSampleBytes + streams)
  std::array<std::uint64_t, kMapRejectKinds> rejected{};  // indexed by MapReject
  std::uint64_t bytes_rejected = 0;
  std::uint64_t rejected_total() const;
};

class LiveExploredMap {
 public:
  // `uav_ids`: the UAVs whose updates are taken; `map`: leaf size and sensor
  // model of the written map (the agents' agent.explored_map). Throws
  // ConfigError on invalid parameters.
  LiveExploredMap(std::set<std::uint16_t> uav_ids, const exploredmap::ExploredMapParams& map,
                  const LiveMapParams& params);

  // Checks and fuses one update; never throws on its content.
  FuseResult fuse(const mapshare::MapUpdate& update);

  // The merged map (a new tree; its leaves hold maximum-likelihood values).
  std::unique_ptr<octomap::OcTree> merged() const;
  // One UAV's share as a maximum-likelihood tree (an empty tree when none).
  std::unique_ptr<octomap::OcTree> share(std::uint16_t uav_id) const;
  // The leaves occupied in merged() (occupied in some UAV's share), as leaf
  // indices: leaf (i, j, k) covers [i, i + 1) x [j, j + 1) x [k, k + 1)
  // times the leaf edge. Sorted, without repeats. Walks the shares only, so
  // an observer can ask for it often without building the merged tree.
  std::vector<Eigen::Vector3i> occupied_leaves() const;
  // Writes merged() as an OctoMap .bt file; false and the reason on failure.
  bool write_binary(const std::string& path, std::string* error = nullptr) const;

  const LiveMapStats& stats() const { return stats_; }
  std::size_t leaf_count() const { return leaf_count_; }
  // One line: updates and voxels fused, bytes, rejections by kind, leaves.
  std::string summary() const;

 private:
  struct Cells {
    std::uint64_t occupied = 0;  // bit per sender voxel of the leaf
    std::uint64_t free = 0;
  };
  struct Share {
    double resolution_m = 0.0;
    int voxels_per_edge = 0;
    std::optional<std::uint32_t> last_seq;
    double last_stamp_s = 0.0;
    std::unordered_map<octomap::OcTreeKey, Cells, octomap::OcTreeKey::KeyHash> leaves;
  };

  FuseResult refuse(MapReject kind, std::string reason, const mapshare::MapUpdate& update);
  std::set<std::uint16_t> uav_ids_;
  exploredmap::ExploredMapParams map_params_;
  LiveMapParams params_;
  std::map<std::uint16_t, Share> shares_;  // ascending ids: the merge order
  std::size_t leaf_count_ = 0;
  LiveMapStats stats_;
};

}  // namespace swarm::groundstation
