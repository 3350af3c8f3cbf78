// Uniform B-spline: matrix form vs an independent Cox-de Boor evaluation,
// derivatives vs finite differences, state <-> control points, exact fitting
// of polynomials, and the swarm/trajectory message form.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "swarm/bspline/fitting.hpp"
#include "swarm/bspline/trajectory_message.hpp"
#include "swarm/bspline/uniform_bspline.hpp"

namespace swarm::bspline {
namespace {

// Independent reference: Cox-de Boor recursion on the knot vector of the
// message convention, t_k = start + (k - p) dt, k = 0..n+p.
Eigen::Vector3d cox_de_boor(const UniformBSpline& s, double t) {
  const int p = s.degree();
  const int n = s.control_point_count();
  std::vector<double> knots(n + p + 1);
  for (int k = 0; k <= n + p; ++k) knots[k] = s.start_time() + (k - p) * s.knot_interval();
  // Degree 0 basis on the half-open spans; the domain end belongs to the last span.
  std::vector<double> basis(n + p, 0.0);
  const bool at_end = t == knots[n];
  for (int i = 0; i < n + p; ++i) {
    basis[i] = at_end ? (i == n - 1 ? 1.0 : 0.0) : (knots[i] <= t && t < knots[i + 1] ? 1.0 : 0.0);
  }
  for (int d = 1; d <= p; ++d) {
    for (int i = 0; i + d < n + p; ++i) {
      const double left = (t - knots[i]) / (knots[i + d] - knots[i]) * basis[i];
      const double right =
          (knots[i + d + 1] - t) / (knots[i + d + 1] - knots[i + 1]) * basis[i + 1];
      basis[i] = left + right;
    }
  }
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) out += basis[i] * s.control_points().col(i);
  return out;
}

UniformBSpline random_spline(int degree, int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coord(-5.0, 5.0);
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < n; ++i) points.col(i) << coord(rng), coord(rng), coord(rng);
  return UniformBSpline(degree, 1.7, 0.35, points);
}

class DegreeTest : public ::testing::TestWithParam<int> {};

TEST_P(DegreeTest, MatrixFormMatchesCoxDeBoor) {
  const int degree = GetParam();
  std::mt19937_64 rng(100 + degree);
  const UniformBSpline s = random_spline(degree, degree + 7, rng);
  std::uniform_real_distribution<double> time(s.start_time(), s.end_time());
  for (int k = 0; k < 200; ++k) {
    const double t = time(rng);
    EXPECT_LT((s.evaluate(t) - cox_de_boor(s, t)).norm(), 1e-11) << "t=" << t;
  }
  EXPECT_LT((s.evaluate(s.end_time()) - cox_de_boor(s, s.end_time())).norm(), 1e-11);
  EXPECT_LT((s.evaluate(s.start_time()) - cox_de_boor(s, s.start_time())).norm(), 1e-11);
}

TEST_P(DegreeTest, BasisIsPartitionOfUnity) {
  const SegmentBasis basis(GetParam());
  for (double s : {0.0, 0.13, 0.5, 0.77, 1.0}) {
    EXPECT_NEAR(basis.weights(s, 0, 0.4).sum(), 1.0, 1e-13);
    // Derivatives of a constant vanish.
    for (int r = 1; r <= GetParam(); ++r) EXPECT_NEAR(basis.weights(s, r, 0.4).sum(), 0.0, 1e-9);
  }
}

TEST_P(DegreeTest, DerivativesMatchCentralDifferences) {
  const int degree = GetParam();
  std::mt19937_64 rng(200 + degree);
  const UniformBSpline s = random_spline(degree, degree + 6, rng);
  const double h = 1e-5;
  // Interior points away from knots (the (p)-th derivative jumps at knots).
  std::uniform_real_distribution<double> fraction(0.1, 0.9);
  for (int k = 0; k < 50; ++k) {
    const int segment = k % s.segment_count();
    const double t = s.start_time() + (segment + fraction(rng)) * s.knot_interval();
    for (int r = 1; r <= degree; ++r) {
      const Eigen::Vector3d fd = (s.evaluate(t + h, r - 1) - s.evaluate(t - h, r - 1)) / (2 * h);
      const Eigen::Vector3d analytic = s.evaluate(t, r);
      EXPECT_LT((fd - analytic).norm(), 1e-4 * std::max(1.0, analytic.norm()))
          << "order " << r << " t=" << t;
    }
    EXPECT_EQ(s.evaluate(t, degree + 1), Eigen::Vector3d::Zero());
  }
}

