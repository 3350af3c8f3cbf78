#include "swarm/groundstation/live_explored_map.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>
#include <unordered_set>
#include <utility>
#include <vector>

#include "swarm/exploredmap/merge.hpp"

namespace swarm::groundstation {
namespace {

// OctoMap's key of leaf index 0 (coordinate 0 lies in that leaf) and the
// key range of its 16-level trees.
constexpr std::int64_t kKeyOffset = 32768;
constexpr std::int64_t kMaxKey = 65535;
// Relative tolerance on voxel edges: absorbs the float round trip of a
// configured value, never a different grid.
constexpr double kResolutionTolerance = 1e-6;

std::int64_t floor_div(std::int64_t a, std::int64_t n) {
  return a >= 0 ? a / n : -((-a + n - 1) / n);
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool finite(const mapshare::MapUpdate& u) {
  return std::isfinite(u.stamp_s) && u.camera_position.allFinite() &&
         u.camera_orientation.coeffs().allFinite() && std::isfinite(u.resolution_m);
}

}  // namespace

void LiveMapParams::load(const ConfigNode& node) {
  node.read("max_leaves", max_leaves, Bounds<int>{1, 100'000'000});
  node.read("max_abs_coordinate_m", max_abs_coordinate_m, Bounds<double>{1.0, 1.0e5});
  node.reject_unknown_keys();
}

const char* to_string(MapReject kind) {
  switch (kind) {
    case MapReject::kUnknownUav:
      return "unknown uav";
    case MapReject::kNotFinite:
      return "not finite";
    case MapReject::kResolution:
      return "resolution";
    case MapReject::kOutOfBounds:
      return "out of bounds";
    case MapReject::kMalformed:
      return "malformed";
    case MapReject::kStale:
      return "stale";
    case MapReject::kDuplicate:
      return "duplicate";
    case MapReject::kCapacity:
      return "capacity";
  }
  return "unknown";
}

std::uint64_t LiveMapStats::rejected_total() const {
  std::uint64_t n = 0;
  for (const std::uint64_t r : rejected) n += r;
  return n;
}

LiveExploredMap::LiveExploredMap(std::set<std::uint16_t> uav_ids,
                                 const exploredmap::ExploredMapParams& map,
                                 const LiveMapParams& params)
    : uav_ids_(std::move(uav_ids)), map_params_(map), params_(params) {
  map_params_.validate();
  if (params_.max_leaves < 1) {
    throw ConfigError("live map: max_leaves must be at least 1, got " +
                      std::to_string(params_.max_leaves));
  }
  if (!(std::isfinite(params_.max_abs_coordinate_m) && params_.max_abs_coordinate_m > 0.0)) {
    throw ConfigError("live map: max_abs_coordinate_m must be a finite number > 0, got " +
                      num(params_.max_abs_coordinate_m));
  }
}

FuseResult LiveExploredMap::refuse(MapReject kind, std::string reason,
                                   const mapshare::MapUpdate& update) {
  ++stats_.rejected[static_cast<std::size_t>(kind)];
  stats_.bytes_rejected += mapshare::kFixedSampleBytes + update.encoded_bytes();
  return FuseResult{kind, "map update " + std::to_string(update.seq) + " of UAV " +
                              std::to_string(update.uav_id) + ": " + std::move(reason)};
}

FuseResult LiveExploredMap::fuse(const mapshare::MapUpdate& u) {
  if (!uav_ids_.count(u.uav_id)) {
    return refuse(MapReject::kUnknownUav, "not a UAV of this mission", u);
  }
  if (!finite(u)) return refuse(MapReject::kNotFinite, "stamp, pose or resolution not finite", u);
  const double leaf = map_params_.resolution_m;
  const long edge = u.resolution_m > 0.0 ? std::lround(leaf / u.resolution_m) : 0;
  if (edge < 1 || edge > kMaxVoxelsPerLeafEdge ||
      std::abs(static_cast<double>(edge) * u.resolution_m - leaf) > kResolutionTolerance * leaf) {
    return refuse(MapReject::kResolution,
                  "voxel edge " + num(u.resolution_m) + " m is not the leaf edge " + num(leaf) +
                      " m over 1.." + std::to_string(kMaxVoxelsPerLeafEdge),
                  u);
  }
  const auto n = static_cast<std::int64_t>(edge);
  auto found = shares_.find(u.uav_id);
  if (found != shares_.end() && found->second.voxels_per_edge != 0 &&
      std::abs(found->second.resolution_m - u.resolution_m) >
          kResolutionTolerance * u.resolution_m) {
    return refuse(MapReject::kResolution,
                  "voxel edge " + num(u.resolution_m) + " m, earlier updates " +
                      num(found->second.resolution_m) + " m",
                  u);
  }
  // The box: voxels origin .. origin + size - 1, each [g, g + 1) * resolution.
  const mapshare::VoxelBox& box = u.box;
  for (int a = 0; a < 3; ++a) {
    const std::int64_t lo = box.origin[a];
    const std::int64_t hi = lo + box.size[a];  // one past the last voxel
    const bool inside =
        box.size[a] >= 1 &&
        std::abs(static_cast<double>(lo) * u.resolution_m) <= params_.max_abs_coordinate_m &&
        std::abs(static_cast<double>(hi) * u.resolution_m) <= params_.max_abs_coordinate_m &&
        floor_div(lo, n) + kKeyOffset >= 0 && floor_div(hi - 1, n) + kKeyOffset <= kMaxKey;
    if (!inside) {
      return refuse(MapReject::kOutOfBounds,
                    "box axis " + std::to_string(a) + " voxels " + std::to_string(lo) + ".." +
                        std::to_string(hi - 1) + " at " + num(u.resolution_m) + " m lie beyond +-" +
                        num(params_.max_abs_coordinate_m) + " m or the map's key range",
                    u);
    }
  }
  if (found != shares_.end() && found->second.last_seq) {
    const Share& s = found->second;
    if (u.stamp_s < s.last_stamp_s) {
      return refuse(
          MapReject::kStale,
          "stamp " + num(u.stamp_s) + " s is older than the fused " + num(s.last_stamp_s) + " s",
          u);
    }
    if (u.stamp_s == s.last_stamp_s && u.seq <= *s.last_seq) {
      return refuse(MapReject::kDuplicate,
                    "seq " + std::to_string(u.seq) + " at stamp " + num(u.stamp_s) +
                        " s, already fused up to seq " + std::to_string(*s.last_seq),
                    u);
    }
  }
  mapshare::DecodedUpdate voxels;
  if (auto error = mapshare::decode(u, voxels)) return refuse(MapReject::kMalformed, *error, u);

  // Leaf key and bit of every voxel; the update is refused as a whole when
  // its new leaves do not fit.
  struct Target {
    octomap::OcTreeKey key;
    std::uint64_t bit;
    bool occupied;
  };
  std::vector<Target> targets;
  targets.reserve(voxels.occupied.size() + voxels.free.size());
  auto locate = [&](const std::vector<std::uint32_t>& list, bool occupied) {
    for (const std::uint32_t local : list) {
      const Eigen::Vector3i g = box.global(local);
      octomap::OcTreeKey key;
      int bit = 0;
      for (int a = 0; a < 3; ++a) {
        const std::int64_t leaf_index = floor_div(g[a], n);
        key[a] = static_cast<octomap::key_type>(leaf_index + kKeyOffset);
        bit = bit * static_cast<int>(n) + static_cast<int>(g[a] - leaf_index * n);
      }
      targets.push_back({key, std::uint64_t{1} << bit, occupied});
    }
  };
  locate(voxels.occupied, true);
  locate(voxels.free, false);
  Share* share = found != shares_.end() ? &found->second : nullptr;
  std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash> added;
  for (const Target& t : targets) {
    if (share == nullptr || !share->leaves.count(t.key)) added.insert(t.key);
  }
  if (leaf_count_ + added.size() > static_cast<std::size_t>(params_.max_leaves)) {
    return refuse(MapReject::kCapacity,
                  std::to_string(added.size()) + " new leaves over the " +
                      std::to_string(leaf_count_) + " held exceed max_leaves " +
                      std::to_string(params_.max_leaves),
                  u);
  }
  if (share == nullptr) share = &shares_[u.uav_id];
  share->resolution_m = u.resolution_m;
  share->voxels_per_edge = static_cast<int>(n);
  share->last_seq = u.seq;
  share->last_stamp_s = u.stamp_s;
  for (const Target& t : targets) {
    Cells& c = share->leaves[t.key];
    // The newest class of a voxel replaces the one before.
    if (t.occupied) {
      c.occupied |= t.bit;
      c.free &= ~t.bit;
    } else {
      c.free |= t.bit;
      c.occupied &= ~t.bit;
    }
  }
  leaf_count_ += added.size();
  ++stats_.updates_fused;
  stats_.voxels_fused += targets.size();
  stats_.bytes_fused += mapshare::kFixedSampleBytes + u.encoded_bytes();
  return FuseResult{};
}

std::unique_ptr<octomap::OcTree> LiveExploredMap::share(std::uint16_t uav_id) const {
  // The OctoMap sensor model's defaults, not the configured one: these are
  // the values read_explored_map gives the leaves of an explored-<id>.bt
  // (OctoMap reads a binary tree at its tree's clamping thresholds).
  auto tree = std::make_unique<octomap::OcTree>(map_params_.resolution_m);
  auto it = shares_.find(uav_id);
  if (it == shares_.end()) return tree;
  const float occupied = tree->getClampingThresMaxLog();
  const float free = tree->getClampingThresMinLog();
  constexpr bool kLazyEval = true;  // inner nodes once at the end
  for (const auto& [key, cells] : it->second.leaves) {
    if (cells.occupied != 0) {
      tree->setNodeValue(key, occupied, kLazyEval);
    } else if (cells.free != 0) {
      tree->setNodeValue(key, free, kLazyEval);
    }
  }
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

std::unique_ptr<octomap::OcTree> LiveExploredMap::merged() const {
  std::vector<std::unique_ptr<octomap::OcTree>> trees;
  std::vector<const octomap::OcTree*> views;
  for (const auto& [id, s] : shares_) {
    trees.push_back(share(id));
    views.push_back(trees.back().get());
  }
  return exploredmap::merge_explored_maps(views, map_params_);
}

std::vector<Eigen::Vector3i> LiveExploredMap::occupied_leaves() const {
  std::vector<Eigen::Vector3i> out;
  for (const auto& [id, s] : shares_) {
    for (const auto& [key, cells] : s.leaves) {
      if (cells.occupied == 0) continue;
      out.emplace_back(static_cast<int>(key[0]) - static_cast<int>(kKeyOffset),
                       static_cast<int>(key[1]) - static_cast<int>(kKeyOffset),
                       static_cast<int>(key[2]) - static_cast<int>(kKeyOffset));
    }
  }
  const auto less = [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
  };
  std::sort(out.begin(), out.end(), less);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool LiveExploredMap::write_binary(const std::string& path, std::string* error) const {
  return exploredmap::write_explored_map(*merged(), path, error);
}

std::string LiveExploredMap::summary() const {
  std::ostringstream s;
  s << stats_.updates_fused << " updates fused (" << stats_.voxels_fused << " voxels, "
    << stats_.bytes_fused << " B), " << stats_.rejected_total() << " rejected (";
  bool first = true;
  for (std::size_t k = 0; k < kMapRejectKinds; ++k) {
    if (stats_.rejected[k] == 0) continue;
    s << (first ? "" : ", ") << to_string(static_cast<MapReject>(k)) << " " << stats_.rejected[k];
    first = false;
  }
  s << (first ? "none" : "") << "; " << stats_.bytes_rejected << " B), " << shares_.size()
    << " UAVs, " << leaf_count_ << " leaves held";
  return s.str();
}

}  // namespace swarm::groundstation
