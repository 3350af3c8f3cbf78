// The incremental ESDF against brute force, analytic fields and finite
// differences of its own interpolant.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <random>

#include "esdf_reference.hpp"
#include "swarm/perception/esdf.hpp"

namespace swarm::perception {
namespace {

// Float storage of sqrt(integer) * resolution: distinct exact distances differ
// by far more than this, so agreement within it means the same integer.
constexpr double kExactTolerance = 1e-5;  // [m]

struct GridCase {
  Eigen::Vector3i size;
  Eigen::Vector3i origin;
  double density;
  double resolution;
  std::uint64_t seed;
  double max_distance_m = 0.0;  // 0: no saturation
};

std::ostream& operator<<(std::ostream& os, const GridCase& c) {
  return os << "size " << c.size.transpose() << " origin " << c.origin.transpose() << " density "
            << c.density << " res " << c.resolution << " seed " << c.seed << " max distance "
            << c.max_distance_m;
}

WindowGeometry make_geometry(const GridCase& c) {
  WindowGeometry g(c.resolution, c.size);
  g.set_origin(c.origin);
  return g;
}

void fill_random(Esdf& esdf, double density, std::mt19937_64& rng) {
  std::bernoulli_distribution occupied(density);
  for (std::size_t i = 0; i < esdf.geometry().voxel_count(); ++i)
    esdf.set_occupied(i, occupied(rng));
}

void expect_matches_brute_force(const Esdf& esdf, const std::string& context) {
  const std::vector<double> reference = test::brute_force_sdf(esdf);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    if (std::abs(esdf.voxel_distance(i) - reference[i]) > kExactTolerance) {
      if (++mismatches <= 5) {
        ADD_FAILURE() << context << ": voxel " << esdf.geometry().global_of_index(i).transpose()
                      << " esdf " << esdf.voxel_distance(i) << " brute force " << reference[i];
      }
    }
  }
  EXPECT_EQ(mismatches, 0u) << context;
}

class EsdfRandomGrid : public ::testing::TestWithParam<GridCase> {};

TEST_P(EsdfRandomGrid, EqualsBruteForceAtEveryVoxelCentre) {
  const GridCase c = GetParam();
  std::mt19937_64 rng(c.seed);
  Esdf esdf(make_geometry(c), false, c.max_distance_m);
  fill_random(esdf, c.density, rng);
  esdf.update();
  expect_matches_brute_force(esdf, "initial build");
}

TEST_P(EsdfRandomGrid, IncrementalFlipsStayExact) {
  const GridCase c = GetParam();
  std::mt19937_64 rng(c.seed + 7);
  Esdf esdf(make_geometry(c), false, c.max_distance_m);
  fill_random(esdf, c.density, rng);
  esdf.update();
  std::uniform_int_distribution<std::size_t> voxel(0, esdf.geometry().voxel_count() - 1);
  for (const int flips : {1, 3, 20, 200}) {
    for (int k = 0; k < flips; ++k) {
      const std::size_t i = voxel(rng);
      esdf.set_occupied(i, !esdf.occupied(i));
    }
    esdf.update();
    expect_matches_brute_force(esdf, "after " + std::to_string(flips) + " flips");
  }
}

INSTANTIATE_TEST_SUITE_P(Grids, EsdfRandomGrid,
                         ::testing::Values(GridCase{{12, 9, 7}, {0, 0, 0}, 0.05, 0.1, 1},
                                           GridCase{{12, 9, 7}, {-5, 3, -2}, 0.3, 0.1, 2},
                                           GridCase{{10, 10, 10}, {101, -47, 13}, 0.6, 0.25, 3},
                                           GridCase{{16, 5, 11}, {-3, -3, -3}, 0.01, 0.1, 4},
                                           GridCase{{7, 13, 2}, {2, 1, 0}, 0.95, 0.05, 5},
                                           GridCase{{9, 9, 9}, {0, 0, 0}, 0.0, 0.1, 6},
                                           GridCase{{20, 14, 9}, {-4, 2, 0}, 0.02, 0.1, 7, 0.35},
                                           GridCase{{20, 14, 9}, {0, 0, 0}, 0.3, 0.1, 8, 0.2},
                                           GridCase{{12, 12, 12}, {0, 0, 0}, 0.004, 0.1, 9, 0.5}));

TEST(Esdf, EmptyAndFullWindowsSaturate) {
  WindowGeometry g(0.1, Eigen::Vector3i(6, 5, 4));
  Esdf free_esdf(g, false);
  Esdf full_esdf(g, true);
  Esdf saturated(g, false, 0.25);
  Esdf beyond_diagonal(g, false, 5.0);
  EXPECT_NEAR(free_esdf.saturation_distance(), std::sqrt(36.0 + 25 + 16) * 0.1, 1e-6);
  EXPECT_NEAR(saturated.saturation_distance(), 0.25, 1e-6);
  EXPECT_NEAR(beyond_diagonal.saturation_distance(), free_esdf.saturation_distance(), 1e-6);
  for (std::size_t i = 0; i < g.voxel_count(); ++i) {
    EXPECT_FLOAT_EQ(free_esdf.voxel_distance(i), free_esdf.saturation_distance());
    EXPECT_FLOAT_EQ(full_esdf.voxel_distance(i), -full_esdf.saturation_distance());
  }
  // A single obstacle: exact up to 0.25 m (2.5 cells: squared cells <= 6), then flat.
  saturated.set_occupied(g.index(Eigen::Vector3i(0, 0, 0)), true);
  saturated.update();
  EXPECT_NEAR(saturated.voxel_distance(g.index(Eigen::Vector3i(2, 1, 0))), std::sqrt(5.0) * 0.1,
              1e-6);
  EXPECT_NEAR(saturated.voxel_distance(g.index(Eigen::Vector3i(2, 1, 1))), std::sqrt(6.0) * 0.1,
              1e-6);
  EXPECT_NEAR(saturated.voxel_distance(g.index(Eigen::Vector3i(2, 2, 0))), 0.25, 1e-6);
  EXPECT_NEAR(saturated.voxel_distance(g.index(Eigen::Vector3i(5, 4, 3))), 0.25, 1e-6);
}

// A solid axis-aligned box: outside, the distance to the nearest box voxel
// centre; inside, minus the distance to the nearest face-adjacent free centre.
TEST(Esdf, SignedDistanceOfSolidBoxIsAnalytic) {
  const double res = 0.1;
  WindowGeometry g(res, Eigen::Vector3i(30, 28, 26));
  g.set_origin(Eigen::Vector3i(-15, -14, -3));
  Esdf esdf(g, false);
  const Eigen::Vector3i lo(-6, -4, 3), hi(5, 7, 14);  // inclusive, global
  auto inside = [&](const Eigen::Vector3i& v) {
    return (v.array() >= lo.array()).all() && (v.array() <= hi.array()).all();
  };
  for (std::size_t i = 0; i < g.voxel_count(); ++i)
    esdf.set_occupied(i, inside(g.global_of_index(i)));
  esdf.update();
  double deepest = 0.0;
  for (std::size_t i = 0; i < g.voxel_count(); ++i) {
    const Eigen::Vector3i v = g.global_of_index(i);
    double expected;
    if (inside(v)) {
      const Eigen::Vector3i to_lo = v - lo + Eigen::Vector3i::Ones();
      const Eigen::Vector3i to_hi = hi - v + Eigen::Vector3i::Ones();
      expected = -res * std::min(to_lo.minCoeff(), to_hi.minCoeff());
      deepest = std::min(deepest, expected);
    } else {
      const Eigen::Vector3i nearest = v.cwiseMax(lo).cwiseMin(hi);
      expected = res * (v - nearest).cast<double>().norm();
    }
    ASSERT_NEAR(esdf.voxel_distance(i), expected, kExactTolerance) << v.transpose();
  }
  EXPECT_NEAR(deepest, -0.6, 1e-9);  // the box is 12 voxels thick at its thinnest
}

TEST(Esdf, InterpolationReproducesVoxelValuesAndIsContinuousAcrossTheSurface) {
  WindowGeometry g(0.2, Eigen::Vector3i(10, 10, 10));
  g.set_origin(Eigen::Vector3i(-5, -5, -5));
  Esdf esdf(g, false);
  for (int x = 0; x < 10; ++x)
    for (int y = 0; y < 10; ++y) esdf.set_occupied(g.index(Eigen::Vector3i(x - 5, y - 5, 0)), true);
  esdf.update();
  for (std::size_t i = 0; i < g.voxel_count(); ++i) {
    const Eigen::Vector3d c = g.voxel_center(g.global_of_index(i));
    EXPECT_NEAR(esdf.distance(c), esdf.voxel_distance(i), 1e-9);
  }
  // The slab of occupied voxels is z in [0, 0.2): value -0.2 at its centre
  // layer, +0.2 one layer up, so zero on the face z = 0.2 between them.
  EXPECT_NEAR(esdf.distance(Eigen::Vector3d(0.33, -0.41, 0.2)), 0.0, 1e-6);
  EXPECT_NEAR(esdf.distance(Eigen::Vector3d(0.33, -0.41, 0.5)), 0.4, 1e-6);  // float storage
}

// The gradient is the exact derivative of the trilinear interpolant: compare
// with central differences whose step stays inside one cell.
TEST(Esdf, GradientMatchesFiniteDifferencesOfTheInterpolant) {
  const double res = 0.1;
  WindowGeometry g(res, Eigen::Vector3i(40, 40, 20));
  g.set_origin(Eigen::Vector3i(-20, -20, 0));
  Esdf esdf(g, false);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::size_t> voxel(0, g.voxel_count() - 1);
  for (int k = 0; k < 12; ++k) esdf.set_occupied(voxel(rng), true);
  esdf.update();
  std::uniform_real_distribution<double> ux(-1.95, 1.95), uz(0.05, 1.95);
  const double h = 1e-4 * res;
  int checked = 0;
  while (checked < 2000) {
    const Eigen::Vector3d p(ux(rng), ux(rng), uz(rng));
    // Keep the finite-difference stencil inside one interpolation cell.
    const Eigen::Vector3d frac = (p / res - Eigen::Vector3d::Constant(0.5)).array() -
                                 (p / res - Eigen::Vector3d::Constant(0.5)).array().floor();
    if ((frac.array() < 0.01).any() || (frac.array() > 0.99).any()) continue;
    const DistanceSample s = esdf.distance_and_gradient(p);
    ASSERT_TRUE(s.in_window);
    ASSERT_NEAR(s.distance, esdf.distance(p), 1e-12);
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Vector3d step = Eigen::Vector3d::Zero();
      step[axis] = h;
      const double fd = (esdf.distance(p + step) - esdf.distance(p - step)) / (2 * h);
      ASSERT_NEAR(s.gradient[axis], fd, 1e-6) << "axis " << axis << " at " << p.transpose();
    }
    ++checked;
  }
}

