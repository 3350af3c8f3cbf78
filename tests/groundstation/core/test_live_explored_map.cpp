// The ground station's live explored map: fusing the swarm's map updates
// gives what `groundstation merge-maps` makes of per-UAV .bt files holding
// the same content (built here independently, with OctoMap's own key
// function), and hostile updates are refused by kind, counted and leave the
// map unchanged.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <tuple>

#include "swarm/exploredmap/compare.hpp"
#include "swarm/exploredmap/merge.hpp"
#include "swarm/groundstation/live_explored_map.hpp"
#include "swarm/mapshare/map_update.hpp"
#include "swarm/mapshare/share_params.hpp"
#include "swarm/testing/map_updates.hpp"

namespace swarm::groundstation {
namespace {

using mapshare::SharedClass;
using Voxel = std::tuple<int, int, int>;

constexpr double kVoxel_m = 0.1;  // the agents' local map (config/perception/local_map.yaml)

exploredmap::ExploredMapParams map_params() { return exploredmap::ExploredMapParams{}; }

// A box around negative and positive coordinates, so that leaves on both
// sides of 0 are hit.
mapshare::VoxelBox test_box() {
  return {Eigen::Vector3i(-23, -9, -6), Eigen::Vector3i(40, 30, 16)};
}

// One update over `box` with `classes` (global voxel -> class).
mapshare::MapUpdate make_update(std::uint16_t uav, std::uint32_t seq, double stamp,
                                const mapshare::VoxelBox& box,
                                const std::map<Voxel, SharedClass>& classes) {
  std::vector<Eigen::Vector3i> occupied, free;
  for (const auto& [v, c] : classes) {
    const Eigen::Vector3i g(std::get<0>(v), std::get<1>(v), std::get<2>(v));
    (c == SharedClass::kOccupied ? occupied : free).push_back(g);
  }
  return testing::encode_update(uav, seq, stamp, box, kVoxel_m, occupied, free);
}

// Seeded class changes of voxels of `box`: several updates per UAV, later
// ones re-classing some voxels of earlier ones.
std::vector<std::map<Voxel, SharedClass>> random_updates(std::uint64_t seed,
                                                         const mapshare::VoxelBox& box, int updates,
                                                         int voxels_each) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> x(box.origin.x(), box.origin.x() + box.size.x() - 1);
  std::uniform_int_distribution<int> y(box.origin.y(), box.origin.y() + box.size.y() - 1);
  std::uniform_int_distribution<int> z(box.origin.z(), box.origin.z() + box.size.z() - 1);
  std::bernoulli_distribution occupied(0.2);
  std::vector<std::map<Voxel, SharedClass>> out(updates);
  for (auto& u : out) {
    for (int k = 0; k < voxels_each; ++k) {
      u[{x(rng), y(rng), z(rng)}] = occupied(rng) ? SharedClass::kOccupied : SharedClass::kFree;
    }
  }
  return out;
}

// The reference: each UAV's final class per voxel (the newest update wins),
// a leaf occupied when any voxel in it is, else free; leaves found with
// OctoMap's coordToKey of the voxel centre; written as explored-<id>.bt.
void write_reference_bt(const std::vector<std::map<Voxel, SharedClass>>& updates,
                        const std::string& path) {
  std::map<Voxel, SharedClass> final_class;
  for (const auto& u : updates) {
    for (const auto& [v, c] : u) final_class[v] = c;
  }
  octomap::OcTree tree(map_params().resolution_m);
  std::map<std::tuple<int, int, int>, bool> leaf_occupied;
  for (const auto& [v, c] : final_class) {
    const octomap::OcTreeKey k =
        tree.coordToKey((std::get<0>(v) + 0.5) * kVoxel_m, (std::get<1>(v) + 0.5) * kVoxel_m,
                        (std::get<2>(v) + 0.5) * kVoxel_m);
    bool& occ = leaf_occupied[{k[0], k[1], k[2]}];
    occ = occ || c == SharedClass::kOccupied;
  }
  for (const auto& [k, occ] : leaf_occupied) {
    tree.updateNode(octomap::OcTreeKey(std::get<0>(k), std::get<1>(k), std::get<2>(k)),
                    occ ? tree.getClampingThresMaxLog() : tree.getClampingThresMinLog());
  }
  tree.toMaxLikelihood();
  tree.prune();
  ASSERT_TRUE(tree.writeBinary(path));
}

// Calls `visit(centre)` for every finest leaf (edge `res` of `tree`) that
// the leaf at `it` stands for: a pruned leaf stands for n^3 of them.
template <typename Visit>
void for_each_finest_leaf(const octomap::OcTree& tree, const octomap::OcTree::leaf_iterator& it,
                          Visit&& visit) {
  const double res = tree.getResolution();
  const int n = static_cast<int>(std::lround(it.getSize() / res));
  const octomap::point3d c = it.getCoordinate();
  const double first = -0.5 * it.getSize() + 0.5 * res;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        visit(octomap::point3d(c.x() + first + i * res, c.y() + first + j * res,
                               c.z() + first + k * res));
}

// Every finest leaf of either tree has the same class in the other (both
// at `res`; pruned leaves are expanded).
void expect_same_map(const octomap::OcTree& a, const octomap::OcTree& b) {
  ASSERT_DOUBLE_EQ(a.getResolution(), b.getResolution());
  std::size_t compared = 0;
  auto check = [&](const octomap::OcTree& from, const octomap::OcTree& other, const char* name) {
    for (auto it = from.begin_leafs(), end = from.end_leafs(); it != end; ++it) {
      for_each_finest_leaf(from, it, [&](const octomap::point3d& p) {
        const octomap::OcTreeNode* o = other.search(p);
        ++compared;
        ASSERT_NE(o, nullptr) << name << " leaf at " << p << " unknown in the other map";
        EXPECT_EQ(from.isNodeOccupied(*it), other.isNodeOccupied(o)) << name << " leaf at " << p;
      });
    }
  };
  check(a, b, "first");
  check(b, a, "second");
  EXPECT_GT(compared, 0u);
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("live_map_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(LiveExploredMap, FusingUpdatesEqualsTheMergeOfTheSameContent) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    LiveExploredMap live({1, 2, 3}, map_params(), LiveMapParams{});
    std::vector<std::string> files;
    for (std::uint16_t uav = 1; uav <= 3; ++uav) {
      // Overlapping boxes: UAVs disagree on some leaves.
      mapshare::VoxelBox box = test_box();
      box.origin.x() += 7 * (uav - 1);
      const auto updates = random_updates(seed * 10 + uav, box, 6, 1500);
      for (std::size_t k = 0; k < updates.size(); ++k) {
        const FuseResult r = live.fuse(
            make_update(uav, static_cast<std::uint32_t>(k + 1), 0.5 * k, box, updates[k]));
        ASSERT_FALSE(r.rejected) << r.reason;
      }
      files.push_back(temp_path("explored-" + std::to_string(uav) + ".bt"));
      write_reference_bt(updates, files.back());
    }
    EXPECT_EQ(live.stats().updates_fused, 18u);
    EXPECT_EQ(live.stats().rejected_total(), 0u);
    const std::string merged_path = temp_path("merged.bt");
    exploredmap::merge_explored_map_files(files, merged_path, map_params());
    const std::string live_path = temp_path("live.bt");
    std::string error;
    ASSERT_TRUE(live.write_binary(live_path, &error)) << error;
    const auto reference = exploredmap::read_explored_map(merged_path);
    const auto written = exploredmap::read_explored_map(live_path);
    expect_same_map(*written, *reference);
    // The in-memory tree is the written one.
    expect_same_map(*live.merged(), *reference);
    // occupied_leaves() lists exactly the reference's occupied leaves, as
    // leaf indices (OctoMap's key of the leaf centre, 2^15 at 0).
    std::vector<Eigen::Vector3i> expected;
    for (auto it = reference->begin_leafs(), end = reference->end_leafs(); it != end; ++it) {
      if (!reference->isNodeOccupied(*it)) continue;
      for_each_finest_leaf(*reference, it, [&](const octomap::point3d& p) {
        const octomap::OcTreeKey key = reference->coordToKey(p);
        expected.emplace_back(key[0] - 32768, key[1] - 32768, key[2] - 32768);
      });
    }
    std::sort(expected.begin(), expected.end(), [](const auto& a, const auto& b) {
      return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
    });
    EXPECT_GT(expected.size(), 100u);
    EXPECT_EQ(live.occupied_leaves(), expected);
    for (const std::string& f : files) std::filesystem::remove(f);
    std::filesystem::remove(merged_path);
    std::filesystem::remove(live_path);
  }
}

TEST(LiveExploredMap, TheNewestClassOfAVoxelWinsAndAnOccupiedVoxelMakesItsLeafOccupied) {
  LiveExploredMap live({1}, map_params(), LiveMapParams{});
  const mapshare::VoxelBox box = test_box();
  // Leaf [0, 0.4)^3 holds voxels 0..3 per axis; leaf [-0.4, 0) voxels -4..-1.
  ASSERT_FALSE(live.fuse(make_update(1, 1, 1.0, box,
                                     {{{0, 0, 0}, SharedClass::kOccupied},
                                      {{1, 0, 0}, SharedClass::kFree},
                                      {{-1, 0, 0}, SharedClass::kOccupied}}))
                   .rejected);
  auto tree = live.share(1);
  ASSERT_NE(tree->search(0.2, 0.2, 0.2), nullptr);
  EXPECT_TRUE(tree->isNodeOccupied(tree->search(0.2, 0.2, 0.2)));
  EXPECT_TRUE(tree->isNodeOccupied(tree->search(-0.2, 0.2, 0.2)));
  // The occupied voxels are seen free later: their leaves turn free.
  ASSERT_FALSE(
      live.fuse(make_update(1, 2, 1.5, box,
                            {{{0, 0, 0}, SharedClass::kFree}, {{-1, 0, 0}, SharedClass::kFree}}))
          .rejected);
  tree = live.share(1);
  EXPECT_FALSE(tree->isNodeOccupied(tree->search(0.2, 0.2, 0.2)));
  EXPECT_FALSE(tree->isNodeOccupied(tree->search(-0.2, 0.2, 0.2)));
  EXPECT_EQ(tree->search(0.6, 0.2, 0.2), nullptr);  // never sent: unknown
  EXPECT_EQ(live.leaf_count(), 2u);
}

TEST(LiveExploredMap, ARestartedAgentsUpdatesAreTaken) {
  LiveExploredMap live({1}, map_params(), LiveMapParams{});
  const mapshare::VoxelBox box = test_box();
  ASSERT_FALSE(live.fuse(make_update(1, 5, 10.0, box, {{{0, 0, 0}, SharedClass::kFree}})).rejected);
  // Its seq starts again at 1, its stamps go on.
  const FuseResult r = live.fuse(make_update(1, 1, 12.0, box, {{{8, 0, 0}, SharedClass::kFree}}));
  EXPECT_FALSE(r.rejected) << r.reason;
  // Same stamp, newer seq (no new depth frame between two updates): taken.
  EXPECT_FALSE(live.fuse(make_update(1, 2, 12.0, box, {})).rejected);
}

struct Hostile {
  const char* name;
  MapReject kind;
  std::function<void(mapshare::MapUpdate&)> spoil;
};

TEST(LiveExploredMap, HostileUpdatesAreRefusedByKindCountedAndChangeNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Hostile> cases = {
      {"unknown uav", MapReject::kUnknownUav, [](auto& u) { u.uav_id = 9; }},
      {"uav 0", MapReject::kUnknownUav, [](auto& u) { u.uav_id = 0; }},
      {"nan stamp", MapReject::kNotFinite, [=](auto& u) { u.stamp_s = nan; }},
      {"inf position", MapReject::kNotFinite, [=](auto& u) { u.camera_position.y() = inf; }},
      {"nan orientation", MapReject::kNotFinite, [=](auto& u) { u.camera_orientation.w() = nan; }},
      {"nan resolution", MapReject::kNotFinite, [=](auto& u) { u.resolution_m = nan; }},
      {"zero resolution", MapReject::kResolution, [](auto& u) { u.resolution_m = 0.0; }},
      {"negative resolution", MapReject::kResolution, [](auto& u) { u.resolution_m = -0.1; }},
      {"not a leaf fraction", MapReject::kResolution, [](auto& u) { u.resolution_m = 0.3; }},
      {"too fine", MapReject::kResolution, [](auto& u) { u.resolution_m = 0.05; }},
      {"coarser than a leaf", MapReject::kResolution, [](auto& u) { u.resolution_m = 0.8; }},
      {"resolution changed", MapReject::kResolution, [](auto& u) { u.resolution_m = 0.2; }},
      {"box beyond the area", MapReject::kOutOfBounds, [](auto& u) { u.box.origin.x() = 200'000; }},
      {"box end beyond the area", MapReject::kOutOfBounds,
       [](auto& u) { u.box.origin.z() = 100'000 - 3; }},
      {"box at int min", MapReject::kOutOfBounds,
       [](auto& u) { u.box.origin.y() = std::numeric_limits<int>::min(); }},
      {"box at int max", MapReject::kOutOfBounds,
       [](auto& u) { u.box.origin.y() = std::numeric_limits<int>::max(); }},
      {"empty box", MapReject::kOutOfBounds, [](auto& u) { u.box.size.z() = 0; }},
      {"negative box size", MapReject::kOutOfBounds, [](auto& u) { u.box.size.x() = -4; }},
      {"stale stamp", MapReject::kStale, [](auto& u) { u.stamp_s = 4.0; }},
      {"duplicate", MapReject::kDuplicate,
       [](auto& u) {
         u.seq = 3;
         u.stamp_s = 5.0;
       }},
      {"older seq, same stamp", MapReject::kDuplicate,
       [](auto& u) {
         u.seq = 2;
         u.stamp_s = 5.0;
       }},
      {"garbage stream", MapReject::kMalformed,
       [](auto& u) { u.occupied_runs.assign(7, std::uint8_t{0xff}); }},
      {"count disagrees", MapReject::kMalformed, [](auto& u) { u.free_voxels += 1; }},
      {"run beyond the box", MapReject::kMalformed,
       [](auto& u) {
         u.free_runs = {0x00, 0xff, 0xff, 0x7f};  // skip 0, a run of 2 M voxels
         u.free_voxels = 2'097'151;
       }},
      {"box above the decode limit", MapReject::kMalformed,
       [](auto& u) { u.box.size = Eigen::Vector3i(4096, 4096, 2); }},
  };
  const mapshare::VoxelBox box = test_box();
  for (const Hostile& h : cases) {
    SCOPED_TRACE(h.name);
    LiveExploredMap live({1, 2}, map_params(), LiveMapParams{});
    ASSERT_FALSE(
        live.fuse(make_update(1, 3, 5.0, box, {{{0, 0, 0}, SharedClass::kOccupied}})).rejected);
    const auto before = live.merged();
    const std::size_t leaves = live.leaf_count();
    mapshare::MapUpdate u = make_update(
        1, 4, 6.0, box, {{{4, 0, 0}, SharedClass::kOccupied}, {{8, 0, 0}, SharedClass::kFree}});
    h.spoil(u);
    const FuseResult r = live.fuse(u);
    ASSERT_TRUE(r.rejected);
    EXPECT_EQ(*r.rejected, h.kind) << r.reason;
    EXPECT_FALSE(r.reason.empty());
    EXPECT_EQ(live.stats().rejected[static_cast<std::size_t>(h.kind)], 1u);
    EXPECT_EQ(live.stats().rejected_total(), 1u);
    EXPECT_EQ(live.stats().updates_fused, 1u);
    EXPECT_EQ(live.leaf_count(), leaves);
    expect_same_map(*live.merged(), *before);
    EXPECT_NE(live.summary().find(to_string(h.kind) + std::string(" 1")), std::string::npos)
        << live.summary();
  }
}

TEST(LiveExploredMap, AnUpdateThatWouldExceedTheLeafBoundIsRefusedWhole) {
  LiveMapParams params;
  params.max_leaves = 3;
  LiveExploredMap live({1}, map_params(), params);
  const mapshare::VoxelBox box = test_box();
  // Voxels 0, 4 and 8 along x lie in three leaves.
  ASSERT_FALSE(live.fuse(make_update(1, 1, 1.0, box,
                                     {{{0, 0, 0}, SharedClass::kFree},
                                      {{4, 0, 0}, SharedClass::kFree},
                                      {{8, 0, 0}, SharedClass::kFree}}))
                   .rejected);
  const FuseResult r = live.fuse(make_update(
      1, 2, 2.0, box, {{{1, 0, 0}, SharedClass::kOccupied}, {{12, 0, 0}, SharedClass::kFree}}));
  ASSERT_TRUE(r.rejected);
  EXPECT_EQ(*r.rejected, MapReject::kCapacity) << r.reason;
  EXPECT_EQ(live.leaf_count(), 3u);
  // Nothing of it was applied: voxel 1's leaf is still free.
  const auto tree = live.share(1);
  EXPECT_FALSE(tree->isNodeOccupied(tree->search(0.2, 0.0, 0.0)));
  // Updates within the held leaves still fit.
  EXPECT_FALSE(
      live.fuse(make_update(1, 3, 3.0, box, {{{1, 0, 0}, SharedClass::kOccupied}})).rejected);
}

TEST(LiveExploredMap, RandomBytesNeverCrash) {
  LiveExploredMap live({1, 2, 3}, map_params(), LiveMapParams{});
  std::mt19937_64 rng(20261218);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> small(-64, 64);
  std::uniform_int_distribution<int> length(0, 64);
  for (int k = 0; k < 2000; ++k) {
    mapshare::MapUpdate u;
    u.uav_id = static_cast<std::uint16_t>(byte(rng) % 5);
    u.seq = static_cast<std::uint32_t>(k);
    u.stamp_s = 0.01 * k;
    u.resolution_m = (byte(rng) % 3 == 0) ? 0.1 : 0.1 * (byte(rng) % 9);
    u.box.origin = Eigen::Vector3i(small(rng), small(rng), small(rng));
    u.box.size = Eigen::Vector3i(small(rng), small(rng), small(rng));
    u.occupied_runs.resize(static_cast<std::size_t>(length(rng)));
    u.free_runs.resize(static_cast<std::size_t>(length(rng)));
    for (auto& b : u.occupied_runs) b = static_cast<std::uint8_t>(byte(rng));
    for (auto& b : u.free_runs) b = static_cast<std::uint8_t>(byte(rng));
    u.occupied_voxels = static_cast<std::uint32_t>(byte(rng));
    u.free_voxels = static_cast<std::uint32_t>(byte(rng));
    const FuseResult r = live.fuse(u);
    if (r.rejected) {
      EXPECT_FALSE(r.reason.empty());
    }
  }
  EXPECT_EQ(live.stats().updates_fused + live.stats().rejected_total(), 2000u);
  EXPECT_GT(live.stats().rejected_total(), 0u);
  EXPECT_NE(live.merged(), nullptr);
}

TEST(LiveMapParams, LoadsItsKeysAndRejectsBadOnes) {
  LiveMapParams p;
  p.load(ConfigNode::from_string("max_leaves: 1000\nmax_abs_coordinate_m: 500\n", "test.yaml"));
  EXPECT_EQ(p.max_leaves, 1000);
  EXPECT_DOUBLE_EQ(p.max_abs_coordinate_m, 500.0);
  LiveMapParams q;
  EXPECT_THROW(q.load(ConfigNode::from_string("max_leaves: 0\n", "test.yaml")), ConfigError);
  EXPECT_THROW(q.load(ConfigNode::from_string("max_leafs: 10\n", "test.yaml")), ConfigError);
}

}  // namespace
}  // namespace swarm::groundstation

namespace swarm::exploredmap {
namespace {

// Counted by hand: a has leaves A (occupied), B (occupied), C (free); b has
// A (occupied), B (free), the neighbour of C (occupied) and a leaf far away
// (free). One pruned block of a (8 free leaves) counts as 8.
TEST(CompareExploredMaps, CountsEveryClassPairAndTheNearOnes) {
  const double res = 0.4;
  octomap::OcTree a(res);
  octomap::OcTree b(res);
  const float occ = a.getClampingThresMaxLog();
  const float fre = a.getClampingThresMinLog();
  auto at = [&](int i, int j, int k) {
    return octomap::point3d(static_cast<float>((i + 0.5) * res),
                            static_cast<float>((j + 0.5) * res),
                            static_cast<float>((k + 0.5) * res));
  };
  a.updateNode(at(0, 0, 5), occ);   // A
  a.updateNode(at(3, 0, 5), occ);   // B
  a.updateNode(at(6, 0, 5), fre);   // C
  b.updateNode(at(0, 0, 5), occ);   // A
  b.updateNode(at(3, 0, 5), fre);   // B
  b.updateNode(at(7, 0, 5), occ);   // next to C
  b.updateNode(at(20, 0, 5), fre);  // far
  // A block of 2 x 2 x 2 free leaves at heights 0..1, pruned into one node.
  for (int i = 10; i < 12; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) a.updateNode(at(i, j, k), fre);
  a.prune();
  const MapComparison c = compare_explored_maps(a, b, CompareOptions{});
  EXPECT_EQ(c.occupied_both, 1u);
  EXPECT_EQ(c.occupied_a_free_b, 1u);
  EXPECT_EQ(c.occupied_a_unknown_b, 0u);
  EXPECT_EQ(c.free_a_occupied_b, 0u);
  EXPECT_EQ(c.unknown_a_occupied_b, 1u);
  EXPECT_EQ(c.free_both, 0u);
  EXPECT_EQ(c.free_a_unknown_b, 9u);  // C and the 8 leaves of the block
  EXPECT_EQ(c.unknown_a_free_b, 1u);
  EXPECT_EQ(c.occupied_a(), 2u);
  EXPECT_EQ(c.occupied_b(), 2u);
  // Near (1 leaf): of a's, A (itself) but not B (A, the nearest occupied
  // leaf of b, is 3 leaves away); of b's, A but not the one next to C (C
  // is free in a).
  EXPECT_EQ(c.occupied_a_near_b, 1u);
  EXPECT_EQ(c.occupied_b_near_a, 1u);
  // Within 3 leaves B finds A.
  CompareOptions wide;
  wide.near_leaves = 3;
  EXPECT_EQ(compare_explored_maps(a, b, wide).occupied_a_near_b, 2u);
  // Above 1 m only the leaves at height 5 count: the block drops out.
  CompareOptions high;
  high.min_z_m = 1.0;
  EXPECT_EQ(compare_explored_maps(a, b, high).free_a_unknown_b, 1u);
  EXPECT_THROW(compare_explored_maps(a, octomap::OcTree(0.2), CompareOptions{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace swarm::exploredmap
