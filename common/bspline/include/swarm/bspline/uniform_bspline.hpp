// A 3D uniform B-spline trajectory of degree p (cubic by default) with n
// control points P_0..P_{n-1} and knot interval dt, in the convention of the
// swarm/trajectory message (idl/swarm.idl):
//   domain [start_time, start_time + (n - p) * dt], segment i (0 <= i < n - p)
//   covers [start_time + i dt, start_time + (i + 1) dt] and depends on
//   P_i..P_{i+p} only (local control).
// Evaluation outside the domain clamps the time into it (the first / last
// segment's value at its boundary), so a sampled peer trajectory that ended
// holds its last state; callers that need another rule apply it first.
#pragma once

#include <Eigen/Core>
#include <span>

#include "swarm/bspline/segment_basis.hpp"

namespace swarm::bspline {

// Bound of the swarm/trajectory message (idl/common.idl MAX_CONTROL_POINTS).
inline constexpr int kMaxControlPoints = 64;

// Where a time falls on the spline.
struct SegmentLocation {
  int segment = 0;          // 0 .. segment_count() - 1
  double normalized = 0.0;  // s in [0, 1]
};

class UniformBSpline {
 public:
  UniformBSpline() = default;  // empty(): no domain, evaluates to zero
  // Throws std::invalid_argument unless kMinDegree <= degree <= kMaxDegree,
  // degree < n <= kMaxControlPoints, knot_interval_s > 0 and every value is
  // finite.
  UniformBSpline(int degree, double start_time_s, double knot_interval_s,
                 Eigen::Matrix3Xd control_points);

  bool empty() const { return control_points_.cols() == 0; }
  int degree() const { return degree_; }
  double start_time() const { return start_time_s_; }
  double knot_interval() const { return knot_interval_s_; }
  double end_time() const { return start_time_s_ + segment_count() * knot_interval_s_; }
  int segment_count() const { return static_cast<int>(control_points_.cols()) - degree_; }
  int control_point_count() const { return static_cast<int>(control_points_.cols()); }
  const Eigen::Matrix3Xd& control_points() const { return control_points_; }
  const SegmentBasis& basis() const { return basis_; }

  // Segment and normalized time of t (clamped into the domain).
  SegmentLocation locate(double t) const;
  // d^order p / dt^order at t (order >= 0; above the degree: zero).
  Eigen::Vector3d evaluate(double t, int order = 0) const;
  Eigen::Vector3d evaluate_segment(int segment, double normalized, int order) const;

  // The derivative as a spline of degree p - 1 on the same domain:
  // Q_i = (P_{i+1} - P_i) / dt. Requires degree() >= 2 (a degree-0 spline is
  // not representable here); throws std::invalid_argument otherwise.
  UniformBSpline derivative() const;

 private:
  int degree_ = 3;
  double start_time_s_ = 0.0;
  double knot_interval_s_ = 1.0;
  SegmentBasis basis_{3};
  Eigen::Matrix3Xd control_points_;
};

// The first `degree` control points of a segment that starts (s = 0) with the
// given derivatives: state[r] = d^r p / dt^r for r = 0..degree-1 (position,
// velocity, acceleration for a cubic). Only these points influence those
// derivatives at s = 0 (the last basis function of a segment is s^p / p!,
// flat to order p - 1), so the map is a square invertible linear system.
// This is how a replanned spline continues the current one with C^(p-1)
// continuity. Throws std::invalid_argument if state.size() != degree.
Eigen::Matrix3Xd control_points_from_state(int degree, double knot_interval_s,
                                           std::span<const Eigen::Vector3d> state);

}  // namespace swarm::bspline
