// Multirotor vehicle model: mass, inertia, rotor layout, motor and
// aerodynamic constants, in the conventions of RotorS (Furrer et al. 2016,
// rotors_control/common.h and gazebo_motor_model.cpp), which the paper's
// experiments used.
//
// Body frame FLU: x forward, y left, z up. Rotor i sits in the body x-y plane
// at angle `angle_rad` from +x (counter-clockwise seen from above) and
// distance `arm_length_m` from the centre of mass. `direction` is +1 for a
// rotor spinning counter-clockwise seen from above, -1 for clockwise.
//
// Per rotor with speed w (rad/s, always >= 0):
//   thrust        T = motor_constant * w^2              (along body +z)
//   drag torque   Q = -direction * moment_constant * T  (about body +z)
// so that  [roll torque, pitch torque, yaw torque, collective thrust]^T
//        = allocation_matrix() * [w_0^2, ..., w_{n-1}^2]^T.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"

namespace swarm::vehicle {

// Gravity used by the plant and by every controller that compensates it.
// 9.81 m/s^2 is RotorS's kDefaultGravity (rotors_control/parameters.h).
inline constexpr double kGravity_m_s2 = 9.81;

struct Rotor {
  double angle_rad = 0.0;      // rad, position angle in the body x-y plane from +x
  double arm_length_m = 0.17;  // m, distance from the centre of mass
  int direction = 1;           // +1 counter-clockwise, -1 clockwise (seen from above)

  // Rotor hub position in the body frame (m).
  Eigen::Vector3d position_body() const;
  void load(const ConfigNode& node);
};

// Row indices of the allocation matrix / wrench vector.
enum WrenchRow : int { kRollTorque = 0, kPitchTorque = 1, kYawTorque = 2, kThrust = 3 };

struct VehicleParams {
  std::string name = "hummingbird";
  double mass_kg = 0.68;                                    // kg
  Eigen::Vector3d inertia_diag_kg_m2{0.007, 0.007, 0.012};  // kg m^2, principal axes = body axes
  double motor_constant_n_s2 = 8.54858e-6;                  // N / (rad/s)^2
  double moment_constant_m = 0.016;                         // m, drag torque per unit thrust
  double time_constant_up_s = 0.0125;                       // s, motor lag when speeding up
  double time_constant_down_s = 0.025;                      // s, motor lag when slowing down
  double max_rotor_speed_rad_s = 838.0;                     // rad/s
  // RotorS rotor drag: F = -|w| * rotor_drag_coefficient * v_perp per rotor,
  // v_perp the air-relative velocity in the rotor plane.
  double rotor_drag_coefficient_n_s_m = 8.06428e-5;  // N / ((rad/s) (m/s))
  // RotorS rolling moment: M = -|w| * rolling_moment_coefficient * v_perp.
  double rolling_moment_coefficient_n_s = 1e-6;  // N m / ((rad/s) (m/s))
  // Quadratic fuselage drag F = -c |v_air| v_air. RotorS models none (0).
  double body_drag_coefficient_kg_m = 0.0;  // kg / m
  // Collision sphere radius (the paper: UAV radius 0.3 m).
  double body_radius_m = 0.3;  // m
  // Height of the centre of mass above the ground when standing on its
  // landing gear (hummingbird body height 0.12 m / 2 plus gear).
  double landed_height_m = 0.07;  // m
  std::vector<Rotor> rotors = default_quad_x_plus();

  // The RotorS hummingbird layout: front cw, left ccw, back cw, right ccw.
  static std::vector<Rotor> default_quad_x_plus();

  // 4 x n matrix: wrench = A * (rotor speeds)^2 (see the file comment).
  Eigen::MatrixXd allocation_matrix() const;
  // Rotor speed (rad/s) at which all rotors together carry the weight.
  double hover_rotor_speed_rad_s() const;
  int rotor_count() const { return static_cast<int>(rotors.size()); }

  // Reads every key (see config/vehicles/hummingbird.yaml); throws ConfigError.
  void load(const ConfigNode& node);
  // Cross-field checks: at least 4 rotors, full-rank allocation, hover below
  // max speed; throws ConfigError.
  void validate() const;
  // load + validate of a whole file.
  static VehicleParams load_file(const std::string& path);
};

}  // namespace swarm::vehicle
