// Tests of the normalized-Laplacian formation similarity (paper Eq. 1):
// invariances, an independent matrix-expression reference, and the analytic
// gradient against central finite differences.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "swarm/formation/laplacian_similarity.hpp"

namespace swarm::formation {
namespace {

Eigen::Matrix3Xd random_positions(int n, std::mt19937_64& rng, double spread_m) {
  std::uniform_real_distribution<double> coordinate(-spread_m, spread_m);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i)
    p.col(i) = Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
  return p;
}

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  return q.toRotationMatrix();
}

// Reference written as the textbook matrix expression, independent of the
// element-wise implementation.
Eigen::MatrixXd reference_laplacian(const Eigen::Matrix3Xd& p) {
  const int n = static_cast<int>(p.cols());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = (p.col(i) - p.col(j)).norm();
  const Eigen::VectorXd d_inv_sqrt = a.rowwise().sum().cwiseSqrt().cwiseInverse();
  return Eigen::MatrixXd::Identity(n, n) - d_inv_sqrt.asDiagonal() * a * d_inv_sqrt.asDiagonal();
}

TEST(LaplacianSimilarity, LaplacianMatchesMatrixExpression) {
  std::mt19937_64 rng(7);
  for (int n : {2, 3, 5, 9}) {
    const Eigen::Matrix3Xd p = random_positions(n, rng, 5.0);
    EXPECT_LT((normalized_laplacian(p) - reference_laplacian(p)).norm(), 1e-12) << "n=" << n;
  }
}

TEST(LaplacianSimilarity, ValueIsFrobeniusNormOfDifference) {
  std::mt19937_64 rng(11);
  for (int n : {3, 5, 9}) {
    const Eigen::Matrix3Xd desired = random_positions(n, rng, 4.0);
    const Eigen::Matrix3Xd current = random_positions(n, rng, 4.0);
    LaplacianSimilarity metric(desired);
    const double expected =
        (reference_laplacian(current) - reference_laplacian(desired)).squaredNorm();
    EXPECT_NEAR(metric.value(current), expected, 1e-12) << "n=" << n;
    EXPECT_GT(metric.value(current), 1e-6);
  }
}

TEST(LaplacianSimilarity, ZeroForDesiredShapeUnderRandomSimilarityTransforms) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> translation(-100.0, 100.0);
  std::uniform_real_distribution<double> log_scale(std::log(0.05), std::log(20.0));
  for (int n : {3, 5, 9}) {
    const Eigen::Matrix3Xd desired = random_positions(n, rng, 3.0);
    LaplacianSimilarity metric(desired);
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Matrix3d r = random_rotation(rng);
      const Eigen::Vector3d t(translation(rng), translation(rng), translation(rng));
      const double s = std::exp(log_scale(rng));
      const Eigen::Matrix3Xd moved = (s * r * desired).colwise() + t;
      Eigen::Matrix3Xd gradient(3, n);
      EXPECT_NEAR(metric.value(moved), 0.0, 1e-20) << "n=" << n << " trial=" << trial;
      EXPECT_NEAR(metric.value_and_gradient(moved, gradient), 0.0, 1e-20);
      // At the minimum the gradient vanishes (up to rounding scaled by 1/s).
      EXPECT_LT(gradient.norm() * s, 1e-9) << "n=" << n << " trial=" << trial;
    }
  }
}

TEST(LaplacianSimilarity, DistinguishesShapes) {
  // A square with its centre against a line of 5: clearly different shapes.
  Eigen::Matrix3Xd square(3, 5);
  square << 0, 2, -2, -2, 2, 0, 2, 2, -2, -2, 0, 0, 0, 0, 0;
  Eigen::Matrix3Xd line(3, 5);
  line << 0, 1, 2, 3, 4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  LaplacianSimilarity metric(square);
  EXPECT_GT(metric.value(line), 1e-3);
}

class GradientTest : public ::testing::TestWithParam<int> {};

TEST_P(GradientTest, MatchesCentralFiniteDifferences) {
  const int n = GetParam();
  std::mt19937_64 rng(1000 + n);
  // Relative step: central differences have truncation O(h^2) and rounding
  // O(eps/h); h = 1e-5 of the spread balances both far below the 1e-5 target.
  constexpr double kSpreadM = 4.0;
  constexpr double kStepM = 1e-5 * kSpreadM;
  for (int trial = 0; trial < 20; ++trial) {
    LaplacianSimilarity metric(random_positions(n, rng, kSpreadM));
    Eigen::Matrix3Xd p = random_positions(n, rng, kSpreadM);
    Eigen::Matrix3Xd analytic(3, n);
    metric.value_and_gradient(p, analytic);
    Eigen::Matrix3Xd numeric(3, n);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        const double original = p(k, i);
        p(k, i) = original + kStepM;
        const double plus = metric.value(p);
        p(k, i) = original - kStepM;
        const double minus = metric.value(p);
        p(k, i) = original;
        numeric(k, i) = (plus - minus) / (2.0 * kStepM);
      }
    }
    const double relative_error = (analytic - numeric).norm() / numeric.norm();
    EXPECT_LE(relative_error, 1e-5) << "n=" << n << " trial=" << trial;
    EXPECT_GT(numeric.norm(), 1e-6);  // the check is not vacuous
  }
}

INSTANTIATE_TEST_SUITE_P(Swarms, GradientTest, ::testing::Values(3, 5, 9),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::to_string(info.param) + "Uavs";
                         });

TEST(LaplacianSimilarity, GradientIsTranslationAndScaleInvariantInDirection) {
  // f is invariant to translation, so the gradient sums to zero over all UAVs.
  std::mt19937_64 rng(3);
  LaplacianSimilarity metric(random_positions(5, rng, 2.0));
  const Eigen::Matrix3Xd p = random_positions(5, rng, 2.0);
  Eigen::Matrix3Xd g(3, 5);
  metric.value_and_gradient(p, g);
  EXPECT_LT(g.rowwise().sum().norm(), 1e-12);
  // Scale invariance: f(s p) = f(p) implies sum_i p_i . g_i = 0.
  EXPECT_NEAR((p.array() * g.array()).sum(), 0.0, 1e-12);
}

TEST(LaplacianSimilarity, RejectsDegenerateDesiredShape) {
  Eigen::Matrix3Xd one(3, 1);
  one.setZero();
  EXPECT_THROW(LaplacianSimilarity{one}, std::invalid_argument);
  Eigen::Matrix3Xd coincident(3, 3);
  coincident << 0, 0, 1, 0, 0, 0, 0, 0, 0;
  EXPECT_THROW(LaplacianSimilarity{coincident}, std::invalid_argument);
}

TEST(LaplacianSimilarity, UndefinedWhenAllUavsCoincideAndWrongSizeIsNaN) {
  Eigen::Matrix3Xd desired(3, 3);
  desired << 0, 1, 0, 0, 0, 1, 0, 0, 0;
  LaplacianSimilarity metric(desired);
  EXPECT_TRUE(std::isnan(metric.value(Eigen::Matrix3Xd::Zero(3, 3))));
  EXPECT_TRUE(std::isnan(metric.value(Eigen::Matrix3Xd::Zero(3, 4))));
  // Two coincident UAVs out of three: defined, finite gradient.
  Eigen::Matrix3Xd pair(3, 3);
  pair << 0, 0, 1, 0, 0, 0, 0, 0, 0;
  Eigen::Matrix3Xd g(3, 3);
  EXPECT_TRUE(std::isfinite(metric.value_and_gradient(pair, g)));
  EXPECT_TRUE(g.allFinite());
}

}  // namespace
}  // namespace swarm::formation
