// The conversion layer for the tick's link messages (sim/clock, sim/state,
// sim/actuators, swarm/heartbeat, swarm/odometry, gs/command): every field
// survives C++ -> wire -> C++ unchanged, the enums map onto the IDL's, and
// the wire samples borrow the storage the headers name.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "swarm/dds/convert/actuators.hpp"
#include "swarm/dds/convert/clock.hpp"
#include "swarm/dds/convert/command.hpp"
#include "swarm/dds/convert/heartbeat.hpp"
#include "swarm/dds/convert/odometry.hpp"
#include "swarm/dds/convert/sim_state.hpp"

namespace swarm::dds {
namespace {

TEST(ConvertClock, RoundTripKeepsEveryFieldAndBorrowsTheStorage) {
  const ClockTick tick{8226, 82.25, 0.01, true, {{1, 40}, {3, 0}, {7, 41}}};
  std::vector<swarm_msgs_TrajectoryMark> storage;
  const swarm_msgs_Clock msg = to_msg(tick, storage);
  EXPECT_EQ(msg.live._buffer, storage.data());
  EXPECT_FALSE(msg.live._release);
  ASSERT_EQ(msg.live._length, 3u);
  EXPECT_EQ(msg.live._buffer[2].uav_id, 7);
  EXPECT_EQ(msg.live._buffer[2].seq, 41u);
  const ClockTick back = from_msg(msg);
  EXPECT_EQ(back.tick, tick.tick);
  EXPECT_EQ(back.sim_time, tick.sim_time);
  EXPECT_EQ(back.dt, tick.dt);
  EXPECT_EQ(back.lockstep, tick.lockstep);
  EXPECT_EQ(back.live, tick.live);
  // Reusing the storage for a shorter list replaces, not appends.
  const ClockTick real_time{5, 0.05, 0.01, false, {{2, 9}}};
  const ClockTick again = from_msg(to_msg(real_time, storage));
  EXPECT_FALSE(again.lockstep);
  EXPECT_EQ(again.live, real_time.live);
}

TEST(ConvertClock, EmptyLiveListRoundTrips) {
  std::vector<swarm_msgs_TrajectoryMark> storage;
  const ClockTick tick{1, 0.01, 0.01, true, {}};
  const swarm_msgs_Clock msg = to_msg(tick, storage);
  EXPECT_EQ(msg.live._length, 0u);
  EXPECT_TRUE(from_msg(msg).live.empty());
}

OwnState moving_state() {
  OwnState s;
  s.uav_id = 4;
  s.tick = 1200;
  s.stamp = 12.0;
  s.position = {3.0, -1.5, 2.25};
  s.velocity = {0.5, 0.25, -0.125};
  s.orientation_wxyz = {0.5, 0.5, -0.5, 0.5};
  s.angular_velocity = {0.01, -0.02, 0.03};
  s.depth_seq = 39;
  s.specific_force = {0.1, -0.2, 9.81};
  return s;
}

void expect_same(const OwnState& a, const OwnState& b) {
  EXPECT_EQ(a.uav_id, b.uav_id);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.orientation_wxyz, b.orientation_wxyz);
  EXPECT_EQ(a.angular_velocity, b.angular_velocity);
  EXPECT_EQ(a.landed, b.landed);
  EXPECT_EQ(a.crashed, b.crashed);
  EXPECT_EQ(a.failsafe, b.failsafe);
  EXPECT_EQ(a.depth_seq, b.depth_seq);
  EXPECT_EQ(a.specific_force, b.specific_force);
}

TEST(ConvertSimState, RoundTripKeepsEveryField) {
  const OwnState s = moving_state();
  const swarm_msgs_SimState msg = to_msg(s);
  EXPECT_EQ(msg.orientation.w, 0.5);
  EXPECT_EQ(msg.orientation.z, 0.5);
  EXPECT_EQ(msg.flags, 0);
  expect_same(s, from_msg(msg));
}

TEST(ConvertSimState, EachFlagIsItsOwnBit) {
  const std::vector<std::pair<uint8_t, bool OwnState::*>> flags = {
      {swarm_msgs_SIM_FLAG_LANDED, &OwnState::landed},
      {swarm_msgs_SIM_FLAG_CRASHED, &OwnState::crashed},
      {swarm_msgs_SIM_FLAG_FAILSAFE, &OwnState::failsafe}};
  for (const auto& [bit, member] : flags) {
    OwnState s = moving_state();
    s.*member = true;
    const swarm_msgs_SimState msg = to_msg(s);
    EXPECT_EQ(msg.flags, bit);
    expect_same(s, from_msg(msg));
  }
  OwnState all = moving_state();
  all.landed = all.crashed = all.failsafe = true;
  EXPECT_EQ(to_msg(all).flags, swarm_msgs_SIM_FLAG_LANDED | swarm_msgs_SIM_FLAG_CRASHED |
                                   swarm_msgs_SIM_FLAG_FAILSAFE);
  expect_same(all, from_msg(to_msg(all)));
}

TEST(ConvertActuators, RoundTripKeepsEveryFieldAndBorrowsTheSpeeds) {
  const ActuatorCommand command{2, 8226, 17, {410.5, 398.25, 402.0, 405.75}};
  const swarm_msgs_Actuators msg = to_msg(command);
  EXPECT_EQ(msg.rotor_speeds._buffer, command.rotor_speeds.data());
  EXPECT_FALSE(msg.rotor_speeds._release);
  EXPECT_EQ(msg.rotor_speeds._length, 4u);
  const ActuatorCommand back = from_msg(msg);
  EXPECT_EQ(back.uav_id, command.uav_id);
  EXPECT_EQ(back.tick, command.tick);
  EXPECT_EQ(back.trajectory_seq, command.trajectory_seq);
  EXPECT_EQ(back.rotor_speeds, command.rotor_speeds);
  EXPECT_NE(back.rotor_speeds.data(), command.rotor_speeds.data());
}

TEST(ConvertHeartbeat, RoundTripKeepsEveryField) {
  Heartbeat hb;
  hb.uav_id = 5;
  hb.seq = 99;
  hb.stamp = 41.5;
  hb.state = MissionState::kReturnHome;
  hb.is_central = true;
  hb.mission_id = 12;
  hb.flight_time_left = 312.5;
  hb.last_tick = 4150;
  hb.execute_time = 12.25;
  hb.execute_seq = 3;
  hb.detail = "waypoint 4 outside its window";
  const swarm_msgs_Heartbeat msg = to_msg(hb);
  EXPECT_EQ(msg.state, swarm_msgs_AGENT_RETURN_HOME);
  const Heartbeat back = from_msg(msg);
  EXPECT_EQ(back.uav_id, hb.uav_id);
  EXPECT_EQ(back.seq, hb.seq);
  EXPECT_EQ(back.stamp, hb.stamp);
  EXPECT_EQ(back.state, hb.state);
  EXPECT_EQ(back.is_central, hb.is_central);
  EXPECT_EQ(back.mission_id, hb.mission_id);
  EXPECT_EQ(back.flight_time_left, hb.flight_time_left);
  EXPECT_EQ(back.last_tick, hb.last_tick);
  EXPECT_EQ(back.execute_time, hb.execute_time);
  EXPECT_EQ(back.execute_seq, hb.execute_seq);
  EXPECT_EQ(back.detail, hb.detail);
  // A longer reason is cut to the IDL bound, never overrun.
  hb.detail.assign(Heartbeat::kMaxDetail + 40, 'x');
  EXPECT_EQ(from_msg(to_msg(hb)).detail.size(), Heartbeat::kMaxDetail);
}

TEST(ConvertHeartbeat, EveryStateMapsToItsIdlValueAndName) {
  const std::vector<std::tuple<MissionState, swarm_msgs_AgentState, std::string>> states = {
      {MissionState::kBoot, swarm_msgs_AGENT_BOOT, "BOOT"},
      {MissionState::kReady, swarm_msgs_AGENT_READY, "READY"},
      {MissionState::kMissionReceived, swarm_msgs_AGENT_MISSION_RECEIVED, "MISSION_RECEIVED"},
      {MissionState::kTakeoff, swarm_msgs_AGENT_TAKEOFF, "TAKEOFF"},
      {MissionState::kExecuting, swarm_msgs_AGENT_EXECUTING, "EXECUTING"},
      {MissionState::kReturnHome, swarm_msgs_AGENT_RETURN_HOME, "RETURN_HOME"},
      {MissionState::kLanding, swarm_msgs_AGENT_LANDING, "LANDING"},
      {MissionState::kLanded, swarm_msgs_AGENT_LANDED, "LANDED"},
      {MissionState::kFailsafe, swarm_msgs_AGENT_FAILSAFE, "FAILSAFE"},
      {MissionState::kAborted, swarm_msgs_AGENT_ABORTED, "ABORTED"},
      {MissionState::kStandby, swarm_msgs_AGENT_STANDBY, "STANDBY"},
      {MissionState::kRejected, swarm_msgs_AGENT_REJECTED, "REJECTED"}};
  for (const auto& [state, msg, name] : states) {
    EXPECT_EQ(to_msg(state), msg) << name;
    EXPECT_EQ(from_msg(msg), state) << name;
    EXPECT_EQ(to_string(state), name);
  }
  EXPECT_STREQ(
      to_string(from_msg(static_cast<swarm_msgs_AgentState>(swarm_msgs_AGENT_REJECTED + 1))),
      "UNKNOWN");
}

TEST(ConvertOdometry, RoundTripKeepsEveryField) {
  Odometry o;
  o.uav_id = 3;
  o.stamp = 7.25;
  o.position = {1.0, 2.0, 3.0};
  o.velocity = {-0.5, 0.75, 0.0};
  o.orientation = Eigen::Quaterniond(0.5, -0.5, 0.5, 0.5);
  o.angular_velocity = {0.1, 0.2, -0.3};
  const swarm_msgs_Odometry msg = to_msg(o);
  EXPECT_EQ(msg.orientation.w, 0.5);
  EXPECT_EQ(msg.orientation.x, -0.5);
  const Odometry back = from_msg(msg);
  EXPECT_EQ(back.uav_id, o.uav_id);
  EXPECT_EQ(back.stamp, o.stamp);
  EXPECT_EQ(back.position, o.position);
  EXPECT_EQ(back.velocity, o.velocity);
  EXPECT_EQ(back.orientation.coeffs(), o.orientation.coeffs());
  EXPECT_EQ(back.angular_velocity, o.angular_velocity);
}

TEST(ConvertCommand, RoundTripKeepsEveryField) {
  CommandSample c;
  c.mission_id = 42;
  c.command = MissionCommand::kReturnHome;
  c.effective_time = 120.5;
  c.seq = 3;
  c.issue_time = 120.0;
  const swarm_msgs_Command msg = to_msg(c);
  EXPECT_EQ(msg.kind, swarm_msgs_CMD_RETURN_HOME);
  const std::optional<CommandSample> back = from_msg(msg);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->mission_id, c.mission_id);
  EXPECT_EQ(back->command, c.command);
  EXPECT_EQ(back->effective_time, c.effective_time);
  EXPECT_EQ(back->seq, c.seq);
  EXPECT_EQ(back->issue_time, c.issue_time);
}

