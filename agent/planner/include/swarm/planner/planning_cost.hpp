// The local planner's cost (paper Eq. 1) over the free control points of a
// uniform B-spline, with its analytic gradient:
//   L = L_c + L_ep + L_s + L_fs + L_fa + L_j
//   L_c  = lambda_c sum_k h (d(p_k) - tau)^2            where d(p_k) < tau     (Eq. 2)
//   L_ep = lambda_p |p_glob(t_f) - p(t_f)|^2 + lambda_v |v_glob(t_f) - v(t_f)|^2 (Eq. 3)
//   L_s  = sum_r w_r sum_k h b(|p^(r)_k|^2 / max_r^2 - 1), r = 1, 2, 3       (Eq. 4)
//   L_fs = lambda_fs sum_{j=0}^{K} f(p(t0 + jT), peers(t0 + jT))              (Eq. 5)
//   L_fa = lambda_fa (1/m) sum_k sum_peers max(D_r^2 - |p_k - p_peer,k|^2, 0)^3 (Eq. 6)
//   L_j  = lambda_j sum_k h |jerk_k|^2        (smoothness; Fast-Planner family)
//   L_tr = lambda_tr sum_k h s_k |p_k - p_glob(t_k)|^2  (s_k in [0, 1])
//   L_alt, L_vis: altitude band and camera visibility (planner_params.hpp)
// The integrals use the midpoint rule: m samples per segment at
// s = (q + 1/2) / m, weight h = T / m. L_fa uses the same samples, scaled by
// 1/m so that lambda_fa keeps the meaning of the paper's sum over the K + 1
// knot times while a fast head-on approach cannot slip between two knots.
//
// Soft-limit barrier b(x) (numerically safe form of the paper's exp): the
// paper's b = exp(|p^(r)|^2 - max^2) jumps from 0 to 1 at the limit and mixes
// units inside exp (m^2/s^2 for velocity, m^2/s^6 for jerk), so a jerk excess
// of a few m/s^3 overflows. Here x is the relative excess of the squared
// magnitude, and b(x) = e^x - 1 - x for 0 < x <= c: continuous with a
// continuous first derivative at the limit (the Taylor terms removed), growing
// exponentially as in the paper. Past the cap c the second-order Taylor
// continuation b(c) + b'(c)(x - c) + b''(c)(x - c)^2 / 2 keeps it finite and
// convex for any input.
//
// Nothing here reads a clock or allocates per evaluation; the distance field
// is the only virtual call.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "swarm/bspline/segment_basis.hpp"
#include "swarm/formation/laplacian_similarity.hpp"
#include "swarm/planner/distance_field.hpp"
#include "swarm/planner/lbfgs.hpp"
#include "swarm/planner/planner_params.hpp"
#include "swarm/planner/reference_source.hpp"

namespace swarm::planner {

enum CostTerm : unsigned {
  kCollisionTerm = 1u << 0,
  kEndpointTerm = 1u << 1,
  kLimitTerm = 1u << 2,
  kFormationTerm = 1u << 3,
  kAvoidanceTerm = 1u << 4,
  kSmoothnessTerm = 1u << 5,
  kAltitudeTerm = 1u << 6,
  kVisibilityTerm = 1u << 7,
  kTrackingTerm = 1u << 8,
  kAllTerms = (1u << 9) - 1,
};

struct CostBreakdown {
  double collision = 0.0;
  double endpoint = 0.0;
  double limits = 0.0;
  double formation = 0.0;
  double avoidance = 0.0;
  double smoothness = 0.0;
  double altitude = 0.0;
  double visibility = 0.0;
  double tracking = 0.0;
  double total() const {
    return collision + endpoint + limits + formation + avoidance + smoothness + altitude +
           visibility + tracking;
  }
};

// The barrier above; writes b'(x) to *derivative.
double soft_limit_barrier(double x, double cap, double* derivative);

// Everything one replan's cost depends on besides the free control points.
struct ProblemSetup {
  double start_time_s = 0.0;             // t0: start of the new spline (= sample time origin)
  Eigen::Matrix3Xd fixed_points;         // 3 x degree: continuity with the current state
  ReferenceSample goal;                  // global reference at t_f = t0 + K T
  const DistanceField* field = nullptr;  // null: no obstacle information, no L_c
  // L_fa: per peer, its predicted positions at the sample times (3 x K m).
  std::vector<Eigen::Matrix3Xd> peer_positions;
  // L_fs: metric over the members present (self included); null: no L_fs.
  formation::LaplacianSimilarity* formation_metric = nullptr;
  int formation_own_column = 0;
  // Per knot time j = 0..K: member positions (3 x members); the own column is
  // overwritten with p(t0 + jT) at every evaluation.
  std::vector<Eigen::Matrix3Xd> formation_positions;
  // Altitude corridor: per sample time, the band [low, high] of z [m] the
  // plan should stay in (empty: no altitude term).
  std::vector<double> altitude_low;
  std::vector<double> altitude_high;
  // Per sample time, the altitude the hold pulls to (empty: no hold).
  std::vector<double> altitude_target;
  // L_tr: the global reference at the sample times (3 x K m; empty: off)
  // and the pull's scale s_k there (K m values in [0, 1]; empty: all 1).
  Eigen::Matrix3Xd track_target;
  std::vector<double> track_scale;
  // Visibility: unit horizontal direction the camera looks along at t0
  // (zero: unknown, no visibility term).
  Eigen::Vector2d camera_heading = Eigen::Vector2d::Zero();
};

class PlanningCost final : public Objective {
 public:
  explicit PlanningCost(const PlannerParams& params);

