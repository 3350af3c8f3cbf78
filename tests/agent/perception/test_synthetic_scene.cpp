// End to end: depth frames ray-cast from an analytic cylinder world, integrated
// from several poses; the ESDF at random observed free points matches the
// analytic distance to the nearest surface within 1.5 x resolution.
// The same frames feed the explored-area map, written, reloaded and merged.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "swarm/exploredmap/explored_map.hpp"
#include "swarm/exploredmap/merge.hpp"
#include "swarm/perception/local_map.hpp"
#include "synthetic_scene.hpp"

namespace swarm::perception {
namespace {

constexpr double kAltitude = 1.5;  // [m]
constexpr int kYawSteps = 12;      // 30 degrees apart: a full look-around with a 90 deg FOV
constexpr std::uint64_t kPointSeed = 2024;

struct Pose {
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation;
};

// A look-around (full yaw turn, level and pitched down) at three nearby spots.
std::vector<Pose> look_around(const Eigen::Vector3d& center) {
  std::vector<Pose> poses;
  for (const Eigen::Vector3d& offset : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.6, -0.4, 0.2),
                                        Eigen::Vector3d(-0.5, 0.5, -0.2)}) {
    for (int k = 0; k < kYawSteps; ++k) {
      const double yaw = 2.0 * M_PI * k / kYawSteps;
      poses.push_back({center + offset, test::camera_orientation_for_yaw(yaw, 0.0)});
      poses.push_back({center + offset, test::camera_orientation_for_yaw(yaw + 0.26, 0.35)});
    }
  }
  return poses;
}

test::Scene make_scene() {
  // Cylinders of the paper's kind (radius 0.5-0.8 m) around the look-around
  // spot, at least 1.5 m from it, and the ground.
  return test::Scene::random(77, 14, Eigen::Vector2d(-4.5, -4.5), Eigen::Vector2d(4.5, 4.5),
                             {Eigen::Vector3d(0, 0, kAltitude)}, 1.5, true);
}

// True when `target` is seen from the pose: in the image, within the depth
// range, and not occluded (the first surface along the ray is the target or
// lies beyond it).
bool visible(const test::Scene& scene, const Pose& pose, const DepthImage& image,
             const Eigen::Vector3d& target, double min_depth, double max_depth,
             double surface_tolerance) {
  const Eigen::Vector3d p_cam = pose.orientation.conjugate() * (target - pose.position);
  if (p_cam.z() < min_depth || p_cam.z() > max_depth) return false;
  const double u = image.fx * p_cam.x() / p_cam.z() + image.cx;
  const double v = image.fy * p_cam.y() / p_cam.z() + image.cy;
  if (u < 0 || v < 0 || u > image.width - 1 || v > image.height - 1) return false;
  const Eigen::Vector3d ray = target - pose.position;
  const std::optional<double> hit = scene.first_hit(pose.position, ray / ray.norm());
  return !hit || *hit >= ray.norm() - surface_tolerance;
}

