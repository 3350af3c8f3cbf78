// The ground station's mission tracker without DDS: POI arrivals of the
// central (radius, windows, mission time vs a restart's simulated time) and
// member failures by the agents' own membership rules, including the
// re-election of the central.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "swarm/groundstation/mission_tracker.hpp"

namespace swarm::groundstation {
namespace {

using Kind = MembershipChange::Kind;

constexpr double kExecuteAt = 5.0;  // s sim: mission time zero

// Home, POI 7 at (10, 0, 2) with window [20, 40] s, home; a square of four
// around central 1 (2 at the shortest offset: the next central).
MissionPlan square_mission() {
  MissionPlan p;
  p.mission_id = 3;
  p.waypoints = {{0, {0, 0, 2}, 0, 0, 1e6, 0},
                 {7, {10, 0, 2}, 30, 20, 40, 2},
                 {9, {10, 10, 2}, 45, 0, 1e6, 2},
                 {0, {0, 0, 2}, 60, 0, 1e6, 0}};
  p.slots = {{1, {0, 0, 0}}, {2, {1.5, 0, 0}}, {3, {0, 2, 0}}, {4, {-2, 0, 0}}, {5, {0, -2, 0}}};
  p.central_uav_id = 1;
  return p;
}

MissionTracker executing_tracker() {
  MissionTracker t(square_mission(), MissionTrackerParams{});
  t.on_execute(kExecuteAt);
  return t;
}

bool has(const std::vector<MembershipChange>& changes, Kind kind, uint16_t id) {
  return std::any_of(changes.begin(), changes.end(),
                     [&](const MembershipChange& c) { return c.kind == kind && c.id == id; });
}

TEST(MissionTrackerArrivals, InsideTheWindowAndTheRadius) {
  MissionTracker t = executing_tracker();
  ASSERT_EQ(t.pois().size(), 2u);
  // Mission time 25 s, 0.6 m from the POI.
  const std::vector<std::size_t> reached = t.on_odometry(1, kExecuteAt + 25.0, {10.6, 0, 2});
  ASSERT_EQ(reached, std::vector<std::size_t>{0});
  EXPECT_DOUBLE_EQ(t.pois()[0].arrival_s, 25.0);
  EXPECT_TRUE(t.pois()[0].in_window());
  EXPECT_EQ(t.reached_count(), 1u);
}

TEST(MissionTrackerArrivals, OutsideTheRadiusIsNoArrival) {
  MissionTracker t = executing_tracker();
  EXPECT_TRUE(t.on_odometry(1, kExecuteAt + 25.0, {11.2, 0, 2}).empty());
  EXPECT_LT(t.pois()[0].arrival_s, 0.0);
  EXPECT_EQ(t.on_odometry(1, kExecuteAt + 26.0, {10.0, 0.95, 2}), std::vector<std::size_t>{0});
}

TEST(MissionTrackerArrivals, OutsideTheWindowUntilAnArrivalInsideIt) {
  MissionTracker t = executing_tracker();
  EXPECT_EQ(t.on_odometry(1, kExecuteAt + 12.0, {10, 0, 2}), std::vector<std::size_t>{0});
  EXPECT_DOUBLE_EQ(t.pois()[0].arrival_s, 12.0);
  EXPECT_FALSE(t.pois()[0].in_window());
  // Back in time for the window: the visit in time counts.
  EXPECT_EQ(t.on_odometry(1, kExecuteAt + 21.0, {10, 0, 2}), std::vector<std::size_t>{0});
  EXPECT_TRUE(t.pois()[0].in_window());
  // A late pass changes nothing.
  EXPECT_TRUE(t.on_odometry(1, kExecuteAt + 45.0, {10, 0, 2}).empty());
  EXPECT_DOUBLE_EQ(t.pois()[0].arrival_s, 21.0);
}

TEST(MissionTrackerArrivals, TooLateIsOutsideTheWindow) {
  MissionTracker t = executing_tracker();
  EXPECT_EQ(t.on_odometry(1, kExecuteAt + 40.5, {10, 0, 2}), std::vector<std::size_t>{0});
  EXPECT_FALSE(t.pois()[0].in_window());
}

TEST(MissionTrackerArrivals, OnlyTheCentralAndOnlyWhileFollowing) {
  MissionTracker t(square_mission(), MissionTrackerParams{});
  EXPECT_FALSE(t.following());
  EXPECT_TRUE(t.on_odometry(1, 25.0, {10, 0, 2}).empty());  // before EXECUTE
  t.on_execute(kExecuteAt);
  EXPECT_TRUE(t.on_odometry(2, kExecuteAt + 25.0, {10, 0, 2}).empty());  // not the central
  EXPECT_EQ(t.on_odometry(1, kExecuteAt + 25.0, {10, 0, 2}).size(), 1u);
}

TEST(MissionTrackerArrivals, AfterARestartInSimulatedTimeWithoutWindows) {
  MissionTracker t(square_mission(), MissionTrackerParams{});
  t.on_restart(100.0, std::nullopt);  // no member reported its EXECUTE
  EXPECT_TRUE(t.following());
  EXPECT_EQ(t.on_odometry(1, 80.0, {10, 0, 2}), std::vector<std::size_t>{0});
  EXPECT_DOUBLE_EQ(t.pois()[0].arrival_sim_s, 80.0);
  EXPECT_LT(t.pois()[0].arrival_s, 0.0);
  EXPECT_FALSE(t.pois()[0].in_window());  // not judged
}

TEST(MissionTrackerArrivals, AfterARestartThatLearnedTheExecuteInMissionTime) {
  MissionTracker t(square_mission(), MissionTrackerParams{});
  t.on_restart(100.0, kExecuteAt);
  EXPECT_TRUE(t.following());
  EXPECT_TRUE(t.mission_time_known());
  EXPECT_EQ(t.on_odometry(1, kExecuteAt + 25.0, {10, 0, 2}), std::vector<std::size_t>{0});
  EXPECT_DOUBLE_EQ(t.pois()[0].arrival_s, 25.0);
  EXPECT_TRUE(t.pois()[0].in_window());
}

Heartbeat flying_heartbeat(uint16_t id, uint32_t mission, MissionState state, double execute_time,
                           uint32_t execute_seq) {
  Heartbeat hb;
  hb.uav_id = id;
  hb.mission_id = mission;
  hb.state = state;
  hb.execute_time = execute_time;
  hb.execute_seq = execute_seq;
  return hb;
}

// A restarted ground station republishes the EXECUTE the members took: the
// same effective time and seq, so that a member that holds it drops the
// copy and one that joins later (a restarted agent) takes it.
TEST(ExecuteToRepublish, TheCommandTheMembersReport) {
  const std::vector<Heartbeat> hbs = {
      flying_heartbeat(1, 3, MissionState::kExecuting, 12.5, 1),
      flying_heartbeat(2, 3, MissionState::kExecuting, 12.5, 1),
      // A restarted agent that holds the mission but no EXECUTE yet.
      flying_heartbeat(4, 3, MissionState::kMissionReceived, Heartbeat::kNoExecute, 0)};
  const std::optional<CommandSample> c = execute_to_republish(3, hbs);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->mission_id, 3u);
  EXPECT_EQ(c->command, MissionCommand::kExecute);
  EXPECT_DOUBLE_EQ(c->effective_time, 12.5);
  EXPECT_EQ(c->seq, 1u);
}

TEST(ExecuteToRepublish, TheNewestOfTheMissionOnly) {
  const std::vector<Heartbeat> hbs = {
      flying_heartbeat(1, 3, MissionState::kExecuting, 12.5, 1),
      flying_heartbeat(2, 3, MissionState::kExecuting, 40.0, 4),
      flying_heartbeat(3, 9, MissionState::kExecuting, 70.0, 8)};  // another mission
  const std::optional<CommandSample> c = execute_to_republish(3, hbs);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->seq, 4u);
  EXPECT_DOUBLE_EQ(c->effective_time, 40.0);
}

