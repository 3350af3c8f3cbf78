#include "swarm/agent/geometric_controller.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::agent {
namespace {

Eigen::Vector3d vee(const Eigen::Matrix3d& m) { return {m(2, 1), m(0, 2), m(1, 0)}; }

// Smallest collective thrust direction z-component used when the commanded
// force points down or sideways (N): keeps b3 defined and the UAV upright.
constexpr double kMinUpwardForceFraction = 0.1;

}  // namespace

void GeometricControllerParams::load(const ConfigNode& node) {
  node.read("position_gain", position_gain, Bounds<double>{0.0, 100.0});
  node.read("velocity_gain", velocity_gain, Bounds<double>{0.0, 100.0});
  node.read("attitude_gain", attitude_gain, Bounds<double>{0.0, 100.0});
  node.read("angular_rate_gain", angular_rate_gain, Bounds<double>{0.0, 100.0});
  node.read("position_integral_gain", position_integral_gain, Bounds<double>{0.0, 100.0});
  node.read("max_integral_force_n", max_integral_force_n, Bounds<double>{0.0, 100.0});
  node.read("max_tilt_rad", max_tilt_rad, Bounds<double>{0.05, 1.4});
  node.read("min_thrust_fraction", min_thrust_fraction, Bounds<double>{0.0, 0.5});
  node.read("max_thrust_fraction", max_thrust_fraction, Bounds<double>{0.5, 1.0});
  node.read("rotor_drag_compensation", rotor_drag_compensation);
  node.reject_unknown_keys();
  validate();
}

void GeometricControllerParams::validate() const {
  if ((position_gain.array() <= 0.0).any() || (velocity_gain.array() <= 0.0).any() ||
      (attitude_gain.array() <= 0.0).any() || (angular_rate_gain.array() <= 0.0).any()) {
    throw ConfigError(
        "geometric controller: position, velocity, attitude and angular rate gains must all be > "
        "0");
  }
  if (!(min_thrust_fraction < max_thrust_fraction)) {
    throw ConfigError(
        "geometric controller: min_thrust_fraction must be below max_thrust_fraction");
  }
}

GeometricController::GeometricController(const vehicle::VehicleParams& vehicle,
                                         const GeometricControllerParams& params)
    : params_(params) {
  params_.validate();
  vehicle.validate();
  rotors_ = vehicle.rotor_count();
  if (rotors_ > kMaxControllerRotors) {
    throw ConfigError("geometric controller: at most " + std::to_string(kMaxControllerRotors) +
                      " rotors, vehicle '" + vehicle.name + "' has " + std::to_string(rotors_));
  }
  mass_kg_ = vehicle.mass_kg;
  inertia_ = vehicle.inertia_diag_kg_m2;
  max_rotor_speed_sq_ = vehicle.max_rotor_speed_rad_s * vehicle.max_rotor_speed_rad_s;
  max_thrust_n_ = rotors_ * vehicle.motor_constant_n_s2 * max_rotor_speed_sq_;
  // RotorS rotor drag F = -|w| c v_perp per rotor; near hover every rotor
  // turns at about the hover speed, so the total is linear in v_perp.
  drag_coefficient_n_s_m_ =
      rotors_ * vehicle.hover_rotor_speed_rad_s() * vehicle.rotor_drag_coefficient_n_s_m;
  const Eigen::MatrixXd a = vehicle.allocation_matrix();  // 4 x n (start-up only)
  const Eigen::MatrixXd pinv = a.transpose() * (a * a.transpose()).inverse();
  allocation_pinv_ = pinv;
}

RotorSpeeds GeometricController::allocate(const Eigen::Vector3d& torque, double thrust,
                                          ControlOutput& out) const {
  Eigen::Vector4d without_yaw(torque.x(), torque.y(), 0.0, thrust);
  const RotorSpeeds base = allocation_pinv_ * without_yaw;
  const RotorSpeeds yaw_part = allocation_pinv_.col(vehicle::kYawTorque) * torque.z();
  // Largest share s in [0, 1] of the yaw torque that keeps every rotor in
  // [0, max]: the yaw axis has the least control authority and matters
  // least for tracking, so it yields first (as PX4's mixer does).
  double share = 1.0;
  bool base_feasible = true;
  for (int i = 0; i < rotors_; ++i) {
    if (base(i) < 0.0 || base(i) > max_rotor_speed_sq_) base_feasible = false;
    const double y = yaw_part(i);
    if (y > 0.0) share = std::min(share, (max_rotor_speed_sq_ - base(i)) / y);
    if (y < 0.0) share = std::min(share, (0.0 - base(i)) / y);
  }
  if (!base_feasible) share = 0.0;
  share = std::clamp(share, 0.0, 1.0);
  out.yaw_torque_reduced = share < 1.0;
  RotorSpeeds squared = base + share * yaw_part;
  for (int i = 0; i < rotors_; ++i) {
    if (squared(i) < 0.0 || squared(i) > max_rotor_speed_sq_) out.rotors_saturated = true;
    squared(i) = std::clamp(squared(i), 0.0, max_rotor_speed_sq_);
  }
  return squared.cwiseSqrt();
}

