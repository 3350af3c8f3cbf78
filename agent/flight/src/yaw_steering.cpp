#include "swarm/flight/yaw_steering.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarm::agent {

void YawSteeringParams::load(const ConfigNode& node) {
  node.read("follow_velocity", follow_velocity);
  node.read("lookahead_s", lookahead_s, Bounds<double>{0.0, 10.0});
  node.read("min_speed_mps", min_speed_mps, Bounds<double>{0.0, 10.0});
  node.read("max_rate_radps", max_rate_radps, Bounds<double>{0.01, 20.0});
  node.reject_unknown_keys();
}

YawCommand steer_yaw(double current_yaw, const Eigen::Vector3d& velocity_ahead, double dt,
                     const YawSteeringParams& params) {
  YawCommand out{current_yaw, 0.0};
  const double speed = velocity_ahead.head<2>().norm();
  if (!(dt > 0.0) || !(speed >= params.min_speed_mps) || speed == 0.0) return out;
  const double target = std::atan2(velocity_ahead.y(), velocity_ahead.x());
  // Shortest signed angle from current to target, in (-pi, pi].
  const double error = std::remainder(target - current_yaw, 2.0 * std::numbers::pi);
  const double step = std::clamp(error, -params.max_rate_radps * dt, params.max_rate_radps * dt);
  out.yaw_rad = std::remainder(current_yaw + step, 2.0 * std::numbers::pi);
  out.rate_radps = step / dt;
  return out;
}

}  // namespace swarm::agent
