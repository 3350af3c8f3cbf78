#include "swarm/planner/planning_cost.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

namespace swarm::planner {

double soft_limit_barrier(double x, double cap, double* derivative) {
  if (x <= 0.0) {
    *derivative = 0.0;
    return 0.0;
  }
  if (x <= cap) {
    const double e = std::exp(x);
    *derivative = e - 1.0;
    return e - 1.0 - x;
  }
  const double e = std::exp(cap);
  const double dx = x - cap;
  *derivative = (e - 1.0) + e * dx;
  return (e - 1.0 - cap) + (e - 1.0) * dx + 0.5 * e * dx * dx;
}

PlanningCost::PlanningCost(const PlannerParams& params)
    : params_(params),
      degree_(params.spline.degree),
      segments_(params.spline.segment_count),
      samples_per_segment_(params.spline.samples_per_segment),
      knot_interval_(params.spline.knot_interval_s),
      quadrature_weight_(params.spline.knot_interval_s / params.spline.samples_per_segment),
      basis_(params.spline.degree) {
  sample_weights_.resize(samples_per_segment_);
  for (int q = 0; q < samples_per_segment_; ++q) {
    const double s = (q + 0.5) / samples_per_segment_;
    for (int r = 0; r < kOrders; ++r) sample_weights_[q][r] = basis_.weights(s, r, knot_interval_);
  }
  for (int r = 0; r < 2; ++r) {
    start_weights_[r] = basis_.weights(0.0, r, knot_interval_);
    end_weights_[r] = basis_.weights(1.0, r, knot_interval_);
  }
  points_.setZero(3, control_point_count());
  points_gradient_.setZero(3, control_point_count());
  setup_.fixed_points.setZero(3, degree_);
}

double PlanningCost::sample_time(int k) const {
  const int segment = k / samples_per_segment_;
  const int q = k % samples_per_segment_;
  return setup_.start_time_s + (segment + (q + 0.5) / samples_per_segment_) * knot_interval_;
}

void PlanningCost::set_problem(ProblemSetup setup) {
  assert(setup.fixed_points.cols() == degree_);
  for ([[maybe_unused]] const auto& p : setup.peer_positions) assert(p.cols() == sample_count());
  assert(setup.altitude_low.size() == setup.altitude_high.size());
  assert(setup.altitude_low.empty() ||
         static_cast<int>(setup.altitude_low.size()) == sample_count());
  assert(setup.altitude_target.empty() ||
         static_cast<int>(setup.altitude_target.size()) == sample_count());
  assert(setup.track_target.cols() == 0 || setup.track_target.cols() == sample_count());
  assert(setup.track_scale.empty() || static_cast<int>(setup.track_scale.size()) == sample_count());
  if (setup.formation_metric) {
    assert(static_cast<int>(setup.formation_positions.size()) == segments_ + 1);
    formation_gradient_.setZero(3, setup.formation_metric->size());
  }
  setup_ = std::move(setup);
  penalty_ = PenaltyScale{};
}

Eigen::Matrix3Xd PlanningCost::control_points(const Eigen::VectorXd& x) const {
  Eigen::Matrix3Xd points(3, control_point_count());
  points.leftCols(degree_) = setup_.fixed_points;
  points.rightCols(segments_) = Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, segments_);
  return points;
}

Eigen::VectorXd PlanningCost::variables(const Eigen::Matrix3Xd& control_points) const {
  const Eigen::Matrix3Xd free = control_points.rightCols(segments_);
  return Eigen::Map<const Eigen::VectorXd>(free.data(), 3 * segments_);
}

double PlanningCost::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
  CostBreakdown breakdown;
  return evaluate_terms(x, gradient, breakdown);
}

double PlanningCost::evaluate_terms(const Eigen::VectorXd& x, Eigen::VectorXd& gradient,
                                    CostBreakdown& breakdown) {
  breakdown = CostBreakdown{};
  points_.leftCols(degree_) = setup_.fixed_points;
  points_.rightCols(segments_) = Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, segments_);
  points_gradient_.setZero();

  add_sample_costs(breakdown);
  if (terms_ & kEndpointTerm) add_endpoint_cost(breakdown);
  if ((terms_ & kFormationTerm) && setup_.formation_metric && params_.formation.weight > 0.0) {
    add_formation_cost(breakdown);
  }
  gradient.resize(variable_count());
  Eigen::Map<Eigen::Matrix3Xd>(gradient.data(), 3, segments_) =
      points_gradient_.rightCols(segments_);
  return breakdown.total();
}

