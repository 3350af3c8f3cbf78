// Plain data exchanged between the simulator and its DDS node.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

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

// Camera optical frame: z forward (along the optical axis), x right, y down.
// depth_mm[v * width + u] is the depth along the optical axis (not the ray
// length) in millimetres; 0 = invalid (no return, nearer than the minimum or
// beyond the maximum range).
struct DepthFrame {
  uint16_t uav_id = 0;
  double stamp = 0.0;  // s, simulation time of capture
  int width = 0;
  int height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;              // px; pixel (u, v) centre at (u, v)
  Eigen::Vector3d camera_position = Eigen::Vector3d::Zero();  // m, world
  Eigen::Quaterniond camera_orientation = Eigen::Quaterniond::Identity();  // optical -> world
  std::vector<uint16_t> depth_mm;
};

struct SimEvent {
  enum class Kind {
    kCollisionObstacle,  // uav_id touched obstacle obstacle_index
    kCollisionUav,       // uav_id (lower id) touched other_uav_id
    kCollisionGround,    // uav_id hit the ground too fast or too tilted to be a landing
    kSpawned,
    kLanded,   // gentle touch-down
    kFailed,   // declare_failed: the failsafe took over
    kCrashed,  // crash policy: motors off after a collision
  };
  Kind kind = Kind::kSpawned;
  double time = 0.0;  // s
  uint16_t uav_id = 0;
  uint16_t other_uav_id = 0;  // meaningful for kCollisionUav only
  int obstacle_index = -1;    // kCollisionObstacle: cylinders first, then boxes; else -1
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, uav_id's position at the event
  std::string detail;
};

// "collision_obstacle", "collision_uav", ... (the truth-log vocabulary).
const char* kind_name(SimEvent::Kind kind);

}  // namespace swarm::simworld
