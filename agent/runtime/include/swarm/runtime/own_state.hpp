// The agent's own state of one tick as the core takes it: sim/state
// converted by the node (ground truth, or GPS/IMU-like when simworld adds
// noise).
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace swarm::agent {

struct OwnState {
  uint64_t tick = 0;                                   // the lockstep tick this state belongs to
  double stamp = 0.0;                                  // s, simulation time
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, world
  Eigen::Vector4d orientation_wxyz{1, 0, 0, 0};        // body -> world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, body
  bool landed = false;  // the simulator reports the UAV on the ground
  // The depth frame rendered for this state (0: none yet); in lockstep the
  // tick waits for it.
  uint32_t depth_seq = 0;
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  // m/s^2, body (IMU-like)
};

}  // namespace swarm::agent