void PlanningCost::add_sample_costs(CostBreakdown& c) {
  const bool collision = (terms_ & kCollisionTerm) && setup_.field && params_.collision.weight > 0;
  const bool limits = (terms_ & kLimitTerm) != 0;
  const bool avoidance =
      (terms_ & kAvoidanceTerm) && !setup_.peer_positions.empty() && params_.avoidance.weight > 0.0;
  const bool smoothness = (terms_ & kSmoothnessTerm) && params_.smoothness.jerk_weight > 0.0;
  const bool altitude =
      (terms_ & kAltitudeTerm) && !setup_.altitude_low.empty() && params_.altitude.weight > 0.0;
  const bool hold = (terms_ & kAltitudeTerm) && !setup_.altitude_target.empty() &&
                    params_.altitude.hold_weight > 0.0;
  const bool visibility = (terms_ & kVisibilityTerm) && params_.visibility.weight > 0.0 &&
                          setup_.camera_heading.squaredNorm() > 0.0;
  const bool tracking =
      (terms_ & kTrackingTerm) && setup_.track_target.cols() > 0 && params_.tracking.weight > 0.0;
  if (!collision && !limits && !avoidance && !smoothness && !altitude && !hold && !visibility &&
      !tracking) {
    return;
  }

  const double h = quadrature_weight_;
  const double tau = params_.collision.clearance_m;
  const double lambda_c = params_.collision.weight * penalty_.collision;
  const LimitParams& lim = params_.limits;
  const double limit_inverse_sq[3] = {1.0 / (lim.max_speed_mps * lim.max_speed_mps),
                                      1.0 / (lim.max_acceleration_mps2 * lim.max_acceleration_mps2),
                                      1.0 / (lim.max_jerk_mps3 * lim.max_jerk_mps3)};
  const double limit_weight[3] = {lim.speed_weight * penalty_.limits,
                                  lim.acceleration_weight * penalty_.limits,
                                  lim.jerk_weight * penalty_.limits};
  const double d_r_sq = params_.avoidance.distance_m * params_.avoidance.distance_m;
  const double lambda_fa = params_.avoidance.weight * penalty_.avoidance / samples_per_segment_;
  const double lambda_j = params_.smoothness.jerk_weight;
  const double lambda_alt = params_.altitude.weight;
  const double lambda_hold = params_.altitude.hold_weight;
  const double lambda_tr = params_.tracking.weight;
  const VisibilityParams& vis = params_.visibility;
  const Eigen::Vector2d heading = setup_.camera_heading;

  for (int i = 0; i < segments_; ++i) {
    const auto block = points_.middleCols(i, degree_ + 1);
    auto block_gradient = points_gradient_.middleCols(i, degree_ + 1);
    for (int q = 0; q < samples_per_segment_; ++q) {
      const auto& w = sample_weights_[q];
      const int k = i * samples_per_segment_ + q;
      Eigen::Vector3d derivative_gradient[kOrders];
      for (auto& g : derivative_gradient) g.setZero();
      bool touched = false;

      const Eigen::Vector3d position = block * w[0];
      if (collision) {
        const DistanceQuery d = setup_.field->query(position);
        const double diff = d.distance - tau;
        if (diff < 0.0) {
          c.collision += lambda_c * h * diff * diff;
          derivative_gradient[0] += 2.0 * lambda_c * h * diff * d.gradient;
          touched = true;
        }
      }
      if (altitude) {
        // Quadratic outside the band, zero inside: C^1, like L_c.
        const double z = position.z();
        const double below = setup_.altitude_low[k] - z;
        const double above = z - setup_.altitude_high[k];
        const double excess = below > 0.0 ? below : (above > 0.0 ? -above : 0.0);
        if (excess != 0.0) {
          c.altitude += lambda_alt * h * excess * excess;
          derivative_gradient[0].z() -= 2.0 * lambda_alt * h * excess;
          touched = true;
        }
      }
      if (hold) {
        const double dz = position.z() - setup_.altitude_target[k];
        c.altitude += lambda_hold * h * dz * dz;
        derivative_gradient[0].z() += 2.0 * lambda_hold * h * dz;
        touched = true;
      }
      if (tracking) {
        const double scale = setup_.track_scale.empty() ? 1.0 : setup_.track_scale[k];
        if (scale > 0.0) {
          const Eigen::Vector3d offset = position - setup_.track_target.col(k);
          c.tracking += lambda_tr * scale * h * offset.squaredNorm();
          derivative_gradient[0] += 2.0 * lambda_tr * scale * h * offset;
          touched = true;
        }
      }
      if (avoidance) {
        for (const auto& peer : setup_.peer_positions) {
          const Eigen::Vector3d offset = position - peer.col(k);
          const double excess = d_r_sq - offset.squaredNorm();
          if (excess > 0.0) {
            c.avoidance += lambda_fa * excess * excess * excess;
            derivative_gradient[0] += lambda_fa * 3.0 * excess * excess * (-2.0) * offset;
            touched = true;
          }
        }
      }
      if (visibility) {
        // The cone the camera can have swept by this sample's time.
        const double alpha =
            vis.half_fov_rad + vis.yaw_rate_radps * (sample_time(k) - setup_.start_time_s);
        const Eigen::Vector3d velocity = block * w[1];
        const Eigen::Vector2d v = velocity.head<2>();
        const double speed = v.norm();
        if (alpha < std::numbers::pi && speed > 0.0) {
          const double cos_alpha = std::cos(alpha);
          const double excess = speed * cos_alpha - heading.dot(v) - vis.free_speed_mps;
          if (excess > 0.0) {
            c.visibility += vis.weight * h * excess * excess;
            derivative_gradient[1].head<2>() +=
                2.0 * vis.weight * h * excess * (cos_alpha * v / speed - heading);
            touched = true;
          }
        }
      }
      if (limits || smoothness) {
        for (int r = 1; r < kOrders; ++r) {
          const Eigen::Vector3d value = block * w[r];
          if (limits && limit_weight[r - 1] > 0.0) {
            const double x = value.squaredNorm() * limit_inverse_sq[r - 1] - 1.0;
            double db = 0.0;
            const double b = soft_limit_barrier(x, lim.exponent_cap, &db);
            if (b > 0.0 || db > 0.0) {
              c.limits += limit_weight[r - 1] * h * b;
              derivative_gradient[r] +=
                  limit_weight[r - 1] * h * db * 2.0 * limit_inverse_sq[r - 1] * value;
              touched = true;
            }
          }
          if (smoothness && r == 3) {
            c.smoothness += lambda_j * h * value.squaredNorm();
            derivative_gradient[3] += 2.0 * lambda_j * h * value;
            touched = true;
          }
        }
      }
      if (touched) {
        for (int r = 0; r < kOrders; ++r) {
          block_gradient.noalias() += derivative_gradient[r] * w[r].transpose();
        }
      }
    }
  }
}

