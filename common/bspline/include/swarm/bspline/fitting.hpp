// Least-squares fitting of uniform B-spline control points to samples of a
// reference (e.g. a segment of the global polynomial reference).
//
// Unknowns are the control points after an optional fixed prefix (the points
// pinned by the current state for continuity). A reference that lies in the
// spline space (a polynomial of degree <= p over the domain) is reproduced
// exactly when the samples determine the spline, which holds when every
// segment carries at least p + 1 distinct samples (Schoenberg-Whitney).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <span>

#include "swarm/bspline/uniform_bspline.hpp"

namespace swarm::bspline {

struct SplineLayout {
  int degree = 3;
  double start_time_s = 0.0;
  double knot_interval_s = 1.0;  // s, > 0
  int control_point_count = 4;   // n, degree < n <= kMaxControlPoints
};

// Control points (3 x n) minimizing sum_k ||p(t_k) - samples_k||^2 with
// P_0..P_{m-1} = fixed_prefix (m = fixed_prefix.cols(), may be 0). Returns
// nullopt if the layout is invalid, the inputs are not finite, or the
// samples do not determine the free points (rank deficient).
std::optional<Eigen::Matrix3Xd> fit_control_points(
    const SplineLayout& layout, std::span<const double> times,
    const Eigen::Ref<const Eigen::Matrix3Xd>& samples,
    const Eigen::Ref<const Eigen::Matrix3Xd>& fixed_prefix);

// Convenience for set-up code: samples `reference` at samples_per_segment
// equally spaced times per segment (both ends included) and fits.
std::optional<UniformBSpline> fit_spline(const SplineLayout& layout,
                                         const std::function<Eigen::Vector3d(double)>& reference,
                                         int samples_per_segment,
                                         const Eigen::Ref<const Eigen::Matrix3Xd>& fixed_prefix);

}  // namespace swarm::bspline
