// Coverage raster (DESIGN.md coverage efficiency): cell counts worked out by
// hand on coarse grids, areas against the analytic area of a swept disc.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "swarm/metrics/coverage_raster.hpp"

namespace swarm::metrics {
namespace {

TEST(CoverageRaster, DiscCoversTheCellCentresWithinItsRadius) {
  // 1 m cells; centres at (i + 0.5, j + 0.5). A unit disc at (2.5, 2.5)
  // holds its own centre and the 4 edge neighbours (distance 1), not the
  // diagonal ones (distance 1.41).
  CoverageRaster r({0.0, 0.0}, {5.0, 5.0}, 1.0);
  EXPECT_EQ(r.width(), 5);
  EXPECT_EQ(r.height(), 5);
  r.stamp_disc({2.5, 2.5}, 1.0);
  EXPECT_EQ(r.covered_cells(), 5u);
  EXPECT_TRUE(r.covered(2, 2));
  EXPECT_TRUE(r.covered(1, 2));
  EXPECT_TRUE(r.covered(2, 3));
  EXPECT_FALSE(r.covered(1, 1));
  EXPECT_DOUBLE_EQ(r.covered_area_m2(), 5.0);
}

TEST(CoverageRaster, StampsAreClippedAtTheBorder) {
  CoverageRaster r({0.0, 0.0}, {3.0, 3.0}, 1.0);
  r.stamp_disc({0.5, 0.5}, 1.0);  // centre + right + up; left and down are outside
  EXPECT_EQ(r.covered_cells(), 3u);
  r.stamp_disc({-10.0, -10.0}, 1.0);  // entirely outside: nothing
  EXPECT_EQ(r.covered_cells(), 3u);
}

TEST(CoverageRaster, EfficiencyOfAHalfOffsetPath) {
  // Reference: one row of 10 cells (segment along y = 1.5, radius 0.5).
  // Flown: the first half on that row, the second half one row up.
  const Eigen::Vector2d lo(0.0, 0.0), hi(10.0, 4.0);
  CoverageRaster reference(lo, hi, 1.0), flown(lo, hi, 1.0);
  reference.stamp_capsule({0.5, 1.5}, {9.5, 1.5}, 0.5);
  flown.stamp_capsule({0.5, 1.5}, {4.5, 1.5}, 0.5);
  flown.stamp_capsule({5.5, 2.5}, {9.5, 2.5}, 0.5);
  EXPECT_EQ(reference.covered_cells(), 10u);
  EXPECT_EQ(flown.covered_cells(), 10u);
  EXPECT_EQ(flown.overlap_cells(reference), 5u);
  const CoverageResult c = compare_coverage(flown, reference);
  EXPECT_DOUBLE_EQ(c.efficiency, 0.5);
  EXPECT_DOUBLE_EQ(c.area_ratio, 1.0);
  EXPECT_DOUBLE_EQ(c.overlap_area_m2, 5.0);
}

TEST(CoverageRaster, ExactPathGivesFullEfficiency) {
  const Eigen::Vector2d lo(-5.0, -5.0), hi(25.0, 15.0);
  CoverageRaster reference(lo, hi, 0.1), flown(lo, hi, 0.1);
  reference.stamp_capsule({0.0, 0.0}, {20.0, 0.0}, 2.0);
  reference.stamp_capsule({20.0, 0.0}, {20.0, 10.0}, 2.0);
  // The same two legs flown as 1 cm steps.
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i <= 2000; ++i) path.emplace_back(0.01 * i, 0.0);
  for (int i = 1; i <= 1000; ++i) path.emplace_back(20.0, 0.01 * i);
  flown.stamp_path(path, 2.0);
  const CoverageResult c = compare_coverage(flown, reference);
  EXPECT_NEAR(c.efficiency, 1.0, 1e-3);
  EXPECT_NEAR(c.area_ratio, 1.0, 1e-3);
}

TEST(CoverageRaster, SweptDiscAreaMatchesTheAnalyticArea) {
  // A disc of radius r swept along L: 2 r L + pi r^2.
  const double r = 1.0, length = 10.0;
  CoverageRaster raster({-2.0, -2.0}, {12.0, 2.0}, 0.01);
  raster.stamp_capsule({0.0, 0.0}, {length, 0.0}, r);
  const double analytic = 2.0 * r * length + std::numbers::pi * r * r;
  EXPECT_NEAR(raster.covered_area_m2(), analytic, 0.002 * analytic);
}

TEST(CoverageRaster, DifferentGridsCannotBeCompared) {
  CoverageRaster a({0.0, 0.0}, {1.0, 1.0}, 0.1), b({0.0, 0.0}, {1.0, 1.0}, 0.2);
  EXPECT_THROW(a.overlap_cells(b), std::invalid_argument);
  EXPECT_THROW(CoverageRaster({0.0, 0.0}, {1.0, 1.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(CoverageRaster({0.0, 0.0}, {0.0, 1.0}, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::metrics
