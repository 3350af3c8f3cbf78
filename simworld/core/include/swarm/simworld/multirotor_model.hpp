// 6-DOF multirotor plant (RotorS model, Furrer et al. 2016): rigid body with
// quaternion attitude, per-rotor first-order motor lag with separate up/down
// time constants, thrust k w^2 and drag torque (via the allocation matrix),
// rotor drag and rolling moment on the air-relative velocity, optional
// quadratic fuselage drag, gravity. Integrated with classical RK4.
// Ground contact is not modelled here (Simulation owns it).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "swarm/vehicle/vehicle_params.hpp"

namespace swarm::simworld {

inline constexpr int kMaxRotors = 8;
// Rotor-indexed vectors without heap allocation.
using RotorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxRotors, 1>;

struct FlightState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               // m/s, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d angular_velocity_body = Eigen::Vector3d::Zero();  // rad/s
  RotorVector rotor_speeds;                                         // rad/s
};

class MultirotorModel {
 public:
  // Requires vehicle.validate() to pass; throws ConfigError for more than
  // kMaxRotors rotors.
  explicit MultirotorModel(const vehicle::VehicleParams& vehicle);

  // One RK4 step of `dt` seconds with the rotor commands (clamped to
  // [0, max]) and the wind held constant over the step. Each rotor's time
  // constant is chosen once per step from the sign of (command - speed).
  void rk4_step(FlightState& state, const RotorVector& command, const Eigen::Vector3d& wind_m_s,
                double dt) const;
  // Motor lag alone, integrated exactly (used while the body rests on the ground).
  void motor_step(RotorVector& speeds, const RotorVector& command, double dt) const;

  // Non-gravitational force per unit mass in the body frame (accelerometer).
  Eigen::Vector3d specific_force_body(const FlightState& state,
                                      const Eigen::Vector3d& wind_m_s) const;
  // Collective thrust (N) of the given rotor speeds.
  double collective_thrust(const RotorVector& speeds) const;
  RotorVector clamp_command(const RotorVector& command) const;

  const vehicle::VehicleParams& vehicle() const { return vehicle_; }
  const Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRotors>& allocation() const {
    return allocation_;
  }

 private:
  struct Derivative {
    Eigen::Vector3d position;
    Eigen::Vector3d velocity;
    Eigen::Vector4d orientation;  // d/dt of (x, y, z, w) coefficients
    Eigen::Vector3d angular_velocity;
    RotorVector rotor_speeds;
  };
  // Total force in the world frame (with gravity) and torque in the body frame.
  void forces(const FlightState& state, const Eigen::Matrix3d& rotation,
              const Eigen::Vector3d& wind_m_s, Eigen::Vector3d& force_world,
              Eigen::Vector3d& torque_body) const;
  Derivative derivative(const FlightState& state, const RotorVector& command,
                        const RotorVector& inverse_tau, const Eigen::Vector3d& wind_m_s) const;
  static FlightState advance(const FlightState& state, const Derivative& d, double h);

  vehicle::VehicleParams vehicle_;
  Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRotors> allocation_;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxRotors> rotor_positions_;
  Eigen::Vector3d inertia_;
  Eigen::Vector3d inverse_inertia_;
};

}  // namespace swarm::simworld