ControlOutput GeometricController::compute(const ControllerState& state,
                                           const ControlReference& ref, double dt) {
  ControlOutput out;
  out.rotor_speeds = RotorSpeeds::Zero(rotors_);
  const bool finite = state.position.allFinite() && state.velocity.allFinite() &&
                      state.orientation.coeffs().allFinite() &&
                      state.angular_velocity_body.allFinite() && ref.position.allFinite() &&
                      ref.velocity.allFinite() && ref.acceleration.allFinite() &&
                      ref.jerk.allFinite() && std::isfinite(ref.yaw_rad) &&
                      std::isfinite(ref.yaw_rate_radps) && std::isfinite(dt);
  if (!finite || state.orientation.norm() < 0.5) {
    out.tilt_limited = out.thrust_limited = out.rotors_saturated = true;
    return out;
  }
  const Eigen::Matrix3d r = state.orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d position_error = state.position - ref.position;
  const Eigen::Vector3d velocity_error = state.velocity - ref.velocity;

  // Conditional integration: the integral only grows while no limit was
  // active in the previous step, and stays bounded (no windup).
  const bool integrating = (params_.position_integral_gain.array() > 0.0).any();
  if (integrating && !previous_saturated_ && dt > 0.0) {
    integral_m_s_ += position_error * dt;
    for (int k = 0; k < 3; ++k) {
      if (params_.position_integral_gain(k) > 0.0) {
        const double bound = params_.max_integral_force_n / params_.position_integral_gain(k);
        integral_m_s_(k) = std::clamp(integral_m_s_(k), -bound, bound);
      } else {
        integral_m_s_(k) = 0.0;
      }
    }
  }

  Eigen::Vector3d force = -position_error.cwiseProduct(params_.position_gain) -
                          velocity_error.cwiseProduct(params_.velocity_gain) -
                          integral_m_s_.cwiseProduct(params_.position_integral_gain) +
                          mass_kg_ * (ref.acceleration + vehicle::kGravity_m_s2 * e3);
  if (params_.rotor_drag_compensation) {
    // Feed-forward of the rotor drag the reference velocity will meet
    // (in-plane component of the body frame).
    const Eigen::Vector3d b3 = r.col(2);
    force += drag_coefficient_n_s_m_ * (ref.velocity - ref.velocity.dot(b3) * b3);
  }

  // Tilt limit: keep the horizontal part within tan(max_tilt) of the vertical.
  const double weight = mass_kg_ * vehicle::kGravity_m_s2;
  if (force.z() < kMinUpwardForceFraction * weight) {
    force.z() = kMinUpwardForceFraction * weight;
    out.tilt_limited = true;
  }
  const double max_horizontal = force.z() * std::tan(params_.max_tilt_rad);
  const double horizontal = force.head<2>().norm();
  if (horizontal > max_horizontal) {
    force.head<2>() *= max_horizontal / horizontal;
    out.tilt_limited = true;
  }

  const Eigen::Vector3d b3_des = force.normalized();
  const Eigen::Vector3d b1_heading(std::cos(ref.yaw_rad), std::sin(ref.yaw_rad), 0.0);
  const Eigen::Vector3d b2_des = b3_des.cross(b1_heading).normalized();
  const Eigen::Vector3d b1_des = b2_des.cross(b3_des);
  Eigen::Matrix3d r_des;
  r_des << b1_des, b2_des, b3_des;
  out.desired_orientation = Eigen::Quaterniond(r_des);

  double thrust = force.dot(r.col(2));
  const double min_thrust = params_.min_thrust_fraction * max_thrust_n_;
  const double max_thrust = params_.max_thrust_fraction * max_thrust_n_;
  if (thrust < min_thrust || thrust > max_thrust) out.thrust_limited = true;
  thrust = std::clamp(thrust, min_thrust, max_thrust);

  // Angular velocity feed-forward from the jerk: d(b3)/dt = omega x b3 with
  // d(b3)/dt = (I - b3 b3^T) m j / |F| (feedback terms neglected).
  const Eigen::Vector3d b3_rate =
      (mass_kg_ / force.norm()) * (ref.jerk - ref.jerk.dot(b3_des) * b3_des);
  const Eigen::Vector3d omega_des(-b3_rate.dot(b2_des), b3_rate.dot(b1_des),
                                  ref.yaw_rate_radps * b3_des.z());

  const Eigen::Vector3d attitude_error = 0.5 * vee(r_des.transpose() * r - r.transpose() * r_des);
  const Eigen::Vector3d rate_error =
      state.angular_velocity_body - r.transpose() * r_des * omega_des;
  const Eigen::Vector3d& w = state.angular_velocity_body;
  const Eigen::Vector3d angular_acceleration =
      -attitude_error.cwiseProduct(params_.attitude_gain.cwiseQuotient(inertia_)) -
      rate_error.cwiseProduct(params_.angular_rate_gain.cwiseQuotient(inertia_));
  const Eigen::Vector3d torque =
      inertia_.cwiseProduct(angular_acceleration) + w.cross(inertia_.cwiseProduct(w));

  out.rotor_speeds = allocate(torque, thrust, out);
  out.thrust_n = thrust;
  out.torque_body = torque;
  previous_saturated_ = out.saturated();
  return out;
}

}  // namespace swarm::agent
