// Depth camera against an independent reference: sphere tracing of exact
// signed distance functions written here, not the renderer's closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sim_test_helpers.hpp"
#include "swarm/simworld/depth_renderer.hpp"
#include "swarm/simworld/obstacle_map.hpp"

namespace swarm::simworld {
namespace {

using Sdf = std::function<double(const Eigen::Vector3d&)>;

double sdf_cylinder(const Eigen::Vector3d& p, const world::Cylinder& c) {
  const double radial = std::hypot(p.x() - c.x, p.y() - c.y) - c.radius;
  const double vertical = std::max(c.base_z - p.z(), p.z() - c.top_z());
  return std::min(std::max(radial, vertical), 0.0) +
         std::hypot(std::max(radial, 0.0), std::max(vertical, 0.0));
}

double sdf_box(const Eigen::Vector3d& p, const world::Box& b) {
  const Eigen::Vector3d centre = 0.5 * (b.min + b.max);
  const Eigen::Vector3d half = 0.5 * (b.max - b.min);
  const Eigen::Vector3d q = (p - centre).cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Optical-axis depth of the first surface along the pixel's ray, or infinity.
double traced_depth(const DepthImage& f, int u, int v, const Sdf& sdf) {
  const Eigen::Vector3d ray_optical((u - f.cx) / f.fx, (v - f.cy) / f.fy, 1.0);
  const Eigen::Vector3d dir = (f.camera_orientation * ray_optical).normalized();
  const double cos_axis = ray_optical.normalized().z();
  double t = 0.0;
  for (int i = 0; i < 100000 && t < 50.0; ++i) {
    const double s = sdf(f.camera_position + t * dir);
    if (s < 1e-10) return t * cos_axis;
    t += s;
  }
  return std::numeric_limits<double>::infinity();
}

struct Comparison {
  int compared = 0;       // valid pixels checked against the reference
  int on_object = 0;      // of which on the object (not the ground)
  int missing_valid = 0;  // reference in range but pixel invalid
  double worst_mm = 0.0;
};

Comparison compare(const DepthImage& f, const CameraParams& cam, const Sdf& scene,
                   const Sdf& object) {
  Comparison c;
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const double ref = traced_depth(f, u, v, scene);
      const uint16_t mm = f.depth_mm[static_cast<std::size_t>(v * f.width + u)];
      const bool ref_valid = ref >= cam.min_range_m && ref <= cam.max_range_m;
      if (mm == 0) {
        if (ref_valid) ++c.missing_valid;
        continue;
      }
      ++c.compared;
      c.worst_mm = std::max(c.worst_mm, std::abs(mm - 1000.0 * ref));
      if (traced_depth(f, u, v, object) <= ref + 1e-9) ++c.on_object;
    }
  }
  return c;
}

DepthImage render(const world::WorldSpec& world, const CameraParams& cam,
                  const Eigen::Vector3d& position, const Eigen::Quaterniond& body, double pitch,
                  std::vector<Sphere> spheres = {}) {
  DepthRenderer renderer(cam, world);
  SeededRandom noise(1);
  DepthImage f;
  renderer.render(position, body * DepthRenderer::optical_to_body(pitch), spheres, noise, f);
  return f;
}

TEST(Depth, CylinderPixelsEqualTracedDistanceWithinOneMillimetre) {
  world::WorldSpec world = test::empty_world();
  const world::Cylinder cyl{4.0, 0.3, 0.6, 0.0, 2.5};
  world.cylinders.push_back(cyl);
  const CameraParams cam;
  const Sdf object = [&](const Eigen::Vector3d& p) { return sdf_cylinder(p, cyl); };
  const Sdf scene = [&](const Eigen::Vector3d& p) { return std::min(object(p), p.z()); };
  struct Pose {
    Eigen::Vector3d position;
    Eigen::Quaterniond body;
    double pitch;
  };
  const Pose poses[] = {
      {{0.0, 0.0, 1.5}, Eigen::Quaterniond::Identity(), 0.0},
      // Above the top: sees the cap; body yawed and rolled, camera pitched.
      {{1.0, -0.5, 4.0},
       Eigen::Quaterniond(Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())),
       0.6},
      // Close: the cylinder spans beyond the image and partly behind the camera.
      {{3.6, -0.6, 1.0}, Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ())), 0.0},
  };
  for (const Pose& pose : poses) {
    const DepthImage f = render(world, cam, pose.position, pose.body, pose.pitch);
    ASSERT_EQ(f.width, 160);
    ASSERT_EQ(f.height, 120);
    EXPECT_DOUBLE_EQ(f.fx, 80.0);  // 90 deg HFOV over 160 px
    const Comparison c = compare(f, cam, scene, object);
    EXPECT_GT(c.on_object, 300) << "the cylinder must be in view";
    EXPECT_LE(c.worst_mm, 1.0);
    EXPECT_EQ(c.missing_valid, 0);
  }
}

