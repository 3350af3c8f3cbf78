#include <gtest/gtest.h>

#include "swarm/monitor/mission_progress.hpp"

namespace swarm::monitor {
namespace {

// Home at the origin, POIs 11, 12, 13 on a square route, 10 s takeoff.
MissionPlan route() {
  MissionPlan m;
  m.mission_id = 7;
  m.central_uav_id = 1;
  m.takeoff_duration = 10.0;
  m.waypoints = {{0, {0, 0, 2}, 0, 0, 1e6},
                 {11, {10, 0, 2}, 15, 12, 20},
                 {12, {10, 10, 2}, 22, 0, 21},
                 {13, {0, 10, 2}, 30, 25, 40},
                 {0, {0, 0, 2}, 40, 0, 1e6}};
  return m;
}

// Central UAV flies the route at 2 m/s after takeoff; stamps are the agents'
// clock; EXECUTE took effect at t = 100 s.
Eigen::Vector3d flight(double mission_time) {
  const Eigen::Vector3d corners[] = {{0, 0, 2}, {10, 0, 2}, {10, 10, 2}, {0, 10, 2}, {0, 0, 2}};
  double s = std::max(0.0, mission_time - 10.0) * 2.0;  // metres flown
  for (int leg = 0; leg < 4; ++leg) {
    if (s <= 10.0) return corners[leg] + (corners[leg + 1] - corners[leg]) * (s / 10.0);
    s -= 10.0;
  }
  return corners[4];
}

TEST(MonitorMissionProgress, ArrivalsInRouteOrderWithWindows) {
  MissionProgress p(1.0);
  p.on_mission(route());
  EXPECT_EQ(p.fraction(), 0.0);
  // Before EXECUTE nothing is tracked even at a POI.
  p.on_central_odometry(50.0, {10, 0, 2});
  EXPECT_EQ(p.passed_count(), 0);
  p.on_execute(100.0);
  for (double t = 0.0; t <= 45.0; t += 0.01) p.on_central_odometry(100.0 + t, flight(t));
  ASSERT_EQ(p.passed_count(), 3);
  // Analytic arrivals: within 1 m of a corner 0.5 s (1 m at 2 m/s) before it:
  // POI 11 at 10 + 4.5 = 14.5 s, POI 12 at 19.5 s. POI 13 is entered at
  // 24.5 s, 0.5 s before its window [25, 40]; the central is still within
  // 1 m when the window opens, and the arrival inside the window replaces
  // the early one.
  EXPECT_NEAR(*p.pois()[0].arrival, 14.5, 0.011);
  EXPECT_NEAR(*p.pois()[1].arrival, 19.5, 0.011);
  EXPECT_NEAR(*p.pois()[2].arrival, 25.0, 0.011);
  EXPECT_TRUE(p.pois()[0].in_window());  // [12, 20]
  EXPECT_TRUE(p.pois()[1].in_window());  // [0, 21]
  EXPECT_TRUE(p.pois()[2].in_window());  // [25, 40]
  EXPECT_EQ(p.in_window_count(), 3);
  EXPECT_EQ(p.fraction(), 1.0);
  EXPECT_FALSE(p.next_poi().has_value());
  EXPECT_FALSE(p.joined_late());
}

TEST(MonitorMissionProgress, AMissedPoiCostsOnlyItself) {
  MissionProgress p(1.0);
  p.on_mission(route());
  p.on_execute(0.0);
  p.on_central_odometry(1.0, {0, 0, 2});      // during takeoff: not late
  p.on_central_odometry(14.5, {10, 1.5, 2});  // passes POI 11 1.5 m away
  EXPECT_EQ(p.passed_count(), 0);
  EXPECT_EQ(p.next_poi(), 11u);
  p.on_central_odometry(20.0, {10, 10, 2});  // reaches POI 12
  EXPECT_EQ(p.passed_count(), 1);
  EXPECT_FALSE(p.pois()[0].passed);
  EXPECT_NEAR(*p.pois()[1].arrival, 20.0, 1e-12);
  EXPECT_EQ(p.next_poi(), 13u);
}

TEST(MonitorMissionProgress, LateJoinerSkipsToTheFirstPoiItSees) {
  MissionProgress p(1.0);
  p.on_mission(route());
  p.on_execute(100.0);
  // The monitor starts at mission time 21 s, on the leg to POI 13.
  for (double t = 21.0; t <= 26.0; t += 0.01) p.on_central_odometry(100.0 + t, flight(t));
  EXPECT_TRUE(p.joined_late());
  EXPECT_EQ(p.passed_count(), 3);
  EXPECT_FALSE(p.pois()[0].arrival.has_value());
  EXPECT_TRUE(p.pois()[0].passed);
  EXPECT_NEAR(*p.pois()[2].arrival, 25.0, 0.011);  // the window opens at 25 s
}

TEST(MonitorMissionProgress, NewMissionResets) {
  MissionProgress p(1.0);
  EXPECT_FALSE(p.fraction().has_value());
  p.on_mission(route());
  p.on_execute(0.0);
  p.on_central_odometry(0.0, {0, 0, 2});
  p.on_central_odometry(15.0, {10, 0, 2});
  EXPECT_EQ(p.passed_count(), 1);
  p.on_mission(route());
  EXPECT_EQ(p.passed_count(), 0);
  EXPECT_EQ(p.next_poi(), 11u);
}

}  // namespace
}  // namespace swarm::monitor
