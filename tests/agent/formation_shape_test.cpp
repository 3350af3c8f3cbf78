// Formation shapes (slot offsets) and the formation frame.
#include "swarm/agent/formation_shape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "swarm/agent/formation_frame.hpp"
#include "swarm/agent/min_snap.hpp"
#include "swarm/formation/laplacian_similarity.hpp"

namespace swarm::agent {
namespace {

FormationSpec spec(FormationShape shape, int n, double edge) {
  FormationSpec s;
  s.shape = shape;
  s.uav_count = n;
  s.edge_length_m = edge;
  return s;
}

void expect_central_at_centroid(const Eigen::Matrix3Xd& o) {
  EXPECT_LT(o.col(0).norm(), 1e-12);
  EXPECT_LT(o.rowwise().mean().norm(), 1e-12);
}

double min_pairwise_distance(const Eigen::Matrix3Xd& o) {
  double m = 1e300;
  for (int i = 0; i < o.cols(); ++i)
    for (int j = i + 1; j < o.cols(); ++j) m = std::min(m, (o.col(i) - o.col(j)).norm());
  return m;
}

TEST(FormationShape, PaperSquareWithCentre) {
  const Eigen::Matrix3Xd o = formation_offsets(spec(FormationShape::kPolygon, 5, 4.0));
  ASSERT_EQ(o.cols(), 5);
  expect_central_at_centroid(o);
  for (int i = 1; i < 5; ++i) {
    EXPECT_NEAR(o.col(i).norm(), 4.0 / std::sqrt(2.0), 1e-12);  // d0 = 2.83 m (DESIGN.md)
    EXPECT_NEAR((o.col(i) - o.col(i % 4 + 1)).norm(), 4.0, 1e-12);
    EXPECT_NEAR(std::abs(o(0, i)), 2.0, 1e-12);  // edges parallel/perpendicular to the heading
    EXPECT_NEAR(std::abs(o(1, i)), 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(o(2, i), 0.0);
  }
}

TEST(FormationShape, RegularPolygonsHaveEqualEdges) {
  for (int n = 4; n <= 10; ++n) {
    const Eigen::Matrix3Xd o = formation_offsets(spec(FormationShape::kPolygon, n, 3.0));
    expect_central_at_centroid(o);
    for (int i = 1; i < n; ++i) {
      const int next = i % (n - 1) + 1;
      EXPECT_NEAR((o.col(i) - o.col(next)).norm(), 3.0, 1e-12) << "n=" << n;
    }
  }
}

TEST(FormationShape, LineIsEvenlySpacedAroundTheCentre) {
  const Eigen::Matrix3Xd o = formation_offsets(spec(FormationShape::kLine, 7, 2.5));
  expect_central_at_centroid(o);
  std::vector<double> y;
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(o(0, i), 0.0);
    y.push_back(o(1, i));
  }
  std::sort(y.begin(), y.end());
  for (int i = 0; i + 1 < 7; ++i) EXPECT_NEAR(y[i + 1] - y[i], 2.5, 1e-12);
  EXPECT_THROW(formation_offsets(spec(FormationShape::kLine, 6, 2.5)), ConfigError);
}

TEST(FormationShape, WedgeArmsAndCentroid) {
  for (int n : {3, 5, 6, 8}) {
    FormationSpec s = spec(FormationShape::kWedge, n, 2.0);
    s.wedge_half_angle_rad = std::numbers::pi / 6.0;
    const Eigen::Matrix3Xd o = formation_offsets(s);
    expect_central_at_centroid(o);
    EXPECT_GT(min_pairwise_distance(o), 0.5) << "n=" << n;
    // Arm slots come in mirrored pairs, e apart along each arm at 30 deg.
    const int first_pair = (n - 1) % 2 == 1 ? 2 : 1;
    for (int i = first_pair; i + 1 < n; i += 2) {
      EXPECT_NEAR(o(0, i), o(0, i + 1), 1e-12);
      EXPECT_NEAR(o(1, i), -o(1, i + 1), 1e-12);
      if (i + 2 < n) {
        const Eigen::Vector3d step = o.col(i + 2) - o.col(i);
        EXPECT_NEAR(step.norm(), 2.0, 1e-12);
        EXPECT_NEAR(std::atan2(step.y(), -step.x()), std::numbers::pi / 6.0, 1e-12);
      }
    }
  }
}

TEST(FormationShape, TetrahedronIsRegular) {
  const Eigen::Matrix3Xd o = formation_offsets(spec(FormationShape::kTetrahedron, 5, 3.0));
  expect_central_at_centroid(o);
  for (int i = 1; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) EXPECT_NEAR((o.col(i) - o.col(j)).norm(), 3.0, 1e-12);
  EXPECT_THROW(formation_offsets(spec(FormationShape::kTetrahedron, 4, 3.0)), ConfigError);
}

TEST(FormationShape, PrismLayers) {
  for (int n : {7, 9, 11}) {
    const int m = (n - 1) / 2;
    const Eigen::Matrix3Xd o = formation_offsets(spec(FormationShape::kPrism, n, 2.0));
    expect_central_at_centroid(o);
    for (int k = 0; k < m; ++k) {
      const int top = 1 + k, bottom = 1 + m + k;
      EXPECT_NEAR((o.col(top) - o.col(1 + (k + 1) % m)).norm(), 2.0, 1e-12);
      EXPECT_NEAR((o.col(bottom) - o.col(1 + m + (k + 1) % m)).norm(), 2.0, 1e-12);
      EXPECT_NEAR((o.col(top) - o.col(bottom)).norm(), 2.0, 1e-12);  // vertical edge
    }
  }
  EXPECT_THROW(formation_offsets(spec(FormationShape::kPrism, 8, 2.0)), ConfigError);
}

TEST(FormationShape, CustomOffsetsFromYaml) {
  const std::string yaml =
      "shape: custom\nuav_count: 3\nedge_length_m: 2.0\ncustom_offsets:\n"
      "  - {offset: [0, 0, 0]}\n  - {offset: [1, 0, 0.5]}\n  - {offset: [-1, 0, -0.5]}\n";
  FormationSpec s;
  s.load(ConfigNode::from_string(yaml, "custom.yaml"));
  const Eigen::Matrix3Xd o = formation_offsets(s);
  expect_central_at_centroid(o);
  EXPECT_LT((o.col(1) - Eigen::Vector3d(2.0, 0.0, 1.0)).norm(),
            1e-12);  // scaled by the edge length
  const std::string off_centre =
      "shape: custom\nuav_count: 3\ncustom_offsets:\n"
      "  - {offset: [0, 0, 0]}\n  - {offset: [1, 0, 0]}\n  - {offset: [2, 0, 0]}\n";
  FormationSpec bad;
  EXPECT_THROW(bad.load(ConfigNode::from_string(off_centre, "bad.yaml")), ConfigError);
  FormationSpec typo;
  EXPECT_THROW(typo.load(ConfigNode::from_string("shape: square\n", "typo.yaml")), ConfigError);
}

TEST(FormationShape, OffsetsAreAZeroOfTheLaplacianMetricForEveryShape) {
  for (const FormationSpec& s :
       {spec(FormationShape::kPolygon, 5, 4.0), spec(FormationShape::kTetrahedron, 5, 4.0),
        spec(FormationShape::kPrism, 7, 4.0), spec(FormationShape::kWedge, 5, 4.0)}) {
    const Eigen::Matrix3Xd o = formation_offsets(s);
    formation::LaplacianSimilarity metric(o);
    EXPECT_NEAR(metric.value((2.0 * o).colwise() + Eigen::Vector3d(1, 2, 3)), 0.0, 1e-20);
  }
}

PiecewisePolynomial straight_north(double distance_m, double duration_s) {
  MinSnapProblem p{
      {Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, distance_m, 2)}, {duration_s}, {}, 4, 0.0};
  return solve_min_snap(p).trajectory;
}

TEST(FormationFrame, FacesTheDirectionOfMotion) {
  const PiecewisePolynomial north = straight_north(30.0, 20.0);
  FormationFrame frame(north, FormationFrameParams{});
  for (double t : {0.0, 5.0, 10.0, 19.0, 25.0})
    EXPECT_NEAR(frame.heading(t), std::numbers::pi / 2.0, 1e-9);
  // The slot of the front-left corner stays at its offset distance from the centre.
  const Eigen::Vector3d offset(2.0, 2.0, 0.0);
  const SlotReference r = frame.slot_reference(10.0, offset);
  EXPECT_LT((r.position - north.evaluate(10.0, 0) - Eigen::Vector3d(-2.0, 2.0, 0.0)).norm(), 1e-9);
  EXPECT_NEAR(r.yaw_rad, std::numbers::pi / 2.0, 1e-9);
}

TEST(FormationFrame, TurnsSmoothlyAndSlotDerivativesAreConsistent) {
  // East, then north: the heading must turn from 0 to pi/2 without jumps.
  MinSnapProblem p{
      {Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(20, 0, 2), Eigen::Vector3d(20, 20, 2)},
      {12.0, 12.0},
      {true, true, true},
      4,
      0.0};
  const PiecewisePolynomial path = solve_min_snap(p).trajectory;
  FormationFrameParams params;
  FormationFrame frame(path, params);
  EXPECT_NEAR(frame.heading(1.0), 0.0, 1e-9);
  EXPECT_NEAR(frame.heading(24.0 + 10.0 * params.heading_time_constant_s), std::numbers::pi / 2.0,
              2e-3);
  double previous = frame.heading(0.0);
  for (double t = 0.0; t < 30.0; t += 0.05) {
    EXPECT_LT(std::abs(frame.heading(t) - previous), 0.05) << "t=" << t;
    previous = frame.heading(t);
  }
  // Velocity and acceleration of the slot match central differences of its
  // position (the table is linear between samples: compare away from them).
  const Eigen::Vector3d offset(-1.0, 2.0, 0.5);
  constexpr double kStep = 1e-3;  // s
  for (double t : {12.5, 14.003, 16.007}) {
    const SlotReference r = frame.slot_reference(t, offset);
    const Eigen::Vector3d plus = frame.slot_reference(t + kStep, offset).position;
    const Eigen::Vector3d minus = frame.slot_reference(t - kStep, offset).position;
    const Eigen::Vector3d numeric_velocity = (plus - minus) / (2.0 * kStep);
    EXPECT_LT((numeric_velocity - r.velocity).norm(), 1e-5 * (1.0 + r.velocity.norm()))
        << "t=" << t;
    const Eigen::Vector3d numeric_accel = (frame.slot_reference(t + kStep, offset).velocity -
                                           frame.slot_reference(t - kStep, offset).velocity) /
                                          (2.0 * kStep);
    EXPECT_LT((numeric_accel - r.acceleration).norm(), 2e-3 * (1.0 + r.acceleration.norm()))
        << "t=" << t;
    EXPECT_NEAR((r.position - path.evaluate(t, 0)).norm(), offset.norm(), 1e-9);
  }
}

TEST(FormationSlots, CentralTakesTheCentreAndTheOthersFollowInIdOrder) {
  Eigen::Matrix3Xd offsets(3, 4);
  offsets << 0, 1, 2, 3,  //
      0, 0, 0, 0,         //
      0, 0, 0, 0;
  // Ids unsorted, central not the lowest: 3 is central, then 1, 2, 7.
  const auto slots = assign_formation_slots({7, 3, 1, 2}, 3, offsets);
  ASSERT_EQ(slots.size(), 4u);
  EXPECT_EQ(slots.at(3).x(), 0.0);
  EXPECT_EQ(slots.at(1).x(), 1.0);
  EXPECT_EQ(slots.at(2).x(), 2.0);
  EXPECT_EQ(slots.at(7).x(), 3.0);
  EXPECT_THROW(assign_formation_slots({1, 2, 3}, 1, offsets), ConfigError);
  EXPECT_THROW(assign_formation_slots({1, 2, 3, 4}, 9, offsets), ConfigError);
}

}  // namespace
}  // namespace swarm::agent