TEST(Depth, BoxPixelsEqualTracedDistanceWithinOneMillimetre) {
  world::WorldSpec world = test::empty_world();
  const world::Box box{{3.0, -1.0, 0.0}, {4.5, 1.2, 2.0}};
  world.boxes.push_back(box);
  const CameraParams cam;
  const Sdf object = [&](const Eigen::Vector3d& p) { return sdf_box(p, box); };
  const Sdf scene = [&](const Eigen::Vector3d& p) { return std::min(object(p), p.z()); };
  const Eigen::Quaterniond body(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(-0.15, Eigen::Vector3d::UnitX()));
  for (const Eigen::Vector3d& position :
       {Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(1.0, 1.5, 3.0)}) {
    const DepthImage f = render(world, cam, position, body, 0.3);
    const Comparison c = compare(f, cam, scene, object);
    EXPECT_GT(c.on_object, 300);
    EXPECT_LE(c.worst_mm, 1.0);
    EXPECT_EQ(c.missing_valid, 0);
  }
}

TEST(Depth, OtherUavsAppearAsSpheres) {
  const world::WorldSpec world = test::empty_world();
  const CameraParams cam;
  const Sphere uav{{2.0, 0.2, 1.4}, 0.3};
  const Sdf object = [&](const Eigen::Vector3d& p) { return (p - uav.center).norm() - uav.radius; };
  const Sdf scene = [&](const Eigen::Vector3d& p) { return std::min(object(p), p.z()); };
  const DepthImage f =
      render(world, cam, {0.0, 0.0, 1.5}, Eigen::Quaterniond::Identity(), 0.0, {uav});
  const Comparison c = compare(f, cam, scene, object);
  EXPECT_GT(c.on_object, 200);
  EXPECT_LE(c.worst_mm, 1.0);
  EXPECT_EQ(c.missing_valid, 0);
}

// A wall square to the optical axis has the same depth at every pixel.
std::vector<uint16_t> wall_pixels(double distance, const CameraParams& cam) {
  world::WorldSpec world = test::empty_world();
  world.ground_height_m = -100.0;
  world.bounds_min.z() = -100.0;
  world.boxes.push_back({{distance, -100.0, -50.0}, {distance + 1.0, 100.0, 50.0}});
  return render(world, cam, {0.0, 0.0, 0.0}, Eigen::Quaterniond::Identity(), 0.0).depth_mm;
}

