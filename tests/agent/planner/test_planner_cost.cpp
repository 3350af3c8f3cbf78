// Analytic gradients of every cost term against central finite differences
// (ESDF, peers, formation and limits active), the soft-limit barrier, the
// analytic distance field, and L-BFGS on problems with known minima.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "swarm/perception/esdf.hpp"
#include "swarm/planner/distance_field.hpp"
#include "swarm/planner/esdf_distance_field.hpp"
#include "swarm/planner/lbfgs.hpp"
#include "swarm/planner/planning_cost.hpp"

namespace swarm::planner {
namespace {

// Perception ESDF with a few occupied columns, covering [-3, 3] x [-3, 3] x [0, 3].
class EsdfScene {
 public:
  EsdfScene() : esdf_(make_geometry(), false, 2.0) {
    const auto& g = esdf_.geometry();
    for (int x = 0; x < g.size().x(); ++x) {
      for (int y = 0; y < g.size().y(); ++y) {
        for (int z = 0; z < g.size().z(); ++z) {
          const Eigen::Vector3i global = g.origin() + Eigen::Vector3i(x, y, z);
          const Eigen::Vector3d c = g.voxel_center(global);
          const bool pillar_a = (c.head<2>() - Eigen::Vector2d(0.5, 0.3)).norm() < 0.5;
          const bool pillar_b = (c.head<2>() - Eigen::Vector2d(-1.2, -0.8)).norm() < 0.4;
          if (pillar_a || pillar_b) esdf_.set_occupied(g.index(global), true);
        }
      }
    }
    esdf_.update();
  }
  const perception::Esdf& esdf() const { return esdf_; }

