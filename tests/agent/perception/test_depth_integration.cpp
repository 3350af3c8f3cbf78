// Depth frames -> occupancy: hits, free space, ranges, invalid pixels, stride,
// log-odds arithmetic, pose convention, and the parameter loading.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "swarm/perception/local_map.hpp"
#include "synthetic_scene.hpp"

namespace swarm::perception {
namespace {

// A frame of a flat wall facing the camera at `depth_m` (every pixel the same
// depth along the optical axis), camera at the origin looking along `yaw`.
DepthImage wall_frame(double depth_m, double yaw_rad = 0.0) {
  test::CameraModel camera;
  DepthImage image = camera.blank();
  image.camera_orientation = test::camera_orientation_for_yaw(yaw_rad);
  const auto mm = static_cast<std::uint16_t>(std::lround(depth_m / kMetresPerDepthUnit));
  std::fill(image.depth_mm.begin(), image.depth_mm.end(), mm);
  return image;
}

LocalMapParams default_params() { return LocalMapParams{}; }

TEST(DepthIntegration, WallIsOccupiedSpaceInFrontFreeBehindUnknown) {
  LocalMap map(default_params());
  // The wall at x = 3.02 lies in the voxel layer [3.0, 3.1).
  const FrameUpdate update = map.integrate_frame(wall_frame(3.02));
  ASSERT_TRUE(update.ok) << update.error;
  EXPECT_GT(update.integration.hit_voxels, 1000u);
  for (const double y : {-2.0, 0.0, 1.5}) {
    for (const double z : {-1.5, 0.0, 1.2}) {
      EXPECT_EQ(map.voxel_class({3.05, y, z}), VoxelClass::kOccupied) << y << " " << z;
      // Beyond the occlusion padding (0.5 m along the ray) behind the wall.
      EXPECT_EQ(map.voxel_class({3.65, y, z}), VoxelClass::kUnknown) << y << " " << z;
    }
  }
  for (const double x : {0.5, 1.5, 2.85}) {
    EXPECT_EQ(map.voxel_class({x, 0.0, 0.0}), VoxelClass::kFree) << x;
  }
  // A voxel whose centre is less than one voxel in front of the surface is
  // not cleared (it may hold the surface).
  EXPECT_NE(map.voxel_class({2.95, 0.0, 0.0}), VoxelClass::kFree);
  EXPECT_EQ(map.voxel_class({0.05, 0.0, 0.0}), VoxelClass::kUnknown);  // below min range
  EXPECT_EQ(map.voxel_class({1.0, 2.0, 0.0}), VoxelClass::kUnknown);   // outside the 90 deg FOV
  EXPECT_EQ(map.voxel_class({-1.0, 0.0, 0.0}), VoxelClass::kUnknown);  // behind the camera
  // The ESDF sees the wall: 1 m in front of its voxel centres (x = 3.05).
  EXPECT_NEAR(map.distance({2.05, 0.0, 0.0}), 1.0, 1e-5);
}

TEST(DepthIntegration, YawedCameraSeesAlongItsOpticalAxis) {
  LocalMap map(default_params());
  ASSERT_TRUE(map.integrate_frame(wall_frame(2.05, M_PI / 2)).ok);
  EXPECT_EQ(map.voxel_class({0.0, 2.05, 0.0}), VoxelClass::kOccupied);
  EXPECT_EQ(map.voxel_class({0.0, 1.0, 0.0}), VoxelClass::kFree);
  EXPECT_EQ(map.voxel_class({2.05, 0.0, 0.0}), VoxelClass::kUnknown);
  // Image right (+u) is the camera's right: looking north (+y), that is east (+x).
  DepthImage right_only = wall_frame(2.05, M_PI / 2);
  for (int v = 0; v < right_only.height; ++v)
    for (int u = 0; u < right_only.width / 2; ++u)
      right_only.depth_mm[v * right_only.width + u] = 0;
  LocalMap half(default_params());
  ASSERT_TRUE(half.integrate_frame(right_only).ok);
  EXPECT_EQ(half.voxel_class({1.0, 2.05, 0.0}), VoxelClass::kOccupied);
  EXPECT_EQ(half.voxel_class({-1.0, 2.05, 0.0}), VoxelClass::kUnknown);
  // Image down (+v) is world down for a level camera.
  DepthImage lower_only = wall_frame(2.05, M_PI / 2);
  for (int v = 0; v < lower_only.height / 2; ++v)
    for (int u = 0; u < lower_only.width; ++u) lower_only.depth_mm[v * lower_only.width + u] = 0;
  LocalMap low(default_params());
  ASSERT_TRUE(low.integrate_frame(lower_only).ok);
  EXPECT_EQ(low.voxel_class({0.0, 2.05, -1.0}), VoxelClass::kOccupied);
  EXPECT_EQ(low.voxel_class({0.0, 2.05, 1.0}), VoxelClass::kUnknown);
}

TEST(DepthIntegration, OcclusionPaddingMarksTheHiddenSideUntilSeen) {
  // Wall at x = 3.02 (voxel layer [3.0, 3.1)); padding 0.5 m along the rays.
  LocalMap map(default_params());
  const FrameUpdate update = map.integrate_frame(wall_frame(3.02));
  ASSERT_TRUE(update.ok);
  EXPECT_GT(update.integration.padded_voxels, 1000u);
  for (const double x : {3.15, 3.25, 3.45}) {
    EXPECT_EQ(map.voxel_class({x, 0.0, 0.0}), VoxelClass::kOccupied) << x;
  }
  EXPECT_EQ(map.voxel_class({3.65, 0.0, 0.0}), VoxelClass::kUnknown);
  // One hit's worth of evidence, like a measured surface.
  const WindowGeometry& g = map.window();
  const std::size_t padded = g.index(g.global_index({3.45, 0.0, 0.0}));
  EXPECT_NEAR(map.occupancy().log_odds(padded), std::log(0.7 / 0.3), 1e-6);
  // Off axis the padding follows the ray: at 45 deg it reaches 0.5 / sqrt(2) deeper in x.
  EXPECT_EQ(map.voxel_class({3.25, 3.25, 0.0}), VoxelClass::kOccupied);
  EXPECT_EQ(map.voxel_class({3.55, 3.55, 0.0}), VoxelClass::kUnknown);

  // The wall goes away: rays now observe the padded voxels free (three misses
  // outweigh one hit, as for a measured surface).
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(map.integrate_frame(wall_frame(7.0)).ok);
  EXPECT_EQ(map.voxel_class({3.45, 0.0, 0.0}), VoxelClass::kFree);

  // Space observed free before is never padded.
  LocalMap seen(default_params());
  ASSERT_TRUE(seen.integrate_frame(wall_frame(4.52)).ok);
  ASSERT_EQ(seen.voxel_class({3.25, 0.0, 0.0}), VoxelClass::kFree);
  const FrameUpdate second = seen.integrate_frame(wall_frame(3.02));
  EXPECT_EQ(seen.voxel_class({3.25, 0.0, 0.0}), VoxelClass::kFree);
  // Only voxels at the frustum's border, which the first frame did not see, are padded.
  EXPECT_LT(second.integration.padded_voxels, update.integration.padded_voxels / 10);

  // Padding 0 leaves the hidden side unknown.
  LocalMapParams off = default_params();
  off.integration.occlusion_padding_m = 0.0;
  LocalMap plain(off);
  EXPECT_EQ(plain.integrate_frame(wall_frame(3.02)).integration.padded_voxels, 0u);
  EXPECT_EQ(plain.voxel_class({3.25, 0.0, 0.0}), VoxelClass::kUnknown);
}

// The grid's unknown bits (what the occlusion padding tests whole boxes of
// voxels with) equal a brute-force check of every voxel's class after every
// frame, window move (along all three axes, so that boxes cross the ring's
// wrap-around) and forced class change; any_unknown agrees with a visit of
// every voxel of random boxes.
TEST(DepthIntegration, UnknownBitsMatchVoxelClassesThroughFlightAndWindowMoves) {
  constexpr int kFrames = 40;
  constexpr double kStep = 0.15;           // [m] per frame: several recentres
  constexpr double kClimbPerFrame = 0.04;  // [m]: the window moves along z too
  constexpr int kBoxesPerFrame = 200;
  constexpr int kMaxBoxEdge = 12;  // [voxels]
  std::vector<Eigen::Vector3d> path;
  for (int k = 0; k < kFrames; ++k) {
    path.emplace_back(-3.0 + k * kStep, 0.5 * std::sin(0.2 * k), 1.0 + k * kClimbPerFrame);
  }
  const test::Scene scene = test::Scene::random(11, 30, {-8, -6}, {8, 6}, path, 1.0, true);
  const test::CameraModel camera;
  LocalMap map(default_params(), path[0]);
  std::mt19937_64 rng(5);
  auto check = [&](const std::string& when) {
    const OccupancyGrid& grid = map.occupancy();
    const WindowGeometry& g = grid.geometry();
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < g.voxel_count(); ++i) {
      mismatches += grid.unknown_bit(i) != (grid.voxel_class(i) == VoxelClass::kUnknown) ? 1 : 0;
    }
    EXPECT_EQ(mismatches, 0u) << when;
    for (int b = 0; b < kBoxesPerFrame; ++b) {
      Eigen::Vector3i lo, hi;
      for (int a = 0; a < 3; ++a) {
        const int edge = std::uniform_int_distribution<int>(0, kMaxBoxEdge - 1)(rng);
        lo[a] = std::uniform_int_distribution<int>(0, g.size()[a] - 1 - edge)(rng);
        hi[a] = lo[a] + edge;
      }
      bool brute = false;
      for (int x = lo.x(); x <= hi.x(); ++x) {
        for (int y = lo.y(); y <= hi.y(); ++y) {
          for (int z = lo.z(); z <= hi.z(); ++z) {
            brute = brute || grid.voxel_class(g.index_local(x, y, z)) == VoxelClass::kUnknown;
          }
        }
      }
      ASSERT_EQ(grid.any_unknown(lo, hi), brute)
          << when << " box " << lo.transpose() << " .. " << hi.transpose();
    }
  };
  check("start");
  for (int k = 0; k < kFrames; ++k) {
    const double yaw = 0.6 * std::sin(0.3 * k);
    ASSERT_TRUE(
        map.integrate_frame(scene.render(camera, path[k], test::camera_orientation_for_yaw(yaw)))
            .ok);
    check("frame " + std::to_string(k));
    // Forced classes, to unknown and back, near the camera.
    for (int f = 0; f < 20; ++f) {
      Eigen::Vector3d p = path[k];
      for (int a = 0; a < 3; ++a) p[a] += std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
      const auto forced = static_cast<VoxelClass>(std::uniform_int_distribution<int>(0, 2)(rng));
      map.set_voxel_class(p, forced);
    }
    check("forced classes after frame " + std::to_string(k));
  }
}

// The padding skip relies on this: the voxels of start + k * step (k = 1 ..
// n, the expression the padding walk evaluates) move monotonically along
// each axis, so all lie in the box of the first and the last sample.
TEST(DepthIntegration, PaddingSamplesLieInTheBoxOfTheFirstAndLast) {
  constexpr int kRays = 200000;
  constexpr int kSteps = 10;             // 0.5 m padding in half-voxel steps
  constexpr double kHalfVoxel = 0.05;    // [m]
  constexpr double kWorldExtent = 30.0;  // [m]
  const WindowGeometry geometry(0.1, Eigen::Vector3i(100, 100, 40));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coordinate(-kWorldExtent, kWorldExtent);
  std::normal_distribution<double> direction(0.0, 1.0);
  for (int r = 0; r < kRays; ++r) {
    const Eigen::Vector3d start(coordinate(rng), coordinate(rng), coordinate(rng));
    Eigen::Vector3d dir(direction(rng), direction(rng), direction(rng));
    // Some rays exactly along an axis or a diagonal, where floors tie.
    if (r % 7 == 0) dir = Eigen::Vector3d::UnitX() * (r % 2 ? 1.0 : -1.0);
    if (r % 11 == 0) dir = Eigen::Vector3d(1.0, -1.0, 1.0);
    const Eigen::Vector3d step = dir.normalized() * kHalfVoxel;
    auto sample = [&](int k) { return geometry.global_index(start + k * step); };
    const Eigen::Vector3i first = sample(1);
    const Eigen::Vector3i last = sample(kSteps);
    for (int k = 1; k <= kSteps; ++k) {
      const Eigen::Vector3i g = sample(k);
      ASSERT_TRUE((g.array() >= first.cwiseMin(last).array()).all() &&
                  (g.array() <= first.cwiseMax(last).array()).all())
          << "ray " << r << " sample " << k;
    }
  }
}

TEST(DepthIntegration, BeyondMaxRangeClearsUpToMaxRangeOnly) {
  LocalMapParams params = default_params();                 // max range 5 m
  params.window.size_m = Eigen::Vector3d(14.0, 10.0, 4.0);  // x in [-7, 7)
  LocalMap map(params);
  const FrameUpdate update = map.integrate_frame(wall_frame(7.0));
  ASSERT_TRUE(update.ok);
  EXPECT_EQ(update.integration.hit_voxels, 0u);
  EXPECT_EQ(map.voxel_class({4.85, 0.0, 0.0}), VoxelClass::kFree);
  EXPECT_EQ(map.voxel_class({4.95, 0.0, 0.0}), VoxelClass::kFree);
  EXPECT_EQ(map.voxel_class({5.15, 0.0, 0.0}), VoxelClass::kUnknown);
  EXPECT_EQ(map.voxel_class({6.5, 0.0, 0.0}), VoxelClass::kUnknown);
}

TEST(DepthIntegration, InvalidPixelsCarryNoInformationUnlessConfigured) {
  DepthImage blank = wall_frame(3.0);
  std::fill(blank.depth_mm.begin(), blank.depth_mm.end(), 0);
  LocalMap map(default_params());
  const FrameUpdate update = map.integrate_frame(blank);
  ASSERT_TRUE(update.ok);
  EXPECT_EQ(update.integration.changed_voxels, 0u);
  EXPECT_EQ(map.voxel_class({2.0, 0.0, 0.0}), VoxelClass::kUnknown);

  LocalMapParams params = default_params();
  params.integration.invalid_as_max_range = true;
  LocalMap clearing(params);
  ASSERT_TRUE(clearing.integrate_frame(blank).ok);
  EXPECT_EQ(clearing.voxel_class({2.0, 0.0, 0.0}), VoxelClass::kFree);
  EXPECT_EQ(clearing.voxel_class({4.85, 0.0, 0.0}), VoxelClass::kFree);
}

TEST(DepthIntegration, PixelStrideSubsamplesObstacleEndpoints) {
  LocalMap dense(default_params());
  LocalMapParams params = default_params();
  params.integration.pixel_stride = 3;
  LocalMap sparse(params);
  const std::size_t dense_hits = dense.integrate_frame(wall_frame(3.02)).integration.hit_voxels;
  const std::size_t sparse_hits = sparse.integrate_frame(wall_frame(3.02)).integration.hit_voxels;
  // At 3 m a pixel covers 3.8 cm: every pixel hits every voxel of the 10 cm
  // wall layer; stride 3 (11 cm between samples) misses some of them.
  EXPECT_LT(sparse_hits, dense_hits);
  EXPECT_GT(sparse_hits, dense_hits / 2);
}

TEST(DepthIntegration, LogOddsFollowTheSensorModel) {
  LocalMap map(default_params());
  const Eigen::Vector3d voxel(3.05, 0.0, 0.0);
  ASSERT_TRUE(map.integrate_frame(wall_frame(3.02)).ok);
  const WindowGeometry& g = map.window();
  const std::size_t index = g.index(g.global_index(voxel));
  const double hit = std::log(0.7 / 0.3), miss = std::log(0.4 / 0.6);
  EXPECT_NEAR(map.occupancy().log_odds(index), hit, 1e-6);
  // The wall disappears: beyond max range, each frame is one miss.
  const VoxelClass expected[] = {VoxelClass::kOccupied, VoxelClass::kOccupied, VoxelClass::kFree};
  for (int k = 1; k <= 3; ++k) {
    ASSERT_TRUE(map.integrate_frame(wall_frame(7.0)).ok);
    EXPECT_NEAR(map.occupancy().log_odds(index), hit + k * miss, 1e-5) << k;
    EXPECT_EQ(map.voxel_class(voxel), expected[k - 1]) << k;
  }
  // Clamping at clamp_min.
  for (int k = 0; k < 20; ++k) map.integrate_frame(wall_frame(7.0));
  EXPECT_NEAR(map.occupancy().log_odds(index), std::log(0.12 / 0.88), 1e-5);
}

TEST(DepthIntegration, UnknownAsOccupiedMakesUnseenSpaceNegative) {
  LocalMapParams params = default_params();
  params.esdf.unknown_policy = UnknownPolicy::kOccupied;
  LocalMap map(params);
  EXPECT_LT(map.distance({1.0, 0.0, 0.0}), 0.0);
  ASSERT_TRUE(map.integrate_frame(wall_frame(4.05)).ok);
  EXPECT_GT(map.distance({2.0, 0.0, 0.0}), 0.5);   // carved free space
  EXPECT_LT(map.distance({-1.0, 0.0, 0.0}), 0.0);  // still unknown behind the camera
  EXPECT_LT(map.distance({1.0, 3.0, 0.0}), 0.0);   // outside the FOV
}

TEST(DepthIntegration, MalformedFramesAreRejectedWithoutChanges) {
  LocalMap map(default_params());
  DepthImage bad = wall_frame(2.0);
  bad.depth_mm.pop_back();
  FrameUpdate update = map.integrate_frame(bad);
  EXPECT_FALSE(update.ok);
  EXPECT_FALSE(update.error.empty());
  bad = wall_frame(2.0);
  bad.fx = 0.0;
  EXPECT_FALSE(map.integrate_frame(bad).ok);
  bad = wall_frame(2.0);
  bad.camera_orientation.coeffs() << 0.0, 0.0, 0.0, 0.0;
  EXPECT_FALSE(map.integrate_frame(bad).ok);
  EXPECT_EQ(map.voxel_class({1.0, 0.0, 0.0}), VoxelClass::kUnknown);
}

TEST(PerceptionParams, LoadsEveryKeyAndRejectsMistakes) {
  const std::string yaml = R"(
window: {resolution_m: 0.2, size_m: [8, 6, 4], recenter_threshold_m: 0.5}
integration: {prob_hit: 0.8, prob_miss: 0.35, clamp_min: 0.1, clamp_max: 0.95,
              occupied_threshold: 0.6, min_range_m: 0.2, max_range_m: 6.0,
              pixel_stride: 2, invalid_as_max_range: true, occlusion_padding_m: 0.3}
esdf: {unknown_policy: occupied, max_distance_m: 1.5}
)";
  LocalMapParams p;
  p.load(ConfigNode::from_string(yaml, "test.yaml"));
  EXPECT_EQ(p.window.size_cells(), Eigen::Vector3i(40, 30, 20));
  EXPECT_DOUBLE_EQ(p.integration.prob_hit, 0.8);
  EXPECT_EQ(p.integration.pixel_stride, 2);
  EXPECT_TRUE(p.integration.invalid_as_max_range);
  EXPECT_DOUBLE_EQ(p.integration.occlusion_padding_m, 0.3);
  EXPECT_EQ(p.esdf.unknown_policy, UnknownPolicy::kOccupied);
  EXPECT_DOUBLE_EQ(p.esdf.max_distance_m, 1.5);

