// Heading of the camera while the local planner flies: the depth camera
// looks along the body x axis, and the local map treats unseen space as
// free, so a UAV that flies sideways or backwards relative to its heading
// (catching up with its slot, dodging a trunk) plans into space it has never
// seen. In the paper's forest this is what put UAVs into trunks the planner
// believed were free. The yaw therefore turns toward the direction of the
// plan a little ahead, at a bounded rate (the formation metric is invariant
// to yaw, so the formation does not care).
#pragma once

#include <Eigen/Core>

#include "swarm/common/config.hpp"

namespace swarm::agent {

struct YawSteeringParams {
  bool follow_velocity = true;  // false: keep the formation heading
  double lookahead_s = 0.5;     // direction of the plan this far ahead [s]
  double min_speed_mps = 0.3;   // slower: hold the current yaw [m/s]
  double max_rate_radps = 3.0;  // turn rate bound [rad/s] (planner visibility.yaw_rate_radps)
  void load(const ConfigNode& node);
};

struct YawCommand {
  double yaw_rad = 0.0;
  double rate_radps = 0.0;
};

// One control step of length dt from `current_yaw` toward the heading of
// the horizontal part of `velocity_ahead`. Pure: the caller keeps the state.
YawCommand steer_yaw(double current_yaw, const Eigen::Vector3d& velocity_ahead, double dt,
                     const YawSteeringParams& params);

}  // namespace swarm::agent
