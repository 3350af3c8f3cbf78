// Geometric tracking controller on SE(3) (Lee, Leok & McClamroch 2010,
// "Geometric tracking control of a quadrotor UAV on SE(3)"), structured as
// RotorS's LeePositionController (Furrer et al. 2016): reference position,
// velocity, acceleration (+ jerk, yaw, yaw rate) -> desired force -> desired
// attitude -> body torques -> rotor speeds through the vehicle's allocation
// matrix (pseudo-inverse).
//
// Additions to RotorS, each documented at its use:
// - the desired thrust direction is tilt-limited and the collective thrust
//   clamped to what the rotors can give;
// - allocation saturation gives up yaw torque first, then clamps rotors;
// - an optional position integral, frozen while any limit is active
//   (conditional integration: no windup) and bounded;
// - optional feed-forward of the RotorS rotor drag (linear in the in-plane
//   airspeed) so that tracking at speed has no steady lag;
// - angular-velocity feed-forward from the reference jerk (differential
//   flatness, Mellinger & Kumar 2011) and the gyroscopic term omega x J omega.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "swarm/common/config.hpp"
#include "swarm/vehicle/vehicle_params.hpp"

namespace swarm::agent {

inline constexpr int kMaxControllerRotors = 8;
using RotorSpeeds =
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxControllerRotors, 1>;

struct GeometricControllerParams {
  // Defaults: RotorS lee_controller_hummingbird.yaml.
  Eigen::Vector3d position_gain{6.0, 6.0, 6.0};           // N/m
  Eigen::Vector3d velocity_gain{4.7, 4.7, 4.7};           // N s/m
  Eigen::Vector3d attitude_gain{3.0, 3.0, 0.035};         // N m/rad (divided by J as in RotorS)
  Eigen::Vector3d angular_rate_gain{0.52, 0.52, 0.025};   // N m s/rad
  Eigen::Vector3d position_integral_gain{0.0, 0.0, 0.0};  // N/(m s), 0 = off (RotorS has none)
  double max_integral_force_n = 1.0;  // N per axis, bound of the integral's contribution
  double max_tilt_rad = 0.7;          // rad, bound of the desired thrust direction from vertical
  // Collective thrust bounds as fractions of the rotors' maximum.
  double min_thrust_fraction = 0.05;
  double max_thrust_fraction = 0.95;
  bool rotor_drag_compensation = true;

  void load(const ConfigNode& node);
  void validate() const;
};

struct ControllerState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               // m/s, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d angular_velocity_body = Eigen::Vector3d::Zero();  // rad/s
};

struct ControlReference {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();          // m/s^3 (zero if unknown)
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
};

struct ControlOutput {
  RotorSpeeds rotor_speeds;                               // rad/s, vehicle rotor order
  double thrust_n = 0.0;                                  // N, collective, commanded
  Eigen::Vector3d torque_body = Eigen::Vector3d::Zero();  // N m, commanded
  Eigen::Quaterniond desired_orientation = Eigen::Quaterniond::Identity();
  bool tilt_limited = false;
  bool thrust_limited = false;
  bool rotors_saturated = false;  // allocation clamped (after dropping yaw torque)
  bool yaw_torque_reduced = false;
  bool saturated() const { return tilt_limited || thrust_limited || rotors_saturated; }
};

class GeometricController {
 public:
  // Throws ConfigError if the parameters are invalid or the vehicle has more
  // than kMaxControllerRotors rotors.
  GeometricController(const vehicle::VehicleParams& vehicle,
                      const GeometricControllerParams& params);

  // One control step (dt > 0, the time since the previous step, for the
  // integral). Never throws, never allocates; non-finite inputs give zero
  // rotor speeds with every saturation flag set.
  ControlOutput compute(const ControllerState& state, const ControlReference& reference, double dt);
  void reset() { integral_m_s_.setZero(); }
  const Eigen::Vector3d& integral() const { return integral_m_s_; }

 private:
  // Rotor speeds squared for a wrench, with yaw priority lowest.
  RotorSpeeds allocate(const Eigen::Vector3d& torque, double thrust, ControlOutput& out) const;

  GeometricControllerParams params_;
  double mass_kg_ = 1.0;
  Eigen::Vector3d inertia_ = Eigen::Vector3d::Ones();
  int rotors_ = 4;
  double max_rotor_speed_sq_ = 1.0;
  double max_thrust_n_ = 1.0;
  double drag_coefficient_n_s_m_ = 0.0;  // linear rotor drag at hover speed, all rotors
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::ColMajor, kMaxControllerRotors, 4>
      allocation_pinv_;
  Eigen::Vector3d integral_m_s_ = Eigen::Vector3d::Zero();
  bool previous_saturated_ = false;
};

}  // namespace swarm::agent