// Away from the medial axes of a single obstacle the gradient is a unit
// vector pointing away from it.
TEST(Esdf, GradientPointsAwayFromASingleObstacle) {
  const double res = 0.1;
  WindowGeometry g(res, Eigen::Vector3i(41, 41, 41));
  g.set_origin(Eigen::Vector3i(-20, -20, -20));
  Esdf esdf(g, false);
  esdf.set_occupied(g.index(Eigen::Vector3i(0, 0, 0)), true);
  esdf.update();
  const Eigen::Vector3d obstacle = g.voxel_center(Eigen::Vector3i(0, 0, 0));
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1.9, 1.9);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::Vector3d away = p - obstacle;
    if (away.norm() < 0.5) continue;
    const DistanceSample s = esdf.distance_and_gradient(p);
    EXPECT_NEAR(s.distance, away.norm(), 0.5 * res) << p.transpose();
    EXPECT_GT(s.gradient.normalized().dot(away.normalized()), 0.98) << p.transpose();
    EXPECT_NEAR(s.gradient.norm(), 1.0, 0.06) << p.transpose();
  }
}

TEST(Esdf, OutsideTheWindowTheFieldIsClampedToTheNearestWindowPoint) {
  const double res = 0.1;
  WindowGeometry g(res, Eigen::Vector3i(20, 20, 10));
  Esdf esdf(g, false);
  esdf.set_occupied(g.index(Eigen::Vector3i(3, 4, 5)), true);
  esdf.update();
  const Eigen::Vector3d inside(0.83, 0.37, 0.52);
  const Eigen::Vector3d outside(0.83, 7.5, 0.52);   // beyond y = 2 m
  const Eigen::Vector3d clamped(0.83, 1.95, 0.52);  // last voxel centre on y
  const DistanceSample s_in = esdf.distance_and_gradient(inside);
  const DistanceSample s_out = esdf.distance_and_gradient(outside);
  const DistanceSample s_clamped = esdf.distance_and_gradient(clamped);
  EXPECT_TRUE(s_in.in_window);
  EXPECT_FALSE(s_out.in_window);
  EXPECT_NEAR(s_out.distance, s_clamped.distance, 1e-12);
  EXPECT_EQ(s_out.gradient.y(), 0.0);
  EXPECT_NEAR(s_out.gradient.x(), s_clamped.gradient.x(), 1e-12);
  EXPECT_NEAR(s_out.gradient.z(), s_clamped.gradient.z(), 1e-12);
  const Eigen::Vector3d nan_point(std::nan(""), 0.5, 0.5);
  EXPECT_TRUE(std::isfinite(esdf.distance(nan_point)));
}

}  // namespace
}  // namespace swarm::perception