// derivative() exists for degree >= 2 (a degree-0 spline is not representable).
class DerivativeSplineTest : public ::testing::TestWithParam<int> {};

TEST_P(DerivativeSplineTest, MatchesEvaluate) {
  const int degree = GetParam();
  std::mt19937_64 rng(300 + degree);
  const UniformBSpline s = random_spline(degree, degree + 5, rng);
  const UniformBSpline ds = s.derivative();
  EXPECT_EQ(ds.degree(), degree - 1);
  EXPECT_DOUBLE_EQ(ds.end_time(), s.end_time());
  std::uniform_real_distribution<double> time(s.start_time(), s.end_time());
  for (int k = 0; k < 100; ++k) {
    const double t = time(rng);
    EXPECT_LT((ds.evaluate(t) - s.evaluate(t, 1)).norm(), 1e-10);
  }
}

TEST_P(DegreeTest, ControlPointsFromStateReproduceState) {
  const int degree = GetParam();
  std::mt19937_64 rng(400 + degree);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  std::vector<Eigen::Vector3d> state(degree);
  for (auto& v : state) v << value(rng), value(rng), value(rng);
  const double dt = 0.3;
  const Eigen::Matrix3Xd prefix = control_points_from_state(degree, dt, state);
  ASSERT_EQ(prefix.cols(), degree);
  // Any last point: the state at the segment start must not depend on it.
  Eigen::Matrix3Xd points(3, degree + 1);
  points.leftCols(degree) = prefix;
  points.col(degree) << value(rng), value(rng), value(rng);
  const UniformBSpline s(degree, 2.0, dt, points);
  for (int r = 0; r < degree; ++r) {
    EXPECT_LT((s.evaluate(2.0, r) - state[r]).norm(), 1e-9 * std::pow(dt, -r)) << "order " << r;
  }
}

