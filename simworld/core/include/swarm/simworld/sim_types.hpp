// Plain data exchanged between the simulator and its DDS node.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "swarm/common/depth_image.hpp"
#include "swarm/common/sim_event.hpp"

namespace swarm::simworld {

struct Spawn {
  uint16_t uav_id = 0;
  Eigen::Vector3d position =
      Eigen::Vector3d::Zero();  // m, world; below landed height -> on the ground
  double yaw = 0.0;             // rad, heading about world z
};

// Body frame FLU (x forward, y left, z up); world ENU.
struct UavState {
  double time = 0.0;                                                // s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               // m/s, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d angular_velocity_body = Eigen::Vector3d::Zero();  // rad/s
  // What an accelerometer reads: non-gravitational force / mass, body frame.
  Eigen::Vector3d specific_force_body = Eigen::Vector3d::Zero();  // m/s^2
  std::vector<double> rotor_speeds;                               // rad/s, vehicle rotor order
  bool landed = false;                                            // standing on the ground
  bool crashed = false;   // crashed under the crash collision policy: motors off
  bool failsafe = false;  // agent declared failed: the built-in failsafe lands it
};

// The event record (kinds and their names: swarm/common/sim_event.hpp).
using swarm::SimEvent;

}  // namespace swarm::simworld
