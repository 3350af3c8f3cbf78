#include "swarm/simworld/failsafe_controller.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace swarm::simworld {

using vehicle::kGravity_m_s2;

FailsafeController::FailsafeController(const FailsafeParams& params, const MultirotorModel& model)
    : params_(params),
      mass_kg_(model.vehicle().mass_kg),
      inertia_(model.vehicle().inertia_diag_kg_m2),
      max_rotor_speed_rad_s_(model.vehicle().max_rotor_speed_rad_s) {
  const Eigen::MatrixXd a = model.allocation();
  // Least-norm right inverse A^T (A A^T)^-1, as RotorS computes it.
  wrench_to_speeds_squared_ = a.transpose() * (a * a.transpose()).inverse();
}

RotorVector FailsafeController::command(const FlightState& s, bool landed) const {
  const int rotors = static_cast<int>(s.rotor_speeds.size());
  if (landed) return RotorVector::Zero(rotors);

  // Desired acceleration: brake horizontally, track the descent speed.
  Eigen::Vector3d accel(-params_.horizontal_gain_1_s * s.velocity.x(),
                        -params_.horizontal_gain_1_s * s.velocity.y(),
                        params_.vertical_gain_1_s * (-params_.descent_speed_m_s - s.velocity.z()));
  // Limit the tilt: |a_xy| <= (g + a_z) tan(max_tilt).
  const double max_horizontal =
      std::max(0.0, kGravity_m_s2 + accel.z()) * std::tan(params_.max_tilt_rad);
  const double horizontal = accel.head<2>().norm();
  if (horizontal > max_horizontal) accel.head<2>() *= max_horizontal / horizontal;
  Eigen::Vector3d thrust_world = mass_kg_ * (accel + Eigen::Vector3d(0.0, 0.0, kGravity_m_s2));

  const Eigen::Matrix3d r = s.orientation.toRotationMatrix();
  const Eigen::Vector3d b3_desired = thrust_world.normalized();
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d b2_desired = b3_desired.cross(heading).normalized();
  Eigen::Matrix3d r_desired;
  r_desired.col(0) = b2_desired.cross(b3_desired);
  r_desired.col(1) = b2_desired;
  r_desired.col(2) = b3_desired;

  // e_R = 1/2 vee(R_d^T R - R^T R_d); e_w = w (desired rate zero).
  const Eigen::Matrix3d e = 0.5 * (r_desired.transpose() * r - r.transpose() * r_desired);
  const Eigen::Vector3d attitude_error(e(2, 1), e(0, 2), e(1, 0));
  const Eigen::Vector3d& w = s.angular_velocity_body;
  const Eigen::Vector3d attitude_gain(params_.attitude_gain_1_s2, params_.attitude_gain_1_s2,
                                      params_.yaw_attitude_gain_1_s2);
  const Eigen::Vector3d rate_gain(params_.rate_gain_1_s, params_.rate_gain_1_s,
                                  params_.yaw_rate_gain_1_s);
  const Eigen::Vector3d& inertia = inertia_;
  const Eigen::Vector3d torque = inertia.cwiseProduct(-attitude_gain.cwiseProduct(attitude_error) -
                                                      rate_gain.cwiseProduct(w)) +
                                 w.cross(inertia.cwiseProduct(w));
  // Thrust along the current body z that yields the desired vertical force.
  const double thrust = thrust_world.dot(r.col(2));

  Eigen::Vector4d wrench;
  wrench << torque, std::max(0.0, thrust);
  const RotorVector speeds_squared = (wrench_to_speeds_squared_ * wrench).cwiseMax(0.0);
  return speeds_squared.cwiseSqrt().cwiseMin(max_rotor_speed_rad_s_);
}

}  // namespace swarm::simworld