// A polynomial of degree <= p lies in the spline space: the fit is exact.
TEST_P(DegreeTest, FittingReproducesPolynomialExactly) {
  const int degree = GetParam();
  std::mt19937_64 rng(500 + degree);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  Eigen::Matrix3Xd c(3, degree + 1);
  for (int i = 0; i <= degree; ++i)
    c.col(i) << coefficient(rng), coefficient(rng), coefficient(rng);
  const double t0 = 0.5;
  auto polynomial = [&](double t, int order) {
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int k = order; k <= degree; ++k) {
      double factor = 1.0;
      for (int m = 0; m < order; ++m) factor *= (k - m);
      out += factor * std::pow(t - t0, k - order) * c.col(k);
    }
    return out;
  };
  const SplineLayout layout{degree, t0, 0.25, degree + 9};
  for (const bool with_prefix : {false, true}) {
    Eigen::Matrix3Xd prefix(3, 0);
    if (with_prefix) {
      std::vector<Eigen::Vector3d> state;
      for (int r = 0; r < degree; ++r) state.push_back(polynomial(t0, r));
      prefix = control_points_from_state(degree, layout.knot_interval_s, state);
    }
    const auto fitted = fit_spline(
        layout, [&](double t) { return polynomial(t, 0); }, degree + 1, prefix);
    ASSERT_TRUE(fitted.has_value());
    std::uniform_real_distribution<double> time(fitted->start_time(), fitted->end_time());
    for (int k = 0; k < 100; ++k) {
      const double t = time(rng);
      for (int r = 0; r <= degree; ++r) {
        EXPECT_LT((fitted->evaluate(t, r) - polynomial(t, r)).norm(), 1e-8 * std::pow(4.0, r))
            << "order " << r << " prefix " << with_prefix;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Degrees, DegreeTest, ::testing::Range(kMinDegree, kMaxDegree + 1),
                         [](const auto& info) { return "degree" + std::to_string(info.param); });
INSTANTIATE_TEST_SUITE_P(Degrees, DerivativeSplineTest, ::testing::Range(2, kMaxDegree + 1),
                         [](const auto& info) { return "degree" + std::to_string(info.param); });

TEST(UniformBSpline, DerivativeOfLinearSplineIsRejected) {
  const UniformBSpline linear(1, 0.0, 1.0, Eigen::Matrix3Xd::Zero(3, 3));
  EXPECT_THROW(linear.derivative(), std::invalid_argument);
}

TEST(Fitting, RejectsUndeterminedProblems) {
  const SplineLayout layout{3, 0.0, 1.0, 8};
  // Fewer samples than free points.
  std::vector<double> times{0.0, 1.0, 2.0};
  Eigen::Matrix3Xd samples = Eigen::Matrix3Xd::Zero(3, 3);
  EXPECT_FALSE(fit_control_points(layout, times, samples, Eigen::Matrix3Xd(3, 0)).has_value());
  // Enough samples but all in the first segment: the last points are unseen.
  std::vector<double> crowded(20);
  for (int k = 0; k < 20; ++k) crowded[k] = 0.05 * k;
  EXPECT_FALSE(
      fit_control_points(layout, crowded, Eigen::Matrix3Xd::Zero(3, 20), Eigen::Matrix3Xd(3, 0))
          .has_value());
  // Invalid layout.
  EXPECT_FALSE(fit_control_points({3, 0.0, 1.0, 3}, times, samples, Eigen::Matrix3Xd(3, 0)));
}

TEST(UniformBSpline, RejectsInvalidConstruction) {
  EXPECT_THROW(UniformBSpline(0, 0.0, 1.0, Eigen::Matrix3Xd::Zero(3, 4)), std::invalid_argument);
  EXPECT_THROW(UniformBSpline(6, 0.0, 1.0, Eigen::Matrix3Xd::Zero(3, 10)), std::invalid_argument);
  EXPECT_THROW(UniformBSpline(3, 0.0, 1.0, Eigen::Matrix3Xd::Zero(3, 3)), std::invalid_argument);
  EXPECT_THROW(UniformBSpline(3, 0.0, 1.0, Eigen::Matrix3Xd::Zero(3, 65)), std::invalid_argument);
  EXPECT_THROW(UniformBSpline(3, 0.0, 0.0, Eigen::Matrix3Xd::Zero(3, 4)), std::invalid_argument);
  Eigen::Matrix3Xd nan_points = Eigen::Matrix3Xd::Zero(3, 4);
  nan_points(1, 2) = std::nan("");
  EXPECT_THROW(UniformBSpline(3, 0.0, 1.0, nan_points), std::invalid_argument);
}

TEST(UniformBSpline, ClampsOutsideTheDomain) {
  std::mt19937_64 rng(7);
  const UniformBSpline s = random_spline(3, 8, rng);
  EXPECT_EQ(s.evaluate(s.start_time() - 3.0), s.evaluate(s.start_time()));
  EXPECT_EQ(s.evaluate(s.end_time() + 3.0), s.evaluate(s.end_time()));
  EXPECT_DOUBLE_EQ(s.end_time(), 1.7 + 5 * 0.35);
}

TEST(TrajectoryMessage, RoundTripIsExact) {
  std::mt19937_64 rng(8);
  const UniformBSpline s = random_spline(3, 12, rng);
  const TrajectoryMessage m = to_message(s, 4, 99);
  EXPECT_EQ(m.uav_id, 4);
  EXPECT_EQ(m.seq, 99u);
  EXPECT_EQ(m.degree, 3);
  EXPECT_EQ(m.control_points.size(), 12u);
  const auto back = from_message(m);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->control_points(), s.control_points());
  EXPECT_EQ(back->start_time(), s.start_time());
  EXPECT_EQ(back->knot_interval(), s.knot_interval());
}

TEST(TrajectoryMessage, RejectsMalformed) {
  std::mt19937_64 rng(9);
  const TrajectoryMessage good = to_message(random_spline(3, 6, rng), 1, 1);
  std::string why;
  auto bad = good;
  bad.degree = 0;
  EXPECT_FALSE(from_message(bad, &why));
  EXPECT_FALSE(why.empty());
  bad = good;
  bad.degree = 6;
  EXPECT_FALSE(from_message(bad));
  bad = good;
  bad.control_points.resize(3);
  EXPECT_FALSE(from_message(bad));
  bad = good;
  bad.control_points.resize(65, Eigen::Vector3d::Zero());
  EXPECT_FALSE(from_message(bad));
  bad = good;
  bad.knot_interval_s = -0.1;
  EXPECT_FALSE(from_message(bad));
  bad = good;
  bad.start_time_s = std::nan("");
  EXPECT_FALSE(from_message(bad));
  bad = good;
  bad.control_points[2].x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(from_message(bad));
  EXPECT_TRUE(from_message(good));
}

}  // namespace
}  // namespace swarm::bspline
