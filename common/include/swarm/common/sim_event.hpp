// What simworld reports on sim/events and writes to the truth log, and the
// one table of the event kinds' names (the truth-log vocabulary,
// common/truthlog/README.md): simworld writes them, the ground station's
// report and the monitor show them, the metrics read them back.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace swarm {

// In the order of idl/sim.idl SimEventKind (swarm/dds/convert/sim_event.hpp
// checks it).
enum class SimEventKind {
  kCollisionObstacle,  // uav_id touched obstacle obstacle_index
  kCollisionUav,       // uav_id (lower id) touched other_uav_id
  kCollisionGround,    // uav_id hit the ground too fast or too tilted to be a landing
  kSpawned,
  kLanded,   // gentle touch-down
  kFailed,   // declare_failed: the failsafe took over
  kCrashed,  // crash policy: motors off after a collision
  kSimEnd,   // the simulation stopped (sim/events only, not a truth-log record)
};

// "collision_obstacle", "collision_uav", ...; "unknown" for a value outside
// the enum.
const char* event_name(SimEventKind kind);
// The kind named `name`, nullopt for a name not in the table.
std::optional<SimEventKind> sim_event_kind(std::string_view name);
bool is_collision(SimEventKind kind);

struct SimEvent {
  using Kind = SimEventKind;
  Kind kind = Kind::kSpawned;
  double time = 0.0;  // s
  uint16_t uav_id = 0;
  uint16_t other_uav_id = 0;  // meaningful for kCollisionUav only
  int obstacle_index = -1;    // kCollisionObstacle: cylinders first, then boxes; else -1
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, uav_id's position at the event
  std::string detail;
};

}  // namespace swarm