TEST(ConvertCommand, EveryKindMapsToItsIdlValueAndName) {
  const std::vector<std::tuple<MissionCommand, swarm_msgs_CommandKind, std::string>> kinds = {
      {MissionCommand::kExecute, swarm_msgs_CMD_EXECUTE, "EXECUTE"},
      {MissionCommand::kAbort, swarm_msgs_CMD_ABORT, "ABORT"},
      {MissionCommand::kReturnHome, swarm_msgs_CMD_RETURN_HOME, "RETURN_HOME"},
      {MissionCommand::kLand, swarm_msgs_CMD_LAND, "LAND"}};
  for (const auto& [command, msg, name] : kinds) {
    EXPECT_EQ(to_msg(command), msg) << name;
    EXPECT_EQ(from_msg(msg), command) << name;
    EXPECT_EQ(to_string(command), name);
    EXPECT_EQ(command_name(msg), name);
  }
}

TEST(ConvertCommand, KindOutsideTheEnumIsNoCommand) {
  const auto outside = static_cast<swarm_msgs_CommandKind>(swarm_msgs_CMD_LAND + 1);
  EXPECT_FALSE(from_msg(outside));
  swarm_msgs_Command msg{};
  msg.mission_id = 1;
  msg.kind = outside;
  EXPECT_FALSE(from_msg(msg));
}

}  // namespace
}  // namespace swarm::dds