TEST(ExecuteToRepublish, NothingWhenNoMemberReportsOne) {
  const std::vector<Heartbeat> none = {
      flying_heartbeat(1, 3, MissionState::kMissionReceived, Heartbeat::kNoExecute, 0),
      flying_heartbeat(2, 9, MissionState::kExecuting, 12.5, 1)};
  EXPECT_FALSE(execute_to_republish(3, none).has_value());
  EXPECT_FALSE(execute_to_republish(3, {}).has_value());
}

// The tracker and an agent fed the same heartbeats lose a silent peer at the
// same update, for every phase of the heartbeat grid.
TEST(MissionTrackerMembers, SilentMemberIsLostExactlyWhenTheAgentsLoseIt) {
  const MembershipParams params;
  for (double phase = 0.0; phase < 0.2; phase += 0.03) {
    MissionTracker tracker(square_mission(), MissionTrackerParams{1.0, params});
    SwarmMembership agent(1, params);
    agent.set_mission(mission_members(square_mission()), 1);
    constexpr double kHeartbeatPeriod = 0.2;  // s wall
    constexpr double kUpdatePeriod = 0.05;    // s wall
    constexpr double kSilentFrom = 1.0;       // s wall: UAV 3's last heartbeat before this
    double next_beat = phase;
    std::optional<double> tracker_lost, agent_lost;
    for (double wall = 0.0; wall < 4.0; wall += kUpdatePeriod) {
      while (next_beat <= wall) {
        for (uint16_t id = 1; id <= 5; ++id) {
          if (id == 3 && next_beat >= kSilentFrom) continue;
          tracker.on_heartbeat(id, next_beat);
          agent.on_heartbeat(id, next_beat);
        }
        next_beat += kHeartbeatPeriod;
      }
      const std::vector<MembershipChange> tc = tracker.update(wall);
      const std::vector<MembershipChange> ac = agent.update_real_time(wall);
      if (has(tc, Kind::kLost, 3) && !tracker_lost) tracker_lost = wall;
      if (has(ac, Kind::kLost, 3) && !agent_lost) agent_lost = wall;
      for (uint16_t id : {1, 2, 4, 5}) EXPECT_FALSE(tracker.is_lost(id)) << "wall " << wall;
    }
    ASSERT_TRUE(tracker_lost && agent_lost) << "phase " << phase;
    EXPECT_EQ(*tracker_lost, *agent_lost) << "phase " << phase;
    EXPECT_GT(*tracker_lost, kSilentFrom);
    EXPECT_TRUE(tracker.is_lost(3));
    EXPECT_EQ(tracker.central(), 1);
  }
}