  int degree() const { return degree_; }
  int segment_count() const { return segments_; }
  int control_point_count() const { return segments_ + degree_; }
  int free_point_count() const { return segments_; }  // n - degree
  int variable_count() const { return 3 * segments_; }
  int sample_count() const { return segments_ * samples_per_segment_; }
  // Absolute time of quadrature sample k (0 <= k < sample_count()).
  double sample_time(int k) const;
  double knot_time(int j) const { return setup_.start_time_s + j * knot_interval_; }
  double end_time() const { return knot_time(segments_); }

  // Takes the replan's data; fixed_points must be 3 x degree, the peer and
  // formation matrices sized as documented (checked with assertions).
  void set_problem(ProblemSetup setup);
  const ProblemSetup& problem() const { return setup_; }
  ProblemSetup& mutable_problem() { return setup_; }

  // Which terms evaluate() includes (CostTerm bits; default kAllTerms).
  void set_terms(unsigned terms) { terms_ = terms; }
  unsigned terms() const { return terms_; }

  // Multipliers on the configured weights of the safety terms (1 = as
  // configured): the planner raises the one whose check failed and
  // re-optimizes (LocalPlanner, penalty rounds). Reset by set_problem.
  struct PenaltyScale {
    double collision = 1.0;
    double limits = 1.0;
    double avoidance = 1.0;
  };
  void set_penalty_scale(const PenaltyScale& scale) { penalty_ = scale; }
  const PenaltyScale& penalty_scale() const { return penalty_; }

  // Full control points (fixed prefix + free) from the optimization variables.
  Eigen::Matrix3Xd control_points(const Eigen::VectorXd& x) const;
  // Optimization variables of full control points (drops the fixed prefix).
  Eigen::VectorXd variables(const Eigen::Matrix3Xd& control_points) const;

  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) override;
  // evaluate() with the per-term values.
  double evaluate_terms(const Eigen::VectorXd& x, Eigen::VectorXd& gradient,
                        CostBreakdown& breakdown);

 private:
  using SegmentPoints = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, bspline::kMaxBasisSize>;
  static constexpr int kOrders = 4;  // position, velocity, acceleration, jerk

  void add_sample_costs(CostBreakdown& c);
  void add_endpoint_cost(CostBreakdown& c);
  void add_formation_cost(CostBreakdown& c);

  PlannerParams params_;
  int degree_;
  int segments_;
  int samples_per_segment_;
  double knot_interval_;
  double quadrature_weight_;  // h = T / m [s]
  bspline::SegmentBasis basis_;
  // weights_[q][r]: basis weights of derivative r at midpoint sample q.
  std::vector<std::array<bspline::BasisWeights, kOrders>> sample_weights_;
  std::array<bspline::BasisWeights, 2> start_weights_;  // s = 0, orders 0 and 1
  std::array<bspline::BasisWeights, 2> end_weights_;    // s = 1, orders 0 and 1
  ProblemSetup setup_;
  unsigned terms_ = kAllTerms;
  PenaltyScale penalty_;
  // Work buffers (sized once in the constructor).
  Eigen::Matrix3Xd points_;
  Eigen::Matrix3Xd points_gradient_;
  Eigen::Matrix3Xd formation_gradient_;
};

}  // namespace swarm::planner