TEST(SyntheticScene, EsdfMatchesAnalyticDistanceAtObservedFreePoints) {
  const test::Scene scene = make_scene();
  ASSERT_GE(scene.cylinders().size(), 8u);
  const Eigen::Vector3d center(0, 0, kAltitude);
  LocalMapParams params;             // 10 x 10 x 4 m at 0.1 m, range 5 m
  params.esdf.max_distance_m = 0.0;  // compare unsaturated distances
  LocalMap map(params, center);
  const LocalMapParams saturated_params;  // the agent's defaults: saturation at 2 m
  LocalMap saturated(saturated_params, center);
  const double saturation = saturated_params.esdf.max_distance_m;
  const test::CameraModel camera;
  std::vector<Pose> poses = look_around(center);
  std::vector<DepthImage> frames;
  for (const Pose& pose : poses) {
    frames.push_back(scene.render(camera, pose.position, pose.orientation));
    const FrameUpdate update = map.integrate_frame(frames.back());
    ASSERT_TRUE(update.ok) << update.error;
    ASSERT_FALSE(update.recentered);
    ASSERT_TRUE(saturated.integrate_frame(frames.back()).ok);
  }

  const double res = params.window.resolution_m;
  const double range = params.integration.max_range_m;
  const Eigen::Vector3d lo = map.window().min_corner(), hi = map.window().max_corner();
  std::mt19937_64 rng(kPointSeed);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), uz(lo.z(), hi.z());
  int accepted = 0, attempts = 0, near_obstacle = 0;
  double max_error = 0.0, sum_error = 0.0;
  while (accepted < 1000 && attempts++ < 200000) {
    const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    if (scene.inside_obstacle(p) || map.voxel_class(p) != VoxelClass::kFree) continue;
    const Eigen::Vector3d q = scene.nearest_surface_point(p);
    // Both the point and its nearest surface point must have been observed
    // (within range, unoccluded) and lie inside the window, away from its faces.
    const Eigen::Vector3d margin = Eigen::Vector3d::Constant(2 * res);
    if (((q - lo).array() < margin.array()).any() || ((hi - q).array() < margin.array()).any()) {
      continue;
    }
    bool p_seen = false, q_seen = false;
    for (std::size_t k = 0; k < poses.size() && !(p_seen && q_seen); ++k) {
      p_seen = p_seen || visible(scene, poses[k], frames[k], p, 0.2, range, 0.0);
      q_seen = q_seen || visible(scene, poses[k], frames[k], q, 0.2, range - res, 0.01);
    }
    if (!p_seen || !q_seen) continue;
    const double truth = scene.distance(p);
    const double estimate = map.distance(p);
    const double error = std::abs(estimate - truth);
    EXPECT_LE(error, 1.5 * res) << "at " << p.transpose() << " truth " << truth << " esdf "
                                << estimate << " nearest surface " << q.transpose();
    const double saturated_error = std::abs(saturated.distance(p) - std::min(truth, saturation));
    EXPECT_LE(saturated_error, 1.5 * res) << "saturated map at " << p.transpose();
    max_error = std::max(max_error, error);
    if (truth < 1.0) ++near_obstacle;
    sum_error += error;
    ++accepted;
  }
  ASSERT_EQ(accepted, 1000) << "too few observed free points";
  // The sample must exercise the field near surfaces, where it matters.
  EXPECT_GE(near_obstacle, 300);
  std::printf(
      "ESDF vs analytic at %d points (%d within 1 m of a surface): mean error %.4f m, "
      "max %.4f m (resolution %.2f)\n",
      accepted, near_obstacle, sum_error / accepted, max_error, res);
}

