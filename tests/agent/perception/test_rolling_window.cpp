// Moving the window (whole and fractional cells, every axis, large jumps)
// keeps the field equal to a from-scratch build over the new window.
#include <gtest/gtest.h>

#include <limits>
#include <ostream>
#include <random>

#include "esdf_reference.hpp"
#include "swarm/perception/esdf.hpp"
#include "swarm/perception/local_map.hpp"

namespace swarm::perception {
namespace {

constexpr double kExactTolerance = 1e-5;  // [m], see test_esdf.cpp

// A fixed random world: voxel g is occupied with probability `density`,
// decided by a hash of (g, seed) so that any window sees the same world.
struct RandomWorld {
  double density;
  std::uint64_t seed;
  int max_z = std::numeric_limits<int>::max();  // nothing at or above this layer
  bool occupied(const Eigen::Vector3i& g) const {
    if (g.z() >= max_z) return false;
    std::uint64_t h = seed;
    for (int axis = 0; axis < 3; ++axis) {
      h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(g[axis])) + 0x9e3779b97f4a7c15ULL +
           (h << 6) + (h >> 2);
      // splitmix64 finaliser
      h ^= h >> 30;
      h *= 0xbf58476d1ce4e5b9ULL;
      h ^= h >> 27;
      h *= 0x94d049bb133111ebULL;
      h ^= h >> 31;
    }
    return static_cast<double>(h >> 11) * 0x1.0p-53 < density;
  }
};

Esdf build_fresh(const WindowGeometry& geometry, const RandomWorld& world,
                 double max_distance_m = 0.0) {
  Esdf esdf(geometry, false, max_distance_m);
  for (std::size_t i = 0; i < geometry.voxel_count(); ++i) {
    esdf.set_occupied(i, world.occupied(geometry.global_of_index(i)));
  }
  esdf.update();
  return esdf;
}

void expect_same_field(const Esdf& rolled, const Esdf& fresh, const std::string& context) {
  ASSERT_EQ(rolled.geometry().origin(), fresh.geometry().origin());
  std::size_t mismatches = 0;
  for (int x = 0; x < rolled.geometry().size().x(); ++x)
    for (int y = 0; y < rolled.geometry().size().y(); ++y)
      for (int z = 0; z < rolled.geometry().size().z(); ++z) {
        const float a = rolled.voxel_distance(rolled.geometry().index_local(x, y, z));
        const float b = fresh.voxel_distance(fresh.geometry().index_local(x, y, z));
        if (std::abs(a - b) > kExactTolerance && ++mismatches <= 5) {
          ADD_FAILURE() << context << ": local " << x << " " << y << " " << z << " rolled " << a
                        << " fresh " << b;
        }
      }
  EXPECT_EQ(mismatches, 0u) << context;
}

struct RollingCase {
  double max_distance_m;
  int max_z;  // world layers at or above this are empty (whole empty planes)
};

std::ostream& operator<<(std::ostream& os, const RollingCase& c) {
  return os << "max distance " << c.max_distance_m << " max z " << c.max_z;
}

class RollingEsdf : public ::testing::TestWithParam<RollingCase> {};

TEST_P(RollingEsdf, WholeCellShiftsMatchFromScratchBuild) {
  const double max_distance_m = GetParam().max_distance_m;
  const RandomWorld world{0.08, 99, GetParam().max_z};
  WindowGeometry geometry(0.1, Eigen::Vector3i(14, 12, 8));
  geometry.set_origin(Eigen::Vector3i(-7, -6, 0));
  Esdf rolled = build_fresh(geometry, world, max_distance_m);
  const std::vector<Eigen::Vector3i> shifts = {{1, 0, 0},   {0, -1, 0}, {0, 0, 1},  {3, 2, 0},
                                               {-2, 5, -1}, {13, 0, 0}, {0, 0, 7},  {1, 1, 1},
                                               {-40, 3, 2}, {2, 0, 0},  {-3, 0, 0}, {0, 0, 0}};
  for (const Eigen::Vector3i& shift : shifts) {
    const Eigen::Vector3i old_origin = rolled.geometry().origin();
    const Eigen::Vector3i new_origin = old_origin + shift;
    rolled.shift_to(new_origin, false);
    // The sensor sees the voxels that entered: set them from the world.
    WindowGeometry target = rolled.geometry();
    target.for_each_entering(old_origin, new_origin, [&](std::size_t i) {
      rolled.set_occupied(i, world.occupied(target.global_of_index(i)));
    });
    rolled.update();
    const std::string context = "shift " + std::to_string(shift.x()) + "," +
                                std::to_string(shift.y()) + "," + std::to_string(shift.z());
    expect_same_field(rolled, build_fresh(target, world, max_distance_m), context);
    // And the from-scratch build itself against brute force.
    const std::vector<double> reference = test::brute_force_sdf(rolled);
    for (std::size_t i = 0; i < reference.size(); ++i) {
      ASSERT_NEAR(rolled.voxel_distance(i), reference[i], kExactTolerance) << context;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, RollingEsdf,
                         ::testing::Values(RollingCase{0.0, std::numeric_limits<int>::max()},
                                           RollingCase{0.25, std::numeric_limits<int>::max()},
                                           RollingCase{0.0, 3}, RollingCase{0.25, 2}));

TEST(RollingEsdfPolicy, EnteringVoxelsTakeTheUnknownPolicy) {
  const RandomWorld world{0.1, 5};
  WindowGeometry geometry(0.1, Eigen::Vector3i(10, 10, 6));
  for (const bool unknown_occupied : {false, true}) {
    Esdf rolled = build_fresh(geometry, world);
    const Eigen::Vector3i old_origin = rolled.geometry().origin();
    const Eigen::Vector3i new_origin = old_origin + Eigen::Vector3i(2, -3, 1);
    rolled.shift_to(new_origin, unknown_occupied);
    rolled.update();
    // Reference: retained voxels from the world, entering ones per policy.
    Esdf fresh(rolled.geometry(), unknown_occupied);
    for (std::size_t i = 0; i < geometry.voxel_count(); ++i) {
      const Eigen::Vector3i g = rolled.geometry().global_of_index(i);
      const bool retained = ((g - old_origin).array() >= 0).all() &&
                            ((g - old_origin).array() < geometry.size().array()).all();
      const bool expected = retained ? world.occupied(g) : unknown_occupied;
      ASSERT_EQ(rolled.occupied(i), expected) << g.transpose();
      fresh.set_occupied(i, expected);
    }
    fresh.rebuild();
    expect_same_field(rolled, fresh, unknown_occupied ? "unknown occupied" : "unknown free");
  }
}

// Through the LocalMap: fractional moves snap to the grid; queries at any
// world point agree with a map built from scratch at the final window.
TEST(RollingLocalMap, FractionalMovesMatchFromScratchMap) {
  const RandomWorld world{0.02, 17};
  LocalMapParams params;
  params.window.resolution_m = 0.1;
  params.window.size_m = Eigen::Vector3d(2.0, 1.6, 1.2);
  params.window.recenter_threshold_m = 0.3;
  auto fill_from_world = [&](LocalMap& map, bool only_unknown) {
    const WindowGeometry& g = map.window();
    for (std::size_t i = 0; i < g.voxel_count(); ++i) {
      const Eigen::Vector3i v = g.global_of_index(i);
      const Eigen::Vector3d c = g.voxel_center(v);
      if (only_unknown && map.voxel_class(c) != VoxelClass::kUnknown) continue;
      map.set_voxel_class(c, world.occupied(v) ? VoxelClass::kOccupied : VoxelClass::kFree);
    }
  };
  LocalMap rolled(params, Eigen::Vector3d(0.0, 0.0, 1.0));
  fill_from_world(rolled, false);
  rolled.update_esdf();
  std::mt19937_64 rng(3);
  const double res = params.window.resolution_m;
  const std::vector<Eigen::Vector3d> moves = {{0.37 * res, 0.0, 0.0},
                                              {0.0, 0.5 * res, 0.0},
                                              {1.5 * res, -2.26 * res, 0.0},
                                              {0.0, 0.0, 0.8 * res},
                                              {-3.1 * res, 0.2 * res, -1.7 * res},
                                              {0.05 * res, 0.05 * res, 0.05 * res}};
  Eigen::Vector3d center(0.0, 0.0, 1.0);
  for (const Eigen::Vector3d& move : moves) {
    center += move;
    rolled.recenter(center);
    fill_from_world(rolled, true);  // the sensor sees what entered
    rolled.update_esdf();
    LocalMap fresh(params, center);
    fill_from_world(fresh, false);
    fresh.update_esdf();
    ASSERT_EQ(rolled.window().origin(), fresh.window().origin());
    std::uniform_real_distribution<double> ux(-0.9, 0.9), uy(-0.7, 0.7), uz(-0.5, 0.5);
    for (int k = 0; k < 500; ++k) {
      const Eigen::Vector3d p = center + Eigen::Vector3d(ux(rng), uy(rng), uz(rng));
      const DistanceSample a = rolled.distance_and_gradient(p);
      const DistanceSample b = fresh.distance_and_gradient(p);
      ASSERT_NEAR(a.distance, b.distance, kExactTolerance) << p.transpose();
      ASSERT_LT((a.gradient - b.gradient).norm(), 1e-4) << p.transpose();
    }
  }
}

TEST(RollingLocalMap, HysteresisRecentersOnlyBeyondTheThreshold) {
  LocalMapParams params;
  params.window.size_m = Eigen::Vector3d(4.0, 4.0, 2.0);
  params.window.recenter_threshold_m = 0.5;
  LocalMap map(params, Eigen::Vector3d::Zero());
  const Eigen::Vector3i origin = map.window().origin();
  EXPECT_FALSE(map.recenter_if_needed(Eigen::Vector3d(0.45, -0.45, 0.2)));
  EXPECT_EQ(map.window().origin(), origin);
  EXPECT_TRUE(map.recenter_if_needed(Eigen::Vector3d(0.62, 0.0, 0.0)));
  EXPECT_NEAR((map.window().center() - Eigen::Vector3d(0.6, 0.0, 0.0)).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace swarm::perception