  auto load = [](const std::string& text) {
    LocalMapParams q;
    q.load(ConfigNode::from_string(text, "bad.yaml"));
  };
  EXPECT_THROW(load("window: {resolution: 0.1}"), ConfigError);     // typo
  EXPECT_THROW(load("integration: {prob_hit: 1.5}"), ConfigError);  // out of bounds
  EXPECT_THROW(load("integration: {prob_hit: 0.4}"), ConfigError);  // not a hit
  EXPECT_THROW(load("integration: {min_range_m: 6, max_range_m: 5}"), ConfigError);
  EXPECT_THROW(load("window: {size_m: [10, 10, 0.1]}"), ConfigError);      // 1 cell
  EXPECT_THROW(load("window: {recenter_threshold_m: 3.0}"), ConfigError);  // >= half of 4 m
  EXPECT_THROW(load("esdf: {unknown_policy: maybe}"), ConfigError);
  EXPECT_THROW(load("extra: 1"), ConfigError);
}

TEST(PerceptionParams, ShippedConfigLoads) {
  LocalMapParams p;
  p.load(
      ConfigNode::load_file(std::string(SWARM_SOURCE_DIR) + "/config/perception/local_map.yaml"));
  EXPECT_EQ(p.window.size_cells(), Eigen::Vector3i(100, 100, 40));
  // The file documents the defaults: every value equals the compiled one.
  const IntegrationParams d;
  EXPECT_DOUBLE_EQ(p.integration.occlusion_padding_m, d.occlusion_padding_m);
  EXPECT_DOUBLE_EQ(p.integration.max_range_m, d.max_range_m);
}

}  // namespace
}  // namespace swarm::perception
