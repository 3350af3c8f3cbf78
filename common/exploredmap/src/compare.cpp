#include "swarm/exploredmap/compare.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace swarm::exploredmap {
namespace {

using Leaves = std::unordered_map<octomap::OcTreeKey, bool, octomap::OcTreeKey::KeyHash>;

// Every finest leaf of `tree` with its class (true: occupied).
Leaves finest_leaves(const octomap::OcTree& tree) {
  Leaves out;
  const double res = tree.getResolution();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const bool occupied = tree.isNodeOccupied(*it);
    const int n = std::max(1, static_cast<int>(std::lround(it.getSize() / res)));
    const octomap::point3d c = it.getCoordinate();
    const double first = -0.5 * it.getSize() + 0.5 * res;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        for (int k = 0; k < n; ++k) {
          out[tree.coordToKey(c.x() + first + i * res, c.y() + first + j * res,
                              c.z() + first + k * res)] = occupied;
        }
      }
    }
  }
  return out;
}

bool occupied_near(const Leaves& leaves, const octomap::OcTreeKey& key, int r) {
  for (int dx = -r; dx <= r; ++dx) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dz = -r; dz <= r; ++dz) {
        const octomap::OcTreeKey k(static_cast<octomap::key_type>(key[0] + dx),
                                   static_cast<octomap::key_type>(key[1] + dy),
                                   static_cast<octomap::key_type>(key[2] + dz));
        auto it = leaves.find(k);
        if (it != leaves.end() && it->second) return true;
      }
    }
  }
  return false;
}

}  // namespace

MapComparison compare_explored_maps(const octomap::OcTree& a, const octomap::OcTree& b,
                                    const CompareOptions& options) {
  const int near_leaves = options.near_leaves;
  if (std::abs(a.getResolution() - b.getResolution()) > 1e-9 * a.getResolution()) {
    throw std::invalid_argument(
        "explored maps of different leaf sizes: " + std::to_string(a.getResolution()) + " m and " +
        std::to_string(b.getResolution()) + " m");
  }
  if (near_leaves < 0) throw std::invalid_argument("near_leaves must be >= 0");
  MapComparison c;
  c.resolution_m = a.getResolution();
  c.near_leaves = near_leaves;
  const Leaves la = finest_leaves(a);
  const Leaves lb = finest_leaves(b);
  auto counted = [&](const octomap::OcTreeKey& key) {
    return a.keyToCoord(key).z() > options.min_z_m;
  };
  for (const auto& [key, occ] : la) {
    if (!counted(key)) continue;
    auto it = lb.find(key);
    if (it == lb.end()) {
      ++(occ ? c.occupied_a_unknown_b : c.free_a_unknown_b);
    } else if (occ) {
      ++(it->second ? c.occupied_both : c.occupied_a_free_b);
    } else {
      ++(it->second ? c.free_a_occupied_b : c.free_both);
    }
    if (occ && occupied_near(lb, key, near_leaves)) ++c.occupied_a_near_b;
  }
  for (const auto& [key, occ] : lb) {
    if (!counted(key)) continue;
    if (!la.count(key)) ++(occ ? c.unknown_a_occupied_b : c.unknown_a_free_b);
    if (occ && occupied_near(la, key, near_leaves)) ++c.occupied_b_near_a;
  }
  return c;
}

}  // namespace swarm::exploredmap