 private:
  static perception::WindowGeometry make_geometry() {
    perception::WindowGeometry g(0.1, Eigen::Vector3i(60, 60, 30));
    g.set_origin(Eigen::Vector3i(-30, -30, 0));
    return g;
  }
  perception::Esdf esdf_;
};

PlannerParams test_params() {
  PlannerParams p;
  p.spline.segment_count = 6;
  p.spline.samples_per_segment = 5;
  p.collision.clearance_m = 1.2;
  p.avoidance.distance_m = 1.8;
  // Low limits so the random control points violate all three, some past the
  // barrier's exponent cap (quadratic continuation).
  p.limits.max_speed_mps = 2.0;
  p.limits.max_acceleration_mps2 = 6.0;
  p.limits.max_jerk_mps3 = 30.0;
  // A slowly widening cone and no free speed keep the visibility term active
  // over most of the horizon for any random heading.
  p.visibility.yaw_rate_radps = 0.5;
  p.visibility.free_speed_mps = 0.0;
  p.limits.exponent_cap = 2.0;
  p.altitude.hold_weight = 3.0;  // on whatever the shipped default, so the FD test covers it
  p.tracking.weight = 2.0;       // likewise
  return p;
}

struct RandomScene {
  PlanningCost cost;
  formation::LaplacianSimilarity metric;
  Eigen::VectorXd x;
};

// Control points scattered around the ESDF pillars, 2 peers passing nearby,
// a 4-member formation with random peer positions at the knot times.
void fill_problem(PlanningCost& cost, formation::LaplacianSimilarity& metric,
                  const DistanceField* field, std::mt19937_64& rng, Eigen::VectorXd& x) {
  std::uniform_real_distribution<double> xy(-1.8, 1.8);
  std::uniform_real_distribution<double> z(1.0, 2.0);
  auto random_point = [&] { return Eigen::Vector3d(xy(rng), xy(rng), z(rng)); };
  ProblemSetup setup;
  setup.start_time_s = 3.0;
  setup.fixed_points.resize(3, cost.degree());
  for (int i = 0; i < cost.degree(); ++i) setup.fixed_points.col(i) = random_point();
  setup.goal.position = random_point();
  setup.goal.velocity = Eigen::Vector3d(0.5, -0.3, 0.1);
  setup.field = field;
  for (int peer = 0; peer < 2; ++peer) {
    Eigen::Matrix3Xd positions(3, cost.sample_count());
    const Eigen::Vector3d a = random_point(), b = random_point();
    for (int k = 0; k < cost.sample_count(); ++k) {
      positions.col(k) = a + (b - a) * k / double(cost.sample_count());
    }
    setup.peer_positions.push_back(positions);
  }
  // Altitude bands that samples (z near 1.5) leave downward on even and
  // upward on odd samples, so both sides of the band are exercised.
  for (int k = 0; k < cost.sample_count(); ++k) {
    setup.altitude_low.push_back(k % 2 == 0 ? 1.7 : 0.5);
    setup.altitude_high.push_back(k % 2 == 0 ? 2.5 : 1.3);
    setup.altitude_target.push_back(k % 2 == 0 ? 2.1 : 0.9);
  }
  // A tracked reference away from the random control points.
  setup.track_target.resize(3, cost.sample_count());
  for (int k = 0; k < cost.sample_count(); ++k) {
    setup.track_target.col(k) = random_point() + Eigen::Vector3d(0.3, 0.0, 0.0) * k;
    setup.track_scale.push_back(k % 3 == 0 ? 0.0 : 0.25 * (k % 5));
  }
  // Camera heading drawn at random: the random velocities leave its cone.
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  const double yaw = angle(rng);
  setup.camera_heading = Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  setup.formation_metric = &metric;
  setup.formation_own_column = 2;
  for (int j = 0; j <= cost.segment_count(); ++j) {
    Eigen::Matrix3Xd members(3, metric.size());
    for (int c = 0; c < metric.size(); ++c) members.col(c) = random_point();
    setup.formation_positions.push_back(members);
  }
  cost.set_problem(std::move(setup));
  x.resize(cost.variable_count());
  for (int i = 0; i < cost.free_point_count(); ++i) x.segment<3>(3 * i) = random_point();
}

Eigen::Matrix3Xd square_formation() {
  Eigen::Matrix3Xd d(3, 4);
  d << 2, -2, -2, 2, 2, 2, -2, -2, 0, 0, 0, 0;
  return d;
}

struct TermCase {
  unsigned term;
  const char* name;
};

void check_gradient(PlanningCost& cost, const Eigen::VectorXd& x, const TermCase& term,
                    double* value_out) {
  cost.set_terms(term.term);
  Eigen::VectorXd analytic(x.size()), scratch(x.size());
  const double value = cost.evaluate(x, analytic);
  *value_out = value;
  Eigen::VectorXd numeric(x.size());
  const double h = 1e-6;  // m; central differences, error O(h^2)
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd plus = x, minus = x;
    plus(i) += h;
    minus(i) -= h;
    numeric(i) = (cost.evaluate(plus, scratch) - cost.evaluate(minus, scratch)) / (2 * h);
  }
  const double scale = numeric.lpNorm<Eigen::Infinity>();
  ASSERT_GT(scale, 0.0) << term.name << ": term inactive, the test would prove nothing";
  const double relative = (analytic - numeric).lpNorm<Eigen::Infinity>() / scale;
  EXPECT_LE(relative, 1e-4) << term.name << " value " << value << " scale " << scale;
}

class CostGradientTest : public ::testing::TestWithParam<int> {};

TEST_P(CostGradientTest, EveryTermMatchesCentralDifferencesWithEsdf) {
  static_assert(kAllTerms == 0x1ff);
  const EsdfScene scene;
  const EsdfDistanceField field(scene.esdf());
  const PlannerParams params = test_params();
  PlanningCost cost(params);
  formation::LaplacianSimilarity metric(square_formation());
  std::mt19937_64 rng(1000 + GetParam());
  Eigen::VectorXd x;
  fill_problem(cost, metric, &field, rng, x);
  const TermCase terms[] = {{kCollisionTerm, "collision"}, {kEndpointTerm, "endpoint"},
                            {kLimitTerm, "limits"},        {kFormationTerm, "formation"},
                            {kAvoidanceTerm, "avoidance"}, {kSmoothnessTerm, "smoothness"},
                            {kAltitudeTerm, "altitude"},   {kVisibilityTerm, "visibility"},
                            {kTrackingTerm, "tracking"},   {kAllTerms, "all"}};
  for (const auto& term : terms) {
    double value = 0.0;
    check_gradient(cost, x, term, &value);
    EXPECT_GT(value, 0.0) << term.name;
  }
}

TEST_P(CostGradientTest, CollisionMatchesCentralDifferencesWithAnalyticField) {
  const AnalyticDistanceField field(
      {{Eigen::Vector2d(0.3, 0.2), 0.6, 0.0, 5.0}},
      {{Eigen::Vector3d(-1.5, -1.5, 0.0), Eigen::Vector3d(-0.8, -0.5, 1.2)}});
  PlanningCost cost(test_params());
  formation::LaplacianSimilarity metric(square_formation());
  std::mt19937_64 rng(2000 + GetParam());
  Eigen::VectorXd x;
  fill_problem(cost, metric, &field, rng, x);
  double value = 0.0;
  check_gradient(cost, x, {kCollisionTerm, "collision (analytic field)"}, &value);
}

INSTANTIATE_TEST_SUITE_P(Seeds, CostGradientTest, ::testing::Range(0, 5));

TEST(CostBreakdown, TermsAddUpToTotal) {
  const EsdfScene scene;
  const EsdfDistanceField field(scene.esdf());
  PlanningCost cost(test_params());
  formation::LaplacianSimilarity metric(square_formation());
  std::mt19937_64 rng(77);
  Eigen::VectorXd x, g;
  fill_problem(cost, metric, &field, rng, x);
  CostBreakdown parts;
  const double total = cost.evaluate_terms(x, g, parts);
  double sum_single = 0.0;
  for (unsigned bit = 1; bit < kAllTerms; bit <<= 1) {
    cost.set_terms(bit);
    sum_single += cost.evaluate(x, g);
  }
  EXPECT_NEAR(total, parts.total(), 1e-12 * std::abs(total));
  EXPECT_NEAR(total, sum_single, 1e-9 * std::abs(total));
}

TEST(TrackingTerm, MatchesTheClosedFormForAConstantOffset) {
  // Every control point at (1, 2, 3), the reference at (1, 2.4, 2.7) over the
  // whole horizon: L_tr = lambda_tr * horizon * (0.4^2 + 0.3^2).
  PlannerParams params = test_params();
  PlanningCost cost(params);
  ProblemSetup setup;
  setup.start_time_s = 4.0;
  setup.fixed_points = Eigen::Vector3d(1.0, 2.0, 3.0).replicate(1, cost.degree());
  setup.track_target = Eigen::Vector3d(1.0, 2.4, 2.7).replicate(1, cost.sample_count());
  cost.set_problem(std::move(setup));
  const Eigen::VectorXd x = Eigen::Vector3d(1.0, 2.0, 3.0).replicate(cost.free_point_count(), 1);
  cost.set_terms(kTrackingTerm);
  Eigen::VectorXd g;
  CostBreakdown parts;
  cost.evaluate_terms(x, g, parts);
  const double horizon = params.spline.segment_count * params.spline.knot_interval_s;
  EXPECT_NEAR(parts.tracking, params.tracking.weight * horizon * 0.25, 1e-9);
  // A scale of 0.5 at every sample halves it.
  cost.mutable_problem().track_scale.assign(cost.sample_count(), 0.5);
  cost.evaluate_terms(x, g, parts);
  EXPECT_NEAR(parts.tracking, 0.5 * params.tracking.weight * horizon * 0.25, 1e-9);
  // Without a target (or with the weight 0) the term is off.
  cost.mutable_problem().track_target.resize(3, 0);
  cost.evaluate_terms(x, g, parts);
  EXPECT_EQ(parts.tracking, 0.0);
}

TEST(AltitudeTerm, HoldMatchesTheClosedFormInsideTheBand) {
  // Every control point 0.3 m above a target of 2.0 m, inside a band of
  // [1.0, 3.0]: no band excess, and the hold is lambda_hold * horizon * 0.3^2
  // (a constant curve: every sample at z = 2.3).
  PlannerParams params = test_params();
  PlanningCost cost(params);
  ProblemSetup setup;
  setup.start_time_s = 4.0;
  setup.fixed_points = Eigen::Matrix3Xd::Constant(3, cost.degree(), 0.0);
  setup.fixed_points.row(2).setConstant(2.3);
  setup.altitude_low.assign(cost.sample_count(), 1.0);
  setup.altitude_high.assign(cost.sample_count(), 3.0);
  setup.altitude_target.assign(cost.sample_count(), 2.0);
  cost.set_problem(std::move(setup));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(cost.variable_count());
  for (int i = 0; i < cost.free_point_count(); ++i) x(3 * i + 2) = 2.3;
  cost.set_terms(kAltitudeTerm);
  Eigen::VectorXd g;
  CostBreakdown parts;
  cost.evaluate_terms(x, g, parts);
  const double horizon = params.spline.segment_count * params.spline.knot_interval_s;
  EXPECT_NEAR(parts.altitude, params.altitude.hold_weight * horizon * 0.09, 1e-9);
  // With the hold off only the band counts: nothing inside it.
  params.altitude.hold_weight = 0.0;
  PlanningCost no_hold(params);
  no_hold.set_problem(cost.problem());
  no_hold.set_terms(kAltitudeTerm);
  no_hold.evaluate_terms(x, g, parts);
  EXPECT_EQ(parts.altitude, 0.0);
}

TEST(VisibilityTerm, MatchesTheClosedFormForAStraightFlightAwayFromTheCamera) {
  // Constant velocity (-2, 0) m/s (evenly spaced control points) while the
  // camera looks along +x: at sample time s after t0 the speed outside the
  // cone of half-angle a = half_fov + yaw_rate * s is 2 cos(a) + 2, penalized
  // past free_speed while a < pi.
  PlannerParams params = test_params();
  PlanningCost cost(params);
  const double t_knot = params.spline.knot_interval_s;
  const Eigen::Vector3d velocity(-2.0, 0.0, 0.0);
  auto point = [&](int i) -> Eigen::Vector3d {
    return Eigen::Vector3d(0, 0, 1.5) + velocity * t_knot * i;
  };
  ProblemSetup setup;
  setup.start_time_s = 10.0;
  setup.fixed_points.resize(3, cost.degree());
  for (int i = 0; i < cost.degree(); ++i) setup.fixed_points.col(i) = point(i);
  setup.camera_heading = Eigen::Vector2d(1.0, 0.0);
  cost.set_problem(std::move(setup));
  Eigen::VectorXd x(cost.variable_count());
  for (int i = 0; i < cost.free_point_count(); ++i) x.segment<3>(3 * i) = point(cost.degree() + i);
  cost.set_terms(kVisibilityTerm);
  Eigen::VectorXd g;
  CostBreakdown parts;
  cost.evaluate_terms(x, g, parts);

  const VisibilityParams& vis = params.visibility;
  const double h = t_knot / params.spline.samples_per_segment;
  double expected = 0.0;
  for (int k = 0; k < cost.sample_count(); ++k) {
    const double a = vis.half_fov_rad + vis.yaw_rate_radps * (cost.sample_time(k) - 10.0);
    if (a >= M_PI) continue;
    const double excess = 2.0 * std::cos(a) + 2.0 - vis.free_speed_mps;
    if (excess > 0.0) expected += vis.weight * h * excess * excess;
  }
  ASSERT_GT(expected, 0.0);
  EXPECT_NEAR(parts.visibility, expected, 1e-9 * expected);

  // Flying along the camera's heading costs nothing; no heading, no term.
  for (int i = 0; i < cost.free_point_count(); ++i) {
    x.segment<3>(3 * i) = Eigen::Vector3d(0, 0, 1.5) - velocity * t_knot * (cost.degree() + i);
  }
  ProblemSetup forward = cost.problem();
  for (int i = 0; i < cost.degree(); ++i) {
    forward.fixed_points.col(i) = Eigen::Vector3d(0, 0, 1.5) - velocity * t_knot * i;
  }
  cost.set_problem(forward);
  EXPECT_EQ(cost.evaluate(x, g), 0.0);
  forward.camera_heading.setZero();
  for (int i = 0; i < cost.degree(); ++i) forward.fixed_points.col(i) = point(i);
  cost.set_problem(forward);
  for (int i = 0; i < cost.free_point_count(); ++i) x.segment<3>(3 * i) = point(cost.degree() + i);
  EXPECT_EQ(cost.evaluate(x, g), 0.0);
}

TEST(SoftLimitBarrier, ContinuousC1AndMatchesDefinition) {
  const double cap = 3.0;
  double d = 0.0;
  EXPECT_EQ(soft_limit_barrier(-1.0, cap, &d), 0.0);
  EXPECT_EQ(d, 0.0);
  // Inside the cap: e^x - 1 - x exactly.
  EXPECT_NEAR(soft_limit_barrier(1.5, cap, &d), std::exp(1.5) - 2.5, 1e-14);
  EXPECT_NEAR(d, std::exp(1.5) - 1.0, 1e-14);
  // Continuity of value and slope at 0 and at the cap; slope = finite difference.
  const double eps = 1e-7;
  for (double x0 : {0.0, cap}) {
    double dl = 0.0, dr = 0.0;
    const double left = soft_limit_barrier(x0 - eps, cap, &dl);
    const double right = soft_limit_barrier(x0 + eps, cap, &dr);
    EXPECT_NEAR(left, right, 1e-5 * std::max(1.0, right)) << x0;
    EXPECT_NEAR(dl, dr, 1e-5 * std::max(1.0, dr)) << x0;
  }
  for (double x0 : {0.3, 2.0, 3.5, 10.0, 1e6}) {
    double dd = 0.0;
    soft_limit_barrier(x0, cap, &dd);
    double u = 0.0;
    const double h = 1e-6 * std::max(1.0, x0);
    const double fd =
        (soft_limit_barrier(x0 + h, cap, &u) - soft_limit_barrier(x0 - h, cap, &u)) / (2 * h);
    EXPECT_NEAR(dd, fd, 1e-5 * std::max(1.0, std::abs(fd))) << x0;
    EXPECT_TRUE(std::isfinite(soft_limit_barrier(x0, cap, &u)));
  }
}

TEST(AnalyticDistanceField, DistancesAndGradients) {
  const AnalyticDistanceField field({{Eigen::Vector2d(0, 0), 1.0, 0.0, 4.0}},
                                    {{Eigen::Vector3d(5, -1, 0), Eigen::Vector3d(6, 1, 2)}});
  // Beside the cylinder: radial distance, radial gradient.
  auto q = field.query(Eigen::Vector3d(3, 0, 2));
  EXPECT_NEAR(q.distance, 2.0, 1e-12);  // closer to cylinder (2) than box (2 as well): both 2
  q = field.query(Eigen::Vector3d(0, -2.5, 1));
  EXPECT_NEAR(q.distance, 1.5, 1e-12);
  EXPECT_LT((q.gradient - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  // Above the cylinder top.
  q = field.query(Eigen::Vector3d(0.2, 0, 5));
  EXPECT_NEAR(q.distance, 1.0, 1e-12);
  // Inside the cylinder: negative.
  q = field.query(Eigen::Vector3d(0.5, 0, 2));
  EXPECT_NEAR(q.distance, -0.5, 1e-12);
  // Box corner region.
  q = field.query(Eigen::Vector3d(7, 2, 1));
  EXPECT_NEAR(q.distance, std::sqrt(2.0), 1e-12);
  // Gradient vs central differences at random points.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3, 8);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng) * 0.5, std::abs(u(rng)));
    const auto a = field.query(p);
    Eigen::Vector3d fd;
    const double h = 1e-7;
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e(i) = h;
      fd(i) = (field.query(p + e).distance - field.query(p - e).distance) / (2 * h);
    }
    EXPECT_LT((a.gradient - fd).norm(), 1e-5) << p.transpose();
  }
}

// L-BFGS on the Rosenbrock function: a curved valley with the minimum at 1.
class Rosenbrock final : public Objective {
 public:
  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    double f = 0.0;
    g.setZero(x.size());
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
      const double a = x(i + 1) - x(i) * x(i), b = 1.0 - x(i);
      f += 100 * a * a + b * b;
      g(i) += -400 * a * x(i) - 2 * b;
      g(i + 1) += 200 * a;
    }
    return f;
  }
};

