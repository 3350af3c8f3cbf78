// Issue 5 acceptance in simworld's paper world (noise off): a UAV looks
// around among the 110 cylinders; simworld renders its depth frames; the
// local map integrates them. At 1,000 random free points within sensor range
// whose nearest surface was seen, the ESDF distance matches the analytic
// distance to the nearest cylinder or the ground within 1.5 x resolution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "swarm/perception/local_map.hpp"
#include "swarm/simworld/simulation.hpp"

namespace swarm {
namespace {

// Seed of the random query points.
constexpr uint64_t kPointSeed = 20261212;
constexpr double kAltitude = 2.5;  // m, the paper scenario's cruise altitude
constexpr int kHeadings = 16;      // looking around: one frame every 22.5 deg

struct Surface {
  double distance;
  Eigen::Vector3d point;
};

// Exact distance from p (outside every obstacle) to the nearest cylinder
// surface (side or top) or the ground, and that surface point.
Surface nearest_surface(const world::WorldSpec& w, const Eigen::Vector3d& p) {
  Surface best{p.z() - w.ground_height_m, Eigen::Vector3d(p.x(), p.y(), w.ground_height_m)};
  for (const world::Cylinder& c : w.cylinders) {
    const Eigen::Vector2d d(p.x() - c.x, p.y() - c.y);
    const double r = d.norm();
    const Eigen::Vector2d dir = r > 1e-12 ? Eigen::Vector2d(d / r) : Eigen::Vector2d(1, 0);
    // Closest point of the solid cylinder, clamped radially and vertically.
    const Eigen::Vector2d xy = Eigen::Vector2d(c.x, c.y) + dir * std::min(r, c.radius);
    const double z = std::clamp(p.z(), c.base_z, c.top_z());
    const Eigen::Vector3d q(xy.x(), xy.y(), z);
    const double dist = (p - q).norm();
    if (dist < best.distance) best = {dist, q};
  }
  return best;
}

bool inside_obstacle(const world::WorldSpec& w, const Eigen::Vector3d& p) {
  if (p.z() <= w.ground_height_m) return true;
  for (const world::Cylinder& c : w.cylinders) {
    if (std::hypot(p.x() - c.x, p.y() - c.y) <= c.radius && p.z() >= c.base_z &&
        p.z() <= c.top_z()) {
      return true;
    }
  }
  return false;
}

// Whether `q` was observed in `f`: inside the image, within range, and not
// behind the surface the pixel saw (depth 0 = nothing within range). With a
// surface normal, also not at a grazing angle: a stereo camera (like the
// map's log-odds update, where neighbouring rays carve the edge free) does
// not measure a surface seen edge-on.
constexpr double kMinIncidenceCos = 0.5;  // at most 60 deg from the normal
bool seen_in(const DepthImage& f, const Eigen::Vector3d& q, double max_range, double tol,
             const Eigen::Vector3d* normal = nullptr) {
  if (normal) {
    const Eigen::Vector3d to_camera = (f.camera_position - q).normalized();
    if (to_camera.dot(*normal) < kMinIncidenceCos) return false;
  }
  const Eigen::Vector3d c = f.camera_orientation.conjugate() * (q - f.camera_position);
  if (c.z() <= 0.2 || c.z() > max_range) return false;
  const int u = static_cast<int>(std::lround(f.fx * c.x() / c.z() + f.cx));
  const int v = static_cast<int>(std::lround(f.fy * c.y() / c.z() + f.cy));
  if (u < 0 || v < 0 || u >= f.width || v >= f.height) return false;
  const uint16_t d = f.depth_mm[static_cast<std::size_t>(v) * f.width + u];
  return d == 0 || d * 1e-3 >= c.z() - tol;
}

TEST(PaperWorldEsdf, MatchesAnalyticDistanceAfterLookingAround) {
  const world::WorldSpec world =
      world::WorldSpec::load_file(SWARM_SOURCE_DIR "/config/worlds/paper_forest.yaml");
  ASSERT_EQ(world.cylinders.size(), 110u);
  // A viewpoint in the middle of the forest, at least 1 m from every trunk.
  Eigen::Vector3d centre(30.0, 12.5, kAltitude);
  double best_clearance = -1.0;
  for (double x = 25.0; x <= 35.0; x += 0.5) {
    for (double y = 9.0; y <= 16.0; y += 0.5) {
      const Eigen::Vector3d p(x, y, kAltitude);
      double clear = 1e9;
      for (const auto& c : world.cylinders)
        clear = std::min(clear, std::hypot(x - c.x, y - c.y) - c.radius);
      if (clear > best_clearance) best_clearance = clear, centre = p;
    }
  }
  ASSERT_GE(best_clearance, 1.0);

  simworld::SimulationParams sim_params;  // depth noise off by default
  ASSERT_FALSE(sim_params.camera.noise_enabled);
  simworld::Simulation sim(
      sim_params, world,
      vehicle::VehicleParams::load_file(SWARM_SOURCE_DIR "/config/vehicles/hummingbird.yaml"),
      {simworld::Spawn{1, centre, 0.0}});
  perception::LocalMapParams params;  // 10 x 10 x 4 m at 0.1 m
  params.esdf.max_distance_m = 0.0;   // compare unsaturated distances
  perception::LocalMap map(params, centre);
  std::vector<DepthImage> frames;
  for (int k = 0; k < kHeadings; ++k) {
    simworld::UavState s = sim.truth(1);
    s.position = centre;
    s.velocity.setZero();
    s.orientation =
        Eigen::AngleAxisd(2.0 * std::numbers::pi * k / kHeadings, Eigen::Vector3d::UnitZ());
    ASSERT_TRUE(sim.set_state(1, s));
    frames.push_back(sim.render_depth(1));
    const perception::FrameUpdate u = map.integrate_frame(frames.back());
    ASSERT_TRUE(u.ok) << u.error;
  }

  const double res = params.window.resolution_m;
  const double range = params.integration.max_range_m;
  const Eigen::Vector3d lo = map.window().min_corner(), hi = map.window().max_corner();
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(2 * res);
  std::mt19937_64 rng(kPointSeed);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()),
      uz(std::max(lo.z(), world.ground_height_m + 0.3), hi.z());
  int accepted = 0, attempts = 0, near = 0;
  double max_error = 0.0, sum_error = 0.0;
  while (accepted < 1000 && attempts++ < 400000) {
    const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    if ((p - centre).norm() > range || inside_obstacle(world, p)) continue;
    if (map.voxel_class(p) != perception::VoxelClass::kFree) continue;
    const Surface s = nearest_surface(world, p);
    if (((s.point - lo).array() < margin.array()).any() ||
        ((hi - s.point).array() < margin.array()).any()) {
      continue;
    }
    bool p_seen = false, q_seen = false;
    const Eigen::Vector3d normal = (p - s.point).normalized();  // p - q is along the normal
    for (const auto& f : frames) {
      p_seen = p_seen || seen_in(f, p, range, 0.0);
      q_seen = q_seen || seen_in(f, s.point, range - res, 0.02, &normal);
    }
    if (!p_seen || !q_seen) continue;
    const double error = std::abs(map.distance(p) - s.distance);
    EXPECT_LE(error, 1.5 * res) << "at " << p.transpose() << ": analytic " << s.distance
                                << ", esdf " << map.distance(p);
    max_error = std::max(max_error, error);
    sum_error += error;
    near += s.distance < 1.0 ? 1 : 0;
    ++accepted;
  }
  ASSERT_EQ(accepted, 1000) << "too few observed free points";
  EXPECT_GE(near, 200) << "the sample must probe the field near surfaces";
  std::printf(
      "paper world: %d points (%d within 1 m of a surface), mean error %.4f m, max %.4f m\n",
      accepted, near, sum_error / accepted, max_error);
}

}  // namespace
}  // namespace swarm