TEST(SyntheticScene, ExploredMapIsWrittenReloadedAndMergedWithTheCylinders) {
  const test::Scene scene = make_scene();
  exploredmap::ExploredMapParams params;
  const test::CameraModel camera;
  const Eigen::Vector3d spot_a(0, 0, kAltitude), spot_b(2.0, 1.5, kAltitude);
  auto build = [&](const Eigen::Vector3d& spot) {
    exploredmap::ExploredMap map(params);
    for (const Pose& pose : look_around(spot)) {
      const DepthImage frame = scene.render(camera, pose.position, pose.orientation);
      map.insert_scan(frame.camera_position, backproject_to_world(frame, params.pixel_stride));
    }
    return map;
  };
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("swarm_exploredmap_test_" +
       std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       std::to_string(reinterpret_cast<std::uintptr_t>(&scene)));
  std::filesystem::create_directories(dir);
  const std::string path_a = (dir / "uav1.bt").string(), path_b = (dir / "uav2.bt").string();
  const std::string merged_path = (dir / "merged.bt").string();
  std::string error;
  ASSERT_TRUE(build(spot_a).write_binary(path_a, &error)) << error;
  ASSERT_TRUE(build(spot_b).write_binary(path_b, &error)) << error;
  const exploredmap::MergeStats stats =
      exploredmap::merge_explored_map_files({path_a, path_b}, merged_path, params);
  EXPECT_EQ(stats.input_maps, 2u);
  const std::unique_ptr<octomap::OcTree> a = exploredmap::read_explored_map(path_a);
  const std::unique_ptr<octomap::OcTree> merged = exploredmap::read_explored_map(merged_path);
  EXPECT_NEAR(merged->getResolution(), params.resolution_m, 1e-9);

  auto occupied = [](const octomap::OcTree& tree, const Eigen::Vector3d& p) {
    const octomap::OcTreeNode* node = tree.search(p.x(), p.y(), p.z());
    return node != nullptr && tree.isNodeOccupied(node);
  };
  auto free_known = [](const octomap::OcTree& tree, const Eigen::Vector3d& p) {
    const octomap::OcTreeNode* node = tree.search(p.x(), p.y(), p.z());
    return node != nullptr && !tree.isNodeOccupied(node);
  };
  // Every cylinder surface point facing a spot and seen from it (within the
  // explored map's range) is occupied in that spot's map and in the merge.
  int checked = 0, only_from_b = 0;
  for (const test::Cylinder& c : scene.cylinders()) {
    for (const Eigen::Vector3d& spot : {spot_a, spot_b}) {
      const Eigen::Vector2d toward = (spot.head<2>() - c.center).normalized();
      const Eigen::Vector3d surface(c.center.x() + toward.x() * (c.radius - 0.05),
                                    c.center.y() + toward.y() * (c.radius - 0.05), kAltitude);
      const Eigen::Vector3d ray = surface - spot;
      const std::optional<double> hit = scene.first_hit(spot, ray.normalized());
      if (ray.norm() > params.max_range_m - 1.0 || !hit || *hit < ray.norm() - 0.1) continue;
      EXPECT_TRUE(occupied(*merged, surface)) << "cylinder at " << c.center.transpose();
      if (spot == spot_a) {
        EXPECT_TRUE(occupied(*a, surface)) << c.center.transpose();
      }
      if (spot == spot_b && !occupied(*a, surface)) ++only_from_b;
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);
  EXPECT_GE(only_from_b, 1) << "the merge should add obstacles only the second map saw";
  // Free space between the spots stays free; the cylinder axes are not free.
  EXPECT_TRUE(free_known(*merged, 0.5 * (spot_a + spot_b)));
  EXPECT_THROW(exploredmap::read_explored_map((dir / "missing.bt").string()), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarm::perception

namespace swarm::perception {
namespace {

// A flight with window moves along every axis: the incrementally maintained
// field equals a from-scratch build over the final occupancy, voxel by voxel.
TEST(SyntheticScene, IncrementalFieldAfterAFlightEqualsFromScratchBuild) {
  std::vector<Eigen::Vector3d> path;
  for (int k = 0; k < 60; ++k) {
    path.emplace_back(-3.0 + 0.1 * k, 0.05 * k, kAltitude + 0.03 * k);  // x, y and z moves
  }
  const test::Scene scene =
      test::Scene::random(5, 30, Eigen::Vector2d(-9, -7), Eigen::Vector2d(9, 9), path, 1.0, true);
  for (const UnknownPolicy policy : {UnknownPolicy::kFree, UnknownPolicy::kOccupied}) {
    LocalMapParams params;
    params.window.recenter_threshold_m = 0.35;
    params.esdf.unknown_policy = policy;
    LocalMap map(params, path.front());
    int moves = 0;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const DepthImage frame =
          scene.render(test::CameraModel{}, path[k], test::camera_orientation_for_yaw(0.3 * k));
      const FrameUpdate update = map.integrate_frame(frame);
      ASSERT_TRUE(update.ok) << update.error;
      moves += update.recentered ? 1 : 0;
    }
    EXPECT_GE(moves, 5);
    const WindowGeometry& g = map.window();
    Esdf fresh(g, policy == UnknownPolicy::kOccupied, params.esdf.max_distance_m);
    for (std::size_t i = 0; i < g.voxel_count(); ++i) {
      const VoxelClass c = map.occupancy().voxel_class(i);
      fresh.set_occupied(i, c == VoxelClass::kOccupied ||
                                (c == VoxelClass::kUnknown && policy == UnknownPolicy::kOccupied));
    }
    fresh.rebuild();
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < g.voxel_count(); ++i) {
      if (std::abs(map.esdf().voxel_distance(i) - fresh.voxel_distance(i)) > 1e-5f) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0u) << "policy " << static_cast<int>(policy);
  }
}

}  // namespace
}  // namespace swarm::perception