void PlanningCost::add_endpoint_cost(CostBreakdown& c) {
  const int last = segments_ - 1;
  const auto block = points_.middleCols(last, degree_ + 1);
  const Eigen::Vector3d position_error = block * end_weights_[0] - setup_.goal.position;
  const Eigen::Vector3d velocity_error = block * end_weights_[1] - setup_.goal.velocity;
  const double lp = params_.endpoint.position_weight;
  const double lv = params_.endpoint.velocity_weight;
  c.endpoint += lp * position_error.squaredNorm() + lv * velocity_error.squaredNorm();
  points_gradient_.middleCols(last, degree_ + 1).noalias() +=
      (2.0 * lp * position_error) * end_weights_[0].transpose() +
      (2.0 * lv * velocity_error) * end_weights_[1].transpose();
}

void PlanningCost::add_formation_cost(CostBreakdown& c) {
  const double lambda = params_.formation.weight;
  const int own = setup_.formation_own_column;
  for (int j = 0; j <= segments_; ++j) {
    // Knot j is s = 0 of segment j, or s = 1 of the last segment for j = K.
    const int segment = j < segments_ ? j : segments_ - 1;
    const auto& w = j < segments_ ? start_weights_[0] : end_weights_[0];
    const auto block = points_.middleCols(segment, degree_ + 1);
    Eigen::Matrix3Xd& positions = setup_.formation_positions[j];
    positions.col(own) = block * w;
    const double f = setup_.formation_metric->value_and_gradient(positions, formation_gradient_);
    if (!std::isfinite(f)) continue;  // degenerate (all coincide): no information
    c.formation += lambda * f;
    points_gradient_.middleCols(segment, degree_ + 1).noalias() +=
        (lambda * formation_gradient_.col(own)) * w.transpose();
  }
}

}  // namespace swarm::planner
