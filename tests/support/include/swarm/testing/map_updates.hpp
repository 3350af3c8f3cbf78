// A swarm/map_update built from voxel lists, for the tests of the map's
// consumers (the ground station's live map, the console's explored layer).
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "swarm/mapshare/map_update.hpp"

namespace swarm::testing {

// One update of `uav` over `box` holding the `occupied` and `free` voxels
// (global indices of the agents' grid of `voxel_m`), encoded as an agent
// encodes it. The lists must fit one update (nothing deferred).
inline mapshare::MapUpdate encode_update(std::uint16_t uav, std::uint32_t seq, double stamp,
                                         const mapshare::VoxelBox& box, double voxel_m,
                                         const std::vector<Eigen::Vector3i>& occupied,
                                         const std::vector<Eigen::Vector3i>& free) {
  mapshare::DecodedUpdate d;
  for (const Eigen::Vector3i& g : occupied) d.occupied.push_back(box.local_index(g));
  for (const Eigen::Vector3i& g : free) d.free.push_back(box.local_index(g));
  mapshare::sort_unique(d.occupied);
  mapshare::sort_unique(d.free);
  mapshare::Built b = mapshare::build(d, box, voxel_m, mapshare::kMaxUpdateBytes);
  EXPECT_TRUE(b.deferred.empty()) << "the test's voxels do not fit one update";
  b.update.uav_id = uav;
  b.update.seq = seq;
  b.update.stamp_s = stamp;
  return b.update;
}

}  // namespace swarm::testing
