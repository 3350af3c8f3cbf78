// Peers' voxels outside the window: held within the radius and the cap,
// fused when the window reaches them (and forgotten when it moves away),
// and the occupied log / provenance that records when each voxel turned
// occupied by which source.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "swarm/perception/local_map.hpp"
#include "swarm/perception/map_provenance.hpp"
#include "swarm/perception/map_share.hpp"
#include "swarm/perception/peer_hold.hpp"

namespace swarm::perception {
namespace {

constexpr double kResolution = 0.1;  // LocalMapParams default

// An update of `voxels` (global, occupied) in a box around them.
mapshare::DecodedUpdate occupied_in(const mapshare::VoxelBox& box,
                                    const std::vector<Eigen::Vector3i>& voxels) {
  mapshare::DecodedUpdate d;
  for (const Eigen::Vector3i& g : voxels) d.occupied.push_back(box.local_index(g));
  std::sort(d.occupied.begin(), d.occupied.end());
  return d;
}

TEST(PeerHold, KeyRoundTripsAndRefusesOutOfRange) {
  for (const Eigen::Vector3i& g : {Eigen::Vector3i(0, 0, 0), Eigen::Vector3i(-1, 2, -3),
                                   Eigen::Vector3i((1 << 20) - 1, -(1 << 20), 12345)}) {
    const auto key = PeerHold::key_of(g);
    ASSERT_TRUE(key.has_value());
    EXPECT_EQ(PeerHold::voxel_of(*key), g);
  }
  EXPECT_FALSE(PeerHold::key_of(Eigen::Vector3i(1 << 20, 0, 0)).has_value());
  EXPECT_FALSE(PeerHold::key_of(Eigen::Vector3i(0, -(1 << 20) - 1, 0)).has_value());
}

TEST(PeerHold, WithoutHoldAVoxelBeyondTheWindowIsDropped) {
  LocalMap map(LocalMapParams{});
  const mapshare::VoxelBox box{Eigen::Vector3i(60, 0, 0), Eigen::Vector3i(10, 10, 10)};
  const FuseStats s = map.fuse(occupied_in(box, {{65, 5, 5}}), box, kResolution);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.in_window, 0u);
  EXPECT_EQ(s.held, 0u);
  map.recenter(Eigen::Vector3d(6.5, 0.5, 0.5));
  EXPECT_EQ(map.voxel_class(Eigen::Vector3d(6.55, 0.55, 0.55)), VoxelClass::kUnknown);
}

TEST(PeerHold, HeldVoxelIsFusedWhenTheWindowReachesIt) {
  LocalMap map(LocalMapParams{});  // 10 x 10 x 4 m around the origin
  map.set_peer_hold({15.0, 1000});
  map.set_occupied_log(true);
  const Eigen::Vector3i g(65, 5, 5);  // 6.5 m ahead: outside the window
  const Eigen::Vector3d p = (g.cast<double>() + Eigen::Vector3d::Constant(0.5)) * kResolution;
  ASSERT_FALSE(map.window().contains(g));
  const mapshare::VoxelBox box{Eigen::Vector3i(60, 0, 0), Eigen::Vector3i(10, 10, 10)};
  const FuseStats s = map.fuse(occupied_in(box, {g}), box, kResolution);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.held, 1u);
  EXPECT_EQ(map.peer_hold().size(), 1u);
  EXPECT_TRUE(map.occupied_log().empty());

  map.recenter(Eigen::Vector3d(4.0, 0.0, 0.0));
  ASSERT_TRUE(map.window().contains(g));
  EXPECT_EQ(map.voxel_class(p), VoxelClass::kOccupied);
  EXPECT_EQ(map.peer_hold().size(), 0u);
  ASSERT_EQ(map.occupied_log().size(), 1u);
  EXPECT_EQ(map.occupied_log()[0].voxel, g);
  EXPECT_TRUE(map.occupied_log()[0].from_peer);
  // It is a peer's voxel: the own camera's first observation will start
  // from unknown, and it is never passed on.
  const std::size_t index = map.window().index(g);
  EXPECT_TRUE(map.occupancy().from_peer(index));
  EXPECT_FALSE(map.occupancy().own_observed(index));
  map.update_esdf();
  EXPECT_LT(map.distance(p + Eigen::Vector3d(-0.5, 0.0, 0.0)), 0.6);
}

