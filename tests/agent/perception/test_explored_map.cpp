// The explored-area map and its merge on small hand-made scans.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <tuple>
#include <vector>

#include "swarm/exploredmap/background_inserter.hpp"
#include "swarm/exploredmap/explored_map.hpp"
#include "swarm/exploredmap/merge.hpp"

namespace swarm::exploredmap {
namespace {

TEST(ExploredMap, ScanMarksFreeRayAndOccupiedEndpoint) {
  ExploredMapParams params;
  ExploredMap map(params);
  const Eigen::Vector3d origin(0.2, 0.2, 1.0);
  map.insert_scan(origin, {Eigen::Vector3d(4.2, 0.2, 1.0), Eigen::Vector3d(0.2, 20.0, 1.0)});
  EXPECT_EQ(map.occupied({4.2, 0.2, 1.0}), std::optional<bool>(true));
  EXPECT_EQ(map.occupied({2.0, 0.2, 1.0}), std::optional<bool>(false));
  EXPECT_EQ(map.occupied({0.2, -3.0, 1.0}), std::nullopt);  // never observed
  // The second ray is longer than max range (8 m): free up to it, no hit.
  EXPECT_EQ(map.occupied({0.2, 7.0, 1.0}), std::optional<bool>(false));
  EXPECT_EQ(map.occupied({0.2, 9.0, 1.0}), std::nullopt);
  EXPECT_EQ(map.occupied({0.2, 20.0, 1.0}), std::nullopt);
}

TEST(ExploredMapMerge, ObstaclesFromAnyMapWinAndResolutionsConvert) {
  ExploredMapParams coarse_params;
  coarse_params.resolution_m = 0.8;
  ExploredMap coarse(coarse_params);
  ExploredMapParams fine_params;
  fine_params.resolution_m = 0.2;
  ExploredMap fine(fine_params);
  // The coarse map sees free space where the fine one sees an obstacle.
  coarse.insert_scan({0.1, 0.1, 0.1}, {Eigen::Vector3d(6.1, 0.1, 0.1)});
  fine.insert_scan({3.1, 3.1, 0.1}, {Eigen::Vector3d(3.1, 0.1, 0.1)});
  ASSERT_EQ(coarse.occupied({3.1, 0.1, 0.1}), std::optional<bool>(false));
  ASSERT_EQ(fine.occupied({3.1, 0.1, 0.1}), std::optional<bool>(true));

  ExploredMapParams out;  // 0.4 m
  MergeStats stats;
  const auto merged = merge_explored_maps({&coarse.tree(), &fine.tree()}, out, &stats);
  EXPECT_EQ(stats.input_maps, 2u);
  EXPECT_NEAR(merged->getResolution(), 0.4, 1e-12);
  auto state = [&](const Eigen::Vector3d& p) -> std::optional<bool> {
    const octomap::OcTreeNode* n = merged->search(p.x(), p.y(), p.z());
    if (n == nullptr) return std::nullopt;
    return merged->isNodeOccupied(n);
  };
  EXPECT_EQ(state({3.1, 0.1, 0.1}), std::optional<bool>(true));  // hit + miss -> occupied
  // A 0.8 m free leaf covers 2 x 2 x 2 output leaves: all of them free.
  for (const double dx : {-0.2, 0.2})
    for (const double dz : {-0.2, 0.2})
      EXPECT_EQ(state({1.2 + dx, 0.4, 0.4 + dz}), std::optional<bool>(false));
  EXPECT_EQ(state({3.1, 1.5, 0.1}), std::optional<bool>(false));  // only the fine map saw it
  EXPECT_EQ(state({-5.0, -5.0, 0.1}), std::nullopt);
}

// One map saw an obstacle where two saw free space: every order of the three
// gives the same merged map, with the obstacle in it.
TEST(ExploredMapMerge, TheOrderOfTheMapsDoesNotMatter) {
  ExploredMapParams params;
  ExploredMap hit(params), miss_a(params), miss_b(params);
  hit.insert_scan({3.1, 3.1, 0.5}, {Eigen::Vector3d(3.1, 0.1, 0.5)});
  miss_a.insert_scan({0.1, 0.1, 0.5}, {Eigen::Vector3d(6.1, 0.1, 0.5)});
  miss_b.insert_scan({0.1, -0.3, 0.5}, {Eigen::Vector3d(6.1, 0.5, 0.5)});
  ASSERT_EQ(hit.occupied({3.1, 0.1, 0.5}), std::optional<bool>(true));
  ASSERT_EQ(miss_a.occupied({3.1, 0.1, 0.5}), std::optional<bool>(false));
  ASSERT_EQ(miss_b.occupied({3.1, 0.1, 0.5}), std::optional<bool>(false));
  const auto leaves = [](const octomap::OcTree& tree) {
    std::vector<std::tuple<double, double, double, unsigned, float>> out;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
      out.emplace_back(it.getX(), it.getY(), it.getZ(), it.getDepth(), it->getLogOdds());
    std::sort(out.begin(), out.end());
    return out;
  };
  // As written to and read from .bt files: maximum-likelihood values (the
  // clamping thresholds), where one hit no longer outweighs two misses.
  const auto as_written = [](const ExploredMap& m) {
    auto tree = std::make_unique<octomap::OcTree>(m.tree());
    tree->toMaxLikelihood();
    return tree;
  };
  const auto hit_bt = as_written(hit), miss_a_bt = as_written(miss_a),
             miss_b_bt = as_written(miss_b);
  const octomap::OcTree* a = hit_bt.get();
  const octomap::OcTree* b = miss_a_bt.get();
  const octomap::OcTree* c = miss_b_bt.get();
  const auto first = merge_explored_maps({a, b, c}, params);
  const octomap::OcTreeNode* n = first->search(3.1, 0.1, 0.5);
  ASSERT_NE(n, nullptr);
  EXPECT_TRUE(first->isNodeOccupied(n)) << "the obstacle was erased by the free maps";
  const auto reference = leaves(*first);
  for (const auto& order : std::vector<std::vector<const octomap::OcTree*>>{
           {b, c, a}, {c, a, b}, {b, a, c}, {c, b, a}, {a, c, b}}) {
    EXPECT_EQ(leaves(*merge_explored_maps(order, params)), reference);
  }
}

TEST(ExploredMap, ParamsLoadAndReject) {
  ExploredMapParams p;
  p.load(ConfigNode::load_file(std::string(SWARM_SOURCE_DIR) +
                               "/config/perception/explored_map.yaml"));
  EXPECT_DOUBLE_EQ(p.resolution_m, 0.4);
  EXPECT_EQ(p.pixel_stride, 4);
  EXPECT_DOUBLE_EQ(p.scan_period_s, 0.2);
  auto load = [](const std::string& text) {
    ExploredMapParams q;
    q.load(ConfigNode::from_string(text, "bad.yaml"));
  };
  EXPECT_THROW(load("resolution: 0.4"), ConfigError);
  EXPECT_THROW(load("prob_miss: 0.6"), ConfigError);
  EXPECT_THROW(load("occupied_threshold: 0.99"), ConfigError);
  EXPECT_THROW(load("resolution_m: -1"), ConfigError);
  EXPECT_THROW(load("scan_period_s: -0.1"), ConfigError);
  EXPECT_THROW(load("scan_period_s: .nan"), ConfigError);
}

// 15 Hz frame stamps as the simulator produces them: the first 100 Hz tick at
// or after k / 15 s. A 0.2 s period takes every third frame, none skipped by
// rounding.
double frame_stamp(int k) {
  const double tick_s = 0.01;
  return std::ceil(static_cast<double>(k) / 15.0 / tick_s - 1e-9) * tick_s;
}

TEST(ExploredMap, ScansAreInsertedAtTheScanPeriod) {
  ExploredMapParams params;
  params.scan_period_s = 0.2;
  ExploredMap map(params);
  std::vector<int> inserted;
  for (int k = 0; k < 31; ++k) {
    const double stamp = frame_stamp(k);
    if (!map.scan_due(stamp)) continue;
    inserted.push_back(k);
    // Each inserted scan sees its own leaf, one 0.4 m leaf further along x per frame.
    map.mark_scanned(stamp);
    map.insert_scan({0.2, 0.2, 1.0}, {Eigen::Vector3d(0.2 + 0.4 * k, 5.0, 1.0)});
  }
  EXPECT_EQ(inserted, (std::vector<int>{0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30}));
  EXPECT_EQ(map.occupied({0.2 + 0.4 * 3, 5.0, 1.0}), std::optional<bool>(true));
  EXPECT_EQ(map.occupied({0.2 + 0.4 * 4, 5.0, 1.0}), std::nullopt);  // frame 4 was not due

  ExploredMapParams every_frame;
  every_frame.scan_period_s = 0.0;
  ExploredMap all(every_frame);
  int due = 0;
  for (int k = 0; k < 31; ++k) {
    const double stamp = frame_stamp(k);
    if (all.scan_due(stamp)) {
      ++due;
      all.mark_scanned(stamp);
    }
  }
  EXPECT_EQ(due, 31);
}

std::string tree_bytes(const ExploredMap& map) {
  std::ostringstream out;
  map.tree().writeBinaryConst(out);
  return out.str();
}

// Seeded random scans: rays from a moving origin, some beyond max range.
std::vector<std::pair<Eigen::Vector3d, std::vector<Eigen::Vector3d>>> random_scans(int count) {
  std::mt19937 rng(20251217);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<std::pair<Eigen::Vector3d, std::vector<Eigen::Vector3d>>> scans;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d origin(0.5 * k, 0.3 * unit(rng), 2.0 + 0.5 * unit(rng));
    std::vector<Eigen::Vector3d> endpoints;
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d direction(1.0, unit(rng), 0.4 * unit(rng));
      endpoints.push_back(origin + (2.0 + 4.0 * (unit(rng) + 1.0)) * direction.normalized());
    }
    scans.emplace_back(origin, std::move(endpoints));
  }
  return scans;
}

