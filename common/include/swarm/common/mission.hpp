// The mission as every process keeps it: the ground station builds it, the
// agents fly it, the monitor follows it. Plain data; swarm/dds/convert/
// mission.hpp turns it into the gs/mission sample and back (idl/gs.idl).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <iterator>
#include <optional>
#include <vector>

namespace swarm {

struct MissionWaypoint {
  uint32_t poi_id = 0;                                 // 0 = home
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  double planned_arrival = 0.0;                        // s, mission time
  double window_open = 0.0;                            // s
  double window_close = 0.0;                           // s
  double service_time = 0.0;                           // s
};

struct MissionSlot {
  uint16_t uav_id = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // m, formation frame
};

// Formation shapes in the order of idl/gs.idl FormationShape; MissionPlan
// keeps the shape as this index.
inline constexpr const char* kFormationShapeNames[] = {"polygon",     "line",  "wedge",
                                                       "tetrahedron", "prism", "custom"};
// "polygon", ...; "unknown" for an index outside the list.
inline const char* formation_shape_name(int shape) {
  constexpr int kCount = static_cast<int>(std::size(kFormationShapeNames));
  return shape >= 0 && shape < kCount ? kFormationShapeNames[shape] : "unknown";
}

struct MissionPlan {
  uint32_t mission_id = 0;
  double start_time = 0.0;  // s
  // Home first and last, the POIs in visiting order between.
  std::vector<MissionWaypoint> waypoints;
  int shape = 0;       // index in kFormationShapeNames (swarm_msgs_FormationShape)
  double scale = 0.0;  // m
  // The central UAV's slot first, the others in id order.
  std::vector<MissionSlot> slots;
  uint16_t central_uav_id = 0;
  double cruise_speed = 0.0;        // m/s
  double flight_time_budget = 0.0;  // s
  double takeoff_duration = 0.0;    // s, EXECUTE -> start of the central reference
  double cruise_altitude = 0.0;     // m above home of the route's ends
  // Agents that run but were not selected: they stand by on the ground.
  std::vector<uint16_t> standby_ids;

  bool is_standby(uint16_t uav_id) const {
    for (uint16_t id : standby_ids) {
      if (id == uav_id) return true;
    }
    return false;
  }
  // The slot of `uav_id`, if the mission includes it.
  std::optional<MissionSlot> slot_of(uint16_t uav_id) const {
    for (const MissionSlot& s : slots) {
      if (s.uav_id == uav_id) return s;
    }
    return std::nullopt;
  }
};

}  // namespace swarm
