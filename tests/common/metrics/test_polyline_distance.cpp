// PolylineDistance against the brute-force minimum over every segment, on
// seeded random paths: short steps like a 100 Hz log, long segments that
// span many cells, repeated vertices, a single vertex, far queries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "swarm/metrics/polyline_distance.hpp"

namespace swarm::metrics {
namespace {

// Reference: for every segment, the nearer endpoint and, when the
// perpendicular foot lies inside the segment, the foot.
double brute_force(const std::vector<Eigen::Vector3d>& v, const Eigen::Vector3d& p) {
  double best = (v[0] - p).norm();
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    best = std::min(best, (v[i + 1] - p).norm());
    const Eigen::Vector3d d = v[i + 1] - v[i];
    const double dd = d.dot(d);
    if (dd == 0.0) continue;
    const double t = (p - v[i]).dot(d) / dd;
    if (t > 0.0 && t < 1.0) best = std::min(best, (v[i] + t * d - p).norm());
  }
  return best;
}

struct PathCase {
  int vertices;
  double step_m;  // largest step between vertices
  double cell_m;
  unsigned seed;
};

class PolylineDistanceCase : public ::testing::TestWithParam<PathCase> {};

TEST_P(PolylineDistanceCase, EqualsTheMinimumOverEverySegment) {
  const PathCase c = GetParam();
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> step(-c.step_m, c.step_m);
  std::vector<Eigen::Vector3d> path{Eigen::Vector3d(3.0, -2.0, 1.5)};
  for (int i = 1; i < c.vertices; ++i) {
    // Every tenth vertex repeats the previous one (a hover in the log).
    const Eigen::Vector3d delta =
        i % 10 == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(step(rng), step(rng), step(rng));
    path.push_back(path.back() + delta);
  }
  const PolylineDistance distance(path, c.cell_m);
  std::uniform_int_distribution<std::size_t> pick(0, path.size() - 1);
  std::normal_distribution<double> offset(0.0, 1.0);
  constexpr int kQueries = 400;
  for (int q = 0; q < kQueries; ++q) {
    // Near the path, a few metres off, and far away.
    const double scale = q % 3 == 0 ? 0.2 : (q % 3 == 1 ? 3.0 : 60.0);
    const Eigen::Vector3d p =
        path[pick(rng)] + scale * Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    ASSERT_NEAR(distance.distance(p), brute_force(path, p), 1e-9) << "query " << q;
  }
}

INSTANTIATE_TEST_SUITE_P(Paths, PolylineDistanceCase,
                         ::testing::Values(PathCase{2000, 0.03, 1.0, 1},  // 100 Hz at 3 m/s
                                           PathCase{300, 4.0, 1.0, 2},    // long segments
                                           PathCase{500, 0.5, 0.25, 3},   // small cells
                                           PathCase{50, 10.0, 2.0, 4},    // few, very long
                                           PathCase{1, 0.0, 1.0, 5}));    // one vertex

TEST(PolylineDistance, RejectsEmptyNonFiniteAndBadCells) {
  EXPECT_THROW(PolylineDistance({}), std::invalid_argument);
  EXPECT_THROW(PolylineDistance({Eigen::Vector3d(0, std::nan(""), 0)}), std::invalid_argument);
  EXPECT_THROW(PolylineDistance({Eigen::Vector3d::Zero()}, 0.0), std::invalid_argument);
  EXPECT_THROW(PolylineDistance({Eigen::Vector3d::Zero()}, -1.0), std::invalid_argument);
  EXPECT_THROW(PolylineDistance({Eigen::Vector3d::Zero()}, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
}

TEST(PolylineDistance, HandComputedDistances) {
  // An L: (0,0,0) -> (4,0,0) -> (4,3,0).
  const PolylineDistance d({{0, 0, 0}, {4, 0, 0}, {4, 3, 0}});
  EXPECT_NEAR(d.distance({2, 1, 0}), 1.0, 1e-12);    // above the first leg
  EXPECT_NEAR(d.distance({5, 1.5, 0}), 1.0, 1e-12);  // beside the second
  EXPECT_NEAR(d.distance({-3, -4, 0}), 5.0, 1e-12);  // off the start
  EXPECT_NEAR(d.distance({4, 0, 2}), 2.0, 1e-12);    // above the corner
  // Far beyond the grid's range: still the exact distance.
  EXPECT_NEAR(d.distance({4e7, 3, 0}), 4e7 - 4, 1e-3);
}

}  // namespace
}  // namespace swarm::metrics
