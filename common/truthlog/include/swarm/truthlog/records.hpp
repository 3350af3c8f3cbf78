// Records of the ground-truth log (format: common/truthlog/README.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarm::truthlog {

// Raised for I/O failures and malformed files; the message names file and line.
class TruthLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StateRecord {
  double time = 0.0;  // s
  uint16_t uav_id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               // m/s, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d angular_velocity_body = Eigen::Vector3d::Zero();  // rad/s, body
  bool landed = false;
  bool crashed = false;
  bool failsafe = false;
};

struct EventRecord {
  double time = 0.0;  // s
  std::string kind;   // see README.md for the vocabulary
  uint16_t uav_id = 0;
  int other_uav_id = -1;                               // -1: none
  int obstacle_index = -1;                             // -1: none
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  std::string detail;
};

struct TruthLog {
  std::vector<StateRecord> states;
  std::vector<EventRecord> events;
};

// File names inside a truth-log directory.
inline constexpr const char* kStatesFileName = "states.csv";
inline constexpr const char* kEventsFileName = "events.csv";

}  // namespace swarm::truthlog
