// The mission as the agent keeps it once received and validated: plain data,
// converted from gs/mission by the node.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace swarm::agent {

struct MissionWaypoint {
  uint32_t poi_id = 0;  // 0 = home
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  double planned_arrival = 0.0;  // s, mission time
  double window_open = 0.0;      // s
  double window_close = 0.0;     // s
  double service_time = 0.0;     // s
};

struct MissionSlot {
  uint16_t uav_id = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // m, formation frame
};

struct MissionPlan {
  uint32_t mission_id = 0;
  double start_time = 0.0;  // s
  std::vector<MissionWaypoint> waypoints;
  int shape = 0;       // swarm_msgs_FormationShape
  double scale = 0.0;  // m
  std::vector<MissionSlot> slots;
  uint16_t central_uav_id = 0;
  double cruise_speed = 0.0;        // m/s
  double flight_time_budget = 0.0;  // s
  double takeoff_duration = 0.0;    // s, EXECUTE -> start of the central reference
  double cruise_altitude = 0.0;     // m above home of the route's ends

  // The slot of `uav_id`, if the mission includes it.
  std::optional<MissionSlot> slot_of(uint16_t uav_id) const {
    for (const MissionSlot& s : slots) {
      if (s.uav_id == uav_id) return s;
    }
    return std::nullopt;
  }
};

}  // namespace swarm::agent
