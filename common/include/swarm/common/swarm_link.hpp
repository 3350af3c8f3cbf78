// What the processes tell each other every tick, as plain data without DDS:
// one type per message of the simulation and swarm links (idl/sim.idl,
// idl/swarm.idl, idl/gs.idl gs/command). The nodes convert samples with
// swarm/dds/convert/*.hpp and hand these to their cores, so that the cores
// are tested without DDS and every process reads a message the same way.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace swarm {

// The agent's mission state machine states, in the order of idl/swarm.idl
// AgentState (swarm/dds/convert/heartbeat.hpp checks the order).
enum class MissionState : uint8_t {
  kBoot,
  kReady,
  kMissionReceived,
  kTakeoff,
  kExecuting,
  kReturnHome,
  kLanding,
  kLanded,
  kFailsafe,
  kAborted,
  kStandby,   // running, not selected for the mission: stays on the ground
  kRejected,  // the mission cannot be flown (Heartbeat::detail says why)
};

// "BOOT", "READY", "MISSION_RECEIVED", ... as in the IDL; "UNKNOWN" otherwise.
const char* to_string(MissionState s);

// The ground station's commands, in the order of idl/gs.idl CommandKind.
enum class MissionCommand : uint8_t { kExecute, kAbort, kReturnHome, kLand };

// "EXECUTE", "ABORT", "RETURN_HOME", "LAND"; "UNKNOWN" otherwise.
const char* to_string(MissionCommand c);

// sim/clock: one control tick of simworld.
struct ClockTick {
  uint64_t tick = 0;
  double sim_time = 0.0;  // s
  double dt = 0.0;        // s since the previous tick
  bool lockstep = true;
  // The UAVs simworld runs at this tick, each with the trajectory seq it
  // answered the previous tick with.
  std::vector<std::pair<uint16_t, uint32_t>> live;
};

// sim/state: the state of one UAV at one tick, as the agent takes it
// (ground truth, or GPS/IMU-like when simworld adds noise).
struct OwnState {
  uint16_t uav_id = 0;
  uint64_t tick = 0;                                   // the lockstep tick this state belongs to
  double stamp = 0.0;                                  // s, simulation time
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, world
  Eigen::Vector4d orientation_wxyz{1, 0, 0, 0};        // body -> world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, body
  bool landed = false;    // the simulator reports the UAV on the ground
  bool crashed = false;   // the simulator stopped the body after a crash
  bool failsafe = false;  // the simulator's failsafe flies the body
  // The depth frame rendered for this state (0: none yet); in lockstep the
  // tick waits for it.
  uint32_t depth_seq = 0;
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  // m/s^2, body (IMU-like)
};

// sim/actuators: an agent's answer to one tick.
struct ActuatorCommand {
  uint16_t uav_id = 0;
  uint64_t tick = 0;
  uint32_t trajectory_seq = 0;       // the newest swarm/trajectory seq sent before this answer
  std::vector<double> rotor_speeds;  // rad/s, vehicle rotor order
};

// swarm/heartbeat: an agent's liveness and status.
struct Heartbeat {
  uint16_t uav_id = 0;
  uint32_t seq = 0;
  double stamp = 0.0;  // s, simulation time (0 before the first clock)
  MissionState state = MissionState::kBoot;
  bool is_central = false;
  uint32_t mission_id = 0;
  double flight_time_left = 0.0;  // s
  uint64_t last_tick = 0;         // the newest tick answered
  // The EXECUTE taken for mission_id: effective time (s, simulation time)
  // and gs/command seq; kNoExecute and 0 before one is taken.
  double execute_time = kNoExecute;
  uint32_t execute_seq = 0;
  static constexpr double kNoExecute = -1.0;
  std::string detail;  // why (REJECTED, STANDBY); else empty, <= kMaxDetail chars
  static constexpr std::size_t kMaxDetail = 160;  // idl/swarm.idl Heartbeat.detail bound
};

// swarm/odometry: an agent's state estimate, as its controller used it.
struct Odometry {
  uint16_t uav_id = 0;
  double stamp = 0.0;                                               // s, of the own state
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               // m/s, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // rad/s, body
};

// gs/command.
struct CommandSample {
  uint32_t mission_id = 0;
  MissionCommand command = MissionCommand::kExecute;
  double effective_time = 0.0;  // s, simulation time; 0 = on receipt
  uint32_t seq = 0;
  double issue_time = 0.0;  // s, ground-station clock
};

}  // namespace swarm
