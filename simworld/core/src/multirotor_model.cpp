#include "swarm/simworld/multirotor_model.hpp"

#include <cmath>

namespace swarm::simworld {

using vehicle::kGravity_m_s2;

namespace {

// Runs before any fixed-capacity member is sized from the vehicle.
const vehicle::VehicleParams& checked(const vehicle::VehicleParams& vehicle) {
  if (vehicle.rotor_count() > kMaxRotors) {
    throw ConfigError("vehicle '" + vehicle.name + "': at most " + std::to_string(kMaxRotors) +
                      " rotors are supported, got " + std::to_string(vehicle.rotor_count()));
  }
  return vehicle;
}

}  // namespace

MultirotorModel::MultirotorModel(const vehicle::VehicleParams& vehicle)
    : vehicle_(checked(vehicle)),
      allocation_(vehicle.allocation_matrix()),
      rotor_positions_(3, vehicle.rotor_count()),
      inertia_(vehicle.inertia_diag_kg_m2),
      inverse_inertia_(vehicle.inertia_diag_kg_m2.cwiseInverse()) {
  for (int i = 0; i < vehicle.rotor_count(); ++i) {
    rotor_positions_.col(i) = vehicle.rotors[static_cast<std::size_t>(i)].position_body();
  }
}

RotorVector MultirotorModel::clamp_command(const RotorVector& command) const {
  return command.cwiseMax(0.0).cwiseMin(vehicle_.max_rotor_speed_rad_s);
}

double MultirotorModel::collective_thrust(const RotorVector& speeds) const {
  return vehicle_.motor_constant_n_s2 * speeds.squaredNorm();
}

void MultirotorModel::forces(const FlightState& s, const Eigen::Matrix3d& rotation,
                             const Eigen::Vector3d& wind_m_s, Eigen::Vector3d& force_world,
                             Eigen::Vector3d& torque_body) const {
  const RotorVector speeds_squared = s.rotor_speeds.cwiseAbs2();
  const Eigen::Vector4d wrench = allocation_ * speeds_squared;
  const Eigen::Vector3d air_velocity_world = s.velocity - wind_m_s;
  const Eigen::Vector3d air_velocity_body = rotation.transpose() * air_velocity_world;
  // Rotor drag and rolling moment act on the velocity in the rotor plane.
  const Eigen::Vector3d in_plane(air_velocity_body.x(), air_velocity_body.y(), 0.0);
  const RotorVector abs_speeds = s.rotor_speeds.cwiseAbs();
  const double speed_sum = abs_speeds.sum();
  const Eigen::Vector3d rotor_drag_body =
      -vehicle_.rotor_drag_coefficient_n_s_m * speed_sum * in_plane;
  // Sum_i r_i x (-c |w_i| v) = -(c Sum_i |w_i| r_i) x v.
  const Eigen::Vector3d weighted_arm = rotor_positions_ * abs_speeds;
  torque_body = wrench.head<3>() +
                (-vehicle_.rotor_drag_coefficient_n_s_m * weighted_arm).cross(in_plane) -
                vehicle_.rolling_moment_coefficient_n_s * speed_sum * in_plane;
  const Eigen::Vector3d body_force =
      Eigen::Vector3d(0.0, 0.0, wrench[vehicle::kThrust]) + rotor_drag_body;
  force_world = rotation * body_force - vehicle_.body_drag_coefficient_kg_m *
                                            air_velocity_world.norm() * air_velocity_world;
  force_world.z() -= vehicle_.mass_kg * kGravity_m_s2;
}

MultirotorModel::Derivative MultirotorModel::derivative(const FlightState& s,
                                                        const RotorVector& command,
                                                        const RotorVector& inverse_tau,
                                                        const Eigen::Vector3d& wind_m_s) const {
  // Intermediate RK4 states carry unnormalised quaternions; the rotation
  // used for forces must still be a rotation.
  const Eigen::Quaterniond q = s.orientation.normalized();
  const Eigen::Matrix3d rotation = q.toRotationMatrix();
  Eigen::Vector3d force_world;
  Eigen::Vector3d torque_body;
  forces(s, rotation, wind_m_s, force_world, torque_body);

  Derivative d;
  d.position = s.velocity;
  d.velocity = force_world / vehicle_.mass_kg;
  const Eigen::Vector3d& w = s.angular_velocity_body;
  // q_dot = 1/2 q (x) (0, w), on the unnormalised state quaternion.
  const Eigen::Quaterniond q_dot(s.orientation * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z()));
  d.orientation = 0.5 * q_dot.coeffs();
  d.angular_velocity =
      inverse_inertia_.cwiseProduct(torque_body - w.cross(inertia_.cwiseProduct(w)));
  d.rotor_speeds = (command - s.rotor_speeds).cwiseProduct(inverse_tau);
  return d;
}