// The background inserter gives the map of inserting the same scans in
// order on the caller's thread, to the byte of the .bt encoding.
TEST(BackgroundInserter, SameMapAsInsertingInOrder) {
  const auto scans = random_scans(12);
  ExploredMap direct(ExploredMapParams{});
  for (const auto& [origin, endpoints] : scans) direct.insert_scan(origin, endpoints);
  ExploredMap background(ExploredMapParams{});
  {
    BackgroundInserter inserter(background);
    for (const auto& [origin, endpoints] : scans) inserter.submit(origin, endpoints);
    inserter.finish();
    EXPECT_EQ(tree_bytes(background), tree_bytes(direct));
    // More scans after finish(); the destructor inserts the last one.
    for (const auto& [origin, endpoints] : random_scans(3)) {
      direct.insert_scan(origin, endpoints);
      inserter.submit(origin, endpoints);
    }
  }
  EXPECT_EQ(tree_bytes(background), tree_bytes(direct));
  EXPECT_GT(background.tree().size(), 1000u);
}

TEST(ExploredMap, WriteFailureIsReported) {
  ExploredMap map(ExploredMapParams{});
  std::string error;
  EXPECT_FALSE(map.write_binary("/nonexistent-directory/x.bt", &error));
  EXPECT_NE(error.find("/nonexistent-directory/x.bt"), std::string::npos);
  EXPECT_THROW(merge_explored_map_files({"/nonexistent-directory/a.bt"}, "/tmp/unused.bt",
                                        ExploredMapParams{}),
               std::runtime_error);
}

}  // namespace
}  // namespace swarm::exploredmap
