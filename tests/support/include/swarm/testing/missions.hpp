// Missions shared by the tests of the flight manager and the agent's tick.
#pragma once

#include "swarm/common/mission.hpp"

namespace swarm::testing {

// UAV 1 central at home, UAV 2 beside it (slot (-2, 2, 0)); a 14 x 10 m
// square route at 2 m altitude with 1 s of service at each POI and windows
// that never close in a test.
inline MissionPlan two_uav_square_mission() {
  constexpr uint32_t kMissionId = 9;
  constexpr double kOpenWindowS = 1e4;  // s: no window closes in a test
  MissionPlan p;
  p.mission_id = kMissionId;
  p.waypoints = {{0, {0, 0, 0}, 0, 0, 0, 0},
                 {1, {14, 0, 2}, 0, 0, kOpenWindowS, 1.0},
                 {2, {14, 10, 2}, 0, 0, kOpenWindowS, 1.0},
                 {0, {0, 0, 0}, 0, 0, 0, 0}};
  p.slots = {{1, {0, 0, 0}}, {2, {-2, 2, 0}}};
  p.central_uav_id = 1;
  p.cruise_speed = 2.0;
  p.flight_time_budget = 1200.0;
  p.takeoff_duration = 8.0;
  p.cruise_altitude = 2.0;
  return p;
}

}  // namespace swarm::testing
