// The simulated flight controller's "land" failsafe: brakes horizontally,
// descends at a fixed speed with the attitude held level-ish, keeps the yaw,
// and cuts the motors once landed. A geometric attitude controller (Lee,
// Leok, McClamroch 2010, as in RotorS's lee_position_controller) maps the
// desired acceleration to body torques; the allocation matrix maps torques and
// thrust to rotor speeds.
#pragma once

#include <Eigen/Core>

#include "swarm/simworld/multirotor_model.hpp"
#include "swarm/simworld/simulation_params.hpp"

namespace swarm::simworld {

class FailsafeController {
 public:
  FailsafeController(const FailsafeParams& params, const MultirotorModel& model);

  // Rotor speed command (rad/s) for the current state; zeros when landed.
  RotorVector command(const FlightState& state, bool landed) const;

 private:
  FailsafeParams params_;
  double mass_kg_;
  Eigen::Vector3d inertia_;
  double max_rotor_speed_rad_s_;
  // Maps [torque (3); thrust] to squared rotor speeds (least-norm inverse).
  Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxRotors, 4> wrench_to_speeds_squared_;
};

}  // namespace swarm::simworld