TEST(Lbfgs, MinimizesRosenbrockMonotonically) {
  Rosenbrock f;
  LbfgsParams p;
  p.max_iterations = 500;
  p.max_evaluations = 2000;
  p.gradient_tolerance = 1e-8;
  p.relative_decrease_tolerance = 0.0;
  LbfgsSolver solver(p);
  Eigen::VectorXd x(6);
  x << -1.2, 1, -1.2, 1, -1.2, 1;
  double previous = std::numeric_limits<double>::infinity();
  bool monotone = true;
  const LbfgsResult r = solver.minimize(f, x, [&](int, double cost) {
    monotone = monotone && cost < previous;
    previous = cost;
    return true;
  });
  EXPECT_TRUE(monotone);
  EXPECT_EQ(r.status, LbfgsStatus::kGradientConverged) << to_string(r.status);
  EXPECT_LT((x - Eigen::VectorXd::Ones(6)).norm(), 1e-6);
}

// A convex quadratic: L-BFGS must reach the exact solution of A x = b.
class Quadratic final : public Objective {
 public:
  Quadratic(Eigen::MatrixXd a, Eigen::VectorXd b) : a_(std::move(a)), b_(std::move(b)) {}
  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    g = a_ * x - b_;
    return 0.5 * x.dot(a_ * x) - b_.dot(x);
  }
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_;
};

TEST(Lbfgs, SolvesQuadraticAndHonoursStopRequest) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd m(12, 12);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = n(rng);
  const Eigen::MatrixXd a = m * m.transpose() + Eigen::MatrixXd::Identity(12, 12);
  Eigen::VectorXd b(12);
  for (int i = 0; i < 12; ++i) b(i) = n(rng);
  Quadratic f(a, b);
  LbfgsParams p;
  p.max_iterations = 300;
  p.max_evaluations = 1000;
  p.gradient_tolerance = 1e-10;
  p.relative_decrease_tolerance = 0.0;
  LbfgsSolver solver(p);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
  solver.minimize(f, x);
  const Eigen::VectorXd exact = a.ldlt().solve(b);
  EXPECT_LT((x - exact).norm(), 1e-6 * exact.norm());

  Eigen::VectorXd y = Eigen::VectorXd::Zero(12);
  const LbfgsResult stopped = solver.minimize(f, y, [](int k, double) { return k < 3; });
  EXPECT_EQ(stopped.status, LbfgsStatus::kStopRequested);
  EXPECT_EQ(stopped.iterations, 3);
  EXPECT_LT(stopped.cost, stopped.initial_cost);
}

}  // namespace
}  // namespace swarm::planner
