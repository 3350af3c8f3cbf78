// Formation shapes (slot offsets), the slot rule and the shipped formation files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "swarm/formation/formation_shape.hpp"
#include "swarm/formation/laplacian_similarity.hpp"

namespace swarm::formation {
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

const std::string kFormationDir = std::string(SWARM_SOURCE_DIR) + "/config/agent/formations/";

TEST(FormationSpec, ShippedFormationsLoad) {
  for (const char* name : {"square5.yaml", "tetrahedron5.yaml", "custom_diamond.yaml"}) {
    FormationSpec spec;
    spec.load(ConfigNode::load_file(kFormationDir + name));
    const Eigen::Matrix3Xd offsets = formation_offsets(spec);
    EXPECT_EQ(offsets.cols(), 5) << name;
    EXPECT_LT(offsets.rowwise().mean().norm(), 1e-12) << name;
  }
}

}  // namespace
}  // namespace swarm::formation
