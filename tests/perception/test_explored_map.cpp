// The explored-area map and its merge on small hand-made scans.
#include <gtest/gtest.h>

#include <cmath>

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

TEST(ExploredMap, ParamsLoadAndReject) {
  ExploredMapParams p;
  p.load(ConfigNode::load_file(std::string(SWARM_SOURCE_DIR) +
                               "/config/perception/explored_map.yaml"));
  EXPECT_DOUBLE_EQ(p.resolution_m, 0.4);
  EXPECT_EQ(p.pixel_stride, 4);
  auto load = [](const std::string& text) {
    ExploredMapParams q;
    q.load(ConfigNode::from_string(text, "bad.yaml"));
  };
  EXPECT_THROW(load("resolution: 0.4"), ConfigError);
  EXPECT_THROW(load("prob_miss: 0.6"), ConfigError);
  EXPECT_THROW(load("occupied_threshold: 0.99"), ConfigError);
  EXPECT_THROW(load("resolution_m: -1"), ConfigError);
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
