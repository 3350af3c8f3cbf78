// Matrix form of one segment of a uniform B-spline (Qin 2000, "General matrix
// representations for B-splines"). On segment i, with normalized time
// s = (t - t_i) / dt in [0, 1] and degree p,
//   p(s) = [1 s s^2 ... s^p] * M * [P_i ... P_{i+p}]^T,
// so every derivative of the position is a fixed linear combination of the
// p + 1 control points of the segment. The planner relies on that linearity:
// the gradient of any cost of p^(r)(t) with respect to P_{i+j} is the weight
// w_j times the cost's gradient with respect to p^(r)(t).
#pragma once

#include <Eigen/Core>

namespace swarm::bspline {

inline constexpr int kMinDegree = 1;
// Highest supported degree: quintic is the highest a quadrotor planner uses
// (snap-continuous); the fixed-capacity types below are sized for it.
inline constexpr int kMaxDegree = 5;
inline constexpr int kMaxBasisSize = kMaxDegree + 1;

// Fixed-capacity dynamic types: no heap allocation in the hot loops.
using BasisMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBasisSize, kMaxBasisSize>;
using BasisWeights = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBasisSize, 1>;

class SegmentBasis {
 public:
  // Throws std::invalid_argument if degree is outside [kMinDegree, kMaxDegree].
  explicit SegmentBasis(int degree);

  int degree() const { return degree_; }
  // (p+1) x (p+1): row k multiplies s^k, column j the control point P_{i+j}.
  const BasisMatrix& matrix() const { return matrix_; }

  // Weights w_j (j = 0..p) with d^order p / dt^order = sum_j w_j P_{i+j} at
  // normalized time s of a segment of length knot_interval_s. Orders above
  // the degree give zero weights.
  BasisWeights weights(double s, int order, double knot_interval_s) const;

 private:
  int degree_;
  BasisMatrix matrix_;
};

}  // namespace swarm::bspline