TEST(PeerHold, RadiusAndCapBoundTheStore) {
  LocalMap map(LocalMapParams{});
  map.set_peer_hold({8.0, 2});
  const mapshare::VoxelBox box{Eigen::Vector3i(60, -50, 0), Eigen::Vector3i(100, 100, 10)};
  // 6.5 m, 7.0 m and 7.5 m ahead are within 8 m; 9 m is not.
  const std::vector<Eigen::Vector3i> voxels = {{65, 0, 5}, {70, 0, 5}, {75, 0, 5}, {90, 0, 5}};
  const FuseStats s = map.fuse(occupied_in(box, voxels), box, kResolution);
  EXPECT_EQ(s.held, 2u);  // the cap: the first two in the update's order
  EXPECT_EQ(map.peer_hold().size(), 2u);
  EXPECT_EQ(map.peer_hold().refused(), 1u);
  // Moving 10 m away forgets them (farther than the radius from the centre).
  map.recenter(Eigen::Vector3d(-10.0, 0.0, 0.0));
  EXPECT_EQ(map.peer_hold().size(), 0u);
  map.recenter(Eigen::Vector3d(6.0, 0.0, 0.0));
  EXPECT_EQ(map.voxel_class(Eigen::Vector3d(6.55, 0.05, 0.55)), VoxelClass::kUnknown);
}

TEST(PeerHold, NewerClassReplacesTheHeldOne) {
  LocalMap map(LocalMapParams{});
  map.set_peer_hold({15.0, 10});
  const Eigen::Vector3i g(65, 5, 5);
  const mapshare::VoxelBox box{Eigen::Vector3i(60, 0, 0), Eigen::Vector3i(10, 10, 10)};
  map.fuse(occupied_in(box, {g}), box, kResolution);
  mapshare::DecodedUpdate free_now;
  free_now.free.push_back(box.local_index(g));
  map.fuse(free_now, box, kResolution);
  EXPECT_EQ(map.peer_hold().size(), 1u);
  map.recenter(Eigen::Vector3d(4.0, 0.0, 0.0));
  EXPECT_EQ(map.voxel_class(Eigen::Vector3d(6.55, 0.55, 0.55)), VoxelClass::kFree);
}

TEST(MapProvenance, FirstTimePerSourceAndSortedCsv) {
  MapProvenance prov;
  const Eigen::Vector3i a(1, 2, 3), b(-4, 0, 7);
  const std::vector<OccupiedEvent> t1 = {{a, true}};
  const std::vector<OccupiedEvent> t2 = {{a, true}, {a, false}, {b, false}};
  const std::vector<OccupiedEvent> t3 = {{b, true}, {a, false}};
  prov.note(t1, 1.0);
  prov.note(t2, 2.0);
  prov.note(t3, 3.0);
  ASSERT_EQ(prov.size(), 2u);
  EXPECT_DOUBLE_EQ(prov.first(a)->peer_s, 1.0);
  EXPECT_DOUBLE_EQ(prov.first(a)->own_s, 2.0);
  EXPECT_DOUBLE_EQ(prov.first(b)->own_s, 2.0);
  EXPECT_DOUBLE_EQ(prov.first(b)->peer_s, 3.0);
  EXPECT_FALSE(prov.first(Eigen::Vector3i(0, 0, 0)).has_value());
  MapProvenance only_own;
  const std::vector<OccupiedEvent> own = {{a, false}};
  only_own.note(own, 5.0);
  std::ostringstream csv;
  only_own.write_csv(csv, 0.1);
  EXPECT_EQ(csv.str(), "x,y,z,first_peer_s,first_own_s\n0.15,0.25,0.35,,5\n");
  std::ostringstream both;
  prov.write_csv(both, 0.1);
  // Sorted by key: x first, so b (x = -4) before a.
  EXPECT_EQ(both.str(),
            "x,y,z,first_peer_s,first_own_s\n-0.35,0.05,0.75,3,2\n0.15,0.25,0.35,1,2\n");
}

}  // namespace
}  // namespace swarm::perception