FlightState MultirotorModel::advance(const FlightState& s, const Derivative& d, double h) {
  FlightState out;
  out.position = s.position + h * d.position;
  out.velocity = s.velocity + h * d.velocity;
  out.orientation.coeffs() = s.orientation.coeffs() + h * d.orientation;
  out.angular_velocity_body = s.angular_velocity_body + h * d.angular_velocity;
  out.rotor_speeds = s.rotor_speeds + h * d.rotor_speeds;
  return out;
}

void MultirotorModel::rk4_step(FlightState& s, const RotorVector& raw_command,
                               const Eigen::Vector3d& wind_m_s, double dt) const {
  const RotorVector command = clamp_command(raw_command);
  RotorVector inverse_tau(command.size());
  for (int i = 0; i < command.size(); ++i) {
    const bool speeding_up = command[i] >= s.rotor_speeds[i];
    inverse_tau[i] =
        1.0 / (speeding_up ? vehicle_.time_constant_up_s : vehicle_.time_constant_down_s);
  }
  const Derivative k1 = derivative(s, command, inverse_tau, wind_m_s);
  const Derivative k2 = derivative(advance(s, k1, 0.5 * dt), command, inverse_tau, wind_m_s);
  const Derivative k3 = derivative(advance(s, k2, 0.5 * dt), command, inverse_tau, wind_m_s);
  const Derivative k4 = derivative(advance(s, k3, dt), command, inverse_tau, wind_m_s);
  const double sixth = dt / 6.0;
  s.position += sixth * (k1.position + 2.0 * k2.position + 2.0 * k3.position + k4.position);
  s.velocity += sixth * (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity);
  s.orientation.coeffs() +=
      sixth * (k1.orientation + 2.0 * k2.orientation + 2.0 * k3.orientation + k4.orientation);
  s.orientation.normalize();
  s.angular_velocity_body += sixth * (k1.angular_velocity + 2.0 * k2.angular_velocity +
                                      2.0 * k3.angular_velocity + k4.angular_velocity);
  s.rotor_speeds +=
      sixth * (k1.rotor_speeds + 2.0 * k2.rotor_speeds + 2.0 * k3.rotor_speeds + k4.rotor_speeds);
  // The exact solution never leaves [0, max]; keep rounding from doing so.
  s.rotor_speeds = clamp_command(s.rotor_speeds);
}

void MultirotorModel::motor_step(RotorVector& speeds, const RotorVector& raw_command,
                                 double dt) const {
  const RotorVector command = clamp_command(raw_command);
  for (int i = 0; i < speeds.size(); ++i) {
    const double tau =
        command[i] >= speeds[i] ? vehicle_.time_constant_up_s : vehicle_.time_constant_down_s;
    speeds[i] = command[i] + (speeds[i] - command[i]) * std::exp(-dt / tau);
  }
}

Eigen::Vector3d MultirotorModel::specific_force_body(const FlightState& s,
                                                     const Eigen::Vector3d& wind_m_s) const {
  const Eigen::Matrix3d rotation = s.orientation.toRotationMatrix();
  Eigen::Vector3d force_world;
  Eigen::Vector3d torque_body;
  forces(s, rotation, wind_m_s, force_world, torque_body);
  force_world.z() += vehicle_.mass_kg * kGravity_m_s2;
  return rotation.transpose() * force_world / vehicle_.mass_kg;
}

}  // namespace swarm::simworld