TEST(Depth, StereoNoiseStandardDeviationMatchesSigmaOfZ) {
  CameraParams cam;
  cam.noise_enabled = true;
  for (double z : {2.0, 3.0, 6.0}) {
    const std::vector<uint16_t> mm = wall_pixels(z, cam);
    double sum = 0.0;
    double sum_sq = 0.0;
    for (uint16_t d : mm) {
      ASSERT_GT(d, 0);
      sum += d / 1000.0;
      sum_sq += (d / 1000.0) * (d / 1000.0);
    }
    const double n = static_cast<double>(mm.size());
    const double mean = sum / n;
    const double stddev = std::sqrt(sum_sq / n - mean * mean);
    // sigma(z) = z^2 * 0.08 px / (320 px * 0.05 m), computed by hand here.
    const double sigma = z * z * 0.08 / (320.0 * 0.05);
    EXPECT_NEAR(stddev / sigma, 1.0, 0.10) << "z=" << z;
    EXPECT_NEAR(mean, z, 4.0 * sigma / std::sqrt(n)) << "z=" << z;
  }
}

TEST(Depth, OutOfRangePixelsAreZero) {
  const CameraParams cam;
  for (double beyond : {10.2, 15.0}) {
    for (uint16_t d : wall_pixels(beyond, cam)) ASSERT_EQ(d, 0) << beyond;
  }
  for (uint16_t d : wall_pixels(0.15, cam)) ASSERT_EQ(d, 0);  // nearer than 0.2 m
  for (uint16_t d : wall_pixels(9.9, cam)) ASSERT_EQ(d, 9900);
  // Looking up into an empty sky: the upper half has no return at all.
  const DepthImage sky =
      render(test::empty_world(), cam, {0.0, 0.0, 1.0}, Eigen::Quaterniond::Identity(), -0.3);
  for (int v = 0; v < sky.height / 2; ++v) {
    for (int u = 0; u < sky.width; ++u)
      ASSERT_EQ(sky.depth_mm[static_cast<std::size_t>(v * sky.width + u)], 0);
  }
}

// Through the Simulation: the frame's pose and intrinsics back-project every
// valid pixel onto a real surface (what the perception stack relies on).
TEST(Depth, SimulationFramesBackProjectOntoSurfaces) {
  world::WorldSpec world = test::empty_world();
  world.cylinders.push_back({3.0, 0.5, 0.5, 0.0, 6.0});
  SimulationParams params;
  params.camera.pitch_rad = 0.2;
  Simulation sim(params, world, {}, {{7, {0.0, 0.0, 1.5}, 0.1}, {8, {2.0, -0.8, 1.4}, 0.0}});
  ASSERT_TRUE(sim.set_state(7, test::hovering_at(sim.vehicle(), {0.0, 0.0, 1.5})));
  ASSERT_TRUE(sim.depth_due(7));
  const DepthImage f = sim.render_depth(7);
  EXPECT_FALSE(sim.depth_due(7));
  ObstacleMap obstacles(world, 1.0);
  int on_cylinder = 0;
  int on_uav = 0;
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const uint16_t mm = f.depth_mm[static_cast<std::size_t>(v * f.width + u)];
      if (mm == 0) continue;
      const double z = mm / 1000.0;
      const Eigen::Vector3d p_optical((u - f.cx) / f.fx * z, (v - f.cy) / f.fy * z, z);
      const Eigen::Vector3d p = f.camera_position + f.camera_orientation * p_optical;
      const double d_cyl = std::abs(obstacles.distance(0, p));
      const double d_uav = std::abs((p - sim.truth(8).position).norm() - 0.3);
      const double d = std::min({d_cyl, d_uav, std::abs(p.z())});
      ASSERT_LT(d, 2e-3) << "pixel " << u << "," << v;
      on_cylinder += d == d_cyl ? 1 : 0;
      on_uav += d == d_uav ? 1 : 0;
    }
  }
  EXPECT_GT(on_cylinder, 300);
  EXPECT_GT(on_uav, 100);
  // The next frame is due one camera period (1/15 s) later.
  int ticks = 0;
  while (!sim.depth_due(7)) {
    sim.step();
    ++ticks;
  }
  EXPECT_EQ(ticks, 7);  // ceil(100 Hz / 15 Hz)
}

}  // namespace
}  // namespace swarm::simworld