TEST(MissionTrackerMembers, LosingTheCentralElectsTheNextAndMovesTheArrivals) {
  MissionTracker t = executing_tracker();
  for (uint16_t id = 1; id <= 5; ++id) t.on_heartbeat(id, 0.0);
  for (uint16_t id = 2; id <= 5; ++id) t.on_heartbeat(id, 1.0);
  EXPECT_TRUE(t.update(1.0).empty());
  const std::vector<MembershipChange> changes = t.update(1.5);
  EXPECT_TRUE(has(changes, Kind::kLost, 1));
  // UAV 2's slot is the closest to the centre (1.5 m): the highest capability.
  EXPECT_TRUE(has(changes, Kind::kCentralChanged, 2));
  EXPECT_EQ(t.central(), 2);
  EXPECT_TRUE(t.on_odometry(1, kExecuteAt + 25.0, {10, 0, 2}).empty());  // the old central
  // The new central passes at its slot offset: 1 m + 1.5 m.
  EXPECT_EQ(t.on_odometry(2, kExecuteAt + 25.0, {12.4, 0, 2}), std::vector<std::size_t>{0});
}

TEST(MissionTrackerMembers, LockstepViewIsAuthoritative) {
  MissionTracker t = executing_tracker();
  const std::vector<uint16_t> all{1, 2, 3, 4, 5};
  const std::vector<uint16_t> without_3{1, 2, 4, 5};
  EXPECT_TRUE(t.on_clock(1, true, all).empty());
  // Heartbeats stale for a long time: with a lockstep clock they do not count.
  t.on_heartbeat(4, 0.0);
  EXPECT_TRUE(t.update(100.0).empty());
  EXPECT_FALSE(t.is_lost(4));
  const std::vector<MembershipChange> lost = t.on_clock(2, true, without_3);
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].kind, Kind::kLost);
  EXPECT_EQ(lost[0].reason, LossReason::kLockstepView);
  EXPECT_TRUE(t.is_lost(3));
  EXPECT_TRUE(has(t.on_clock(3, true, all), Kind::kRejoined, 3));
  EXPECT_FALSE(t.is_lost(3));
  // A real-time clock sample is no view.
  EXPECT_TRUE(t.on_clock(4, false, without_3).empty());
  EXPECT_FALSE(t.is_lost(3));
}

// A replayed or late clock sample (a hostile participant's, or a duplicate)
// carries an old view: it must not bring a lost UAV back or drop one.
TEST(MissionTrackerMembers, AnOlderTicksViewChangesNothing) {
  MissionTracker t = executing_tracker();
  const std::vector<uint16_t> all{1, 2, 3, 4, 5};
  const std::vector<uint16_t> without_3{1, 2, 4, 5};
  EXPECT_TRUE(t.on_clock(10, true, all).empty());
  EXPECT_TRUE(has(t.on_clock(11, true, without_3), Kind::kLost, 3));
  EXPECT_TRUE(t.on_clock(10, true, all).empty()) << "the replayed tick 10";
  EXPECT_TRUE(t.is_lost(3));
  // The current tick republished (simworld's keep-alive) still counts.
  EXPECT_TRUE(t.on_clock(11, true, without_3).empty());
  EXPECT_TRUE(has(t.on_clock(12, true, all), Kind::kRejoined, 3));
}

TEST(MissionTrackerMembers, HeardAgainRejoinsInRealTime) {
  MissionTracker t = executing_tracker();
  for (uint16_t id = 1; id <= 5; ++id) t.on_heartbeat(id, 0.0);
  for (uint16_t id : {1, 2, 4, 5}) t.on_heartbeat(id, 1.5);
  EXPECT_TRUE(has(t.update(1.5), Kind::kLost, 3));
  t.on_heartbeat(3, 2.0);
  EXPECT_TRUE(has(t.update(2.0), Kind::kRejoined, 3));
  EXPECT_FALSE(t.is_lost(3));
}

TEST(MissionTrackerMembers, AfterARestartTheSilentAreLost) {
  MissionTracker t(square_mission(), MissionTrackerParams{});
  for (uint16_t id : {1, 2, 3, 4}) t.on_heartbeat(id, 10.0);
  t.on_restart(10.0, std::nullopt);
  for (uint16_t id : {1, 2, 3, 4}) t.on_heartbeat(id, 10.8);
  EXPECT_TRUE(t.update(10.9).empty());
  const std::vector<MembershipChange> changes = t.update(11.1);
  EXPECT_TRUE(has(changes, Kind::kLost, 5));
  EXPECT_EQ(changes.size(), 1u);
}

}  // namespace
}  // namespace swarm::groundstation
