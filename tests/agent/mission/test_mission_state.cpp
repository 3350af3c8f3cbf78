// The agent's mission state machine: the nominal sequence, commands in every
// state, and the failsafe.
#include <gtest/gtest.h>

#include "swarm/mission/mission_state.hpp"

namespace swarm::agent {
namespace {

FlightProgress with_state() {
  FlightProgress p;
  p.have_state = true;
  return p;
}

MissionStateMachine in_state(MissionState target) {
  MissionStateMachine m;
  FlightProgress p = with_state();
  m.on_tick(p);  // READY
  if (target == MissionState::kReady) return m;
  m.on_mission(7);
  if (target == MissionState::kMissionReceived) return m;
  m.on_command(7, MissionCommand::kExecute);
  if (target == MissionState::kTakeoff) return m;
  p.takeoff_done = true;
  m.on_tick(p);
  if (target == MissionState::kExecuting) return m;
  p.route_done = true;
  m.on_tick(p);
  if (target == MissionState::kReturnHome) return m;
  p.at_home = true;
  m.on_tick(p);
  if (target == MissionState::kLanding) return m;
  p.landed = true;
  m.on_tick(p);
  return m;
}

TEST(MissionState, NominalSequence) {
  MissionStateMachine m;
  EXPECT_EQ(m.state(), MissionState::kBoot);
  EXPECT_FALSE(m.on_tick(FlightProgress{}));  // no state yet
  EXPECT_TRUE(m.on_tick(with_state()));
  EXPECT_EQ(m.state(), MissionState::kReady);
  EXPECT_FALSE(m.on_command(7, MissionCommand::kExecute));  // no mission yet
  EXPECT_TRUE(m.on_mission(7));
  EXPECT_EQ(m.state(), MissionState::kMissionReceived);
  EXPECT_FALSE(m.on_command(8, MissionCommand::kExecute));  // other mission
  EXPECT_TRUE(m.on_command(7, MissionCommand::kExecute));
  EXPECT_EQ(m.state(), MissionState::kTakeoff);
  EXPECT_EQ(in_state(MissionState::kLanded).state(), MissionState::kLanded);
}

TEST(MissionState, StatesOfTheHelper) {
  for (MissionState s :
       {MissionState::kReady, MissionState::kMissionReceived, MissionState::kTakeoff,
        MissionState::kExecuting, MissionState::kReturnHome, MissionState::kLanding,
        MissionState::kLanded}) {
    EXPECT_EQ(in_state(s).state(), s) << to_string(s);
  }
}

TEST(MissionState, CommandsHonouredInAirborneStates) {
  for (MissionState s : {MissionState::kTakeoff, MissionState::kExecuting}) {
    auto m = in_state(s);
    EXPECT_TRUE(m.on_command(7, MissionCommand::kAbort)) << to_string(s);
    EXPECT_EQ(m.state(), MissionState::kAborted);
    auto r = in_state(s);
    EXPECT_TRUE(r.on_command(7, MissionCommand::kReturnHome));
    EXPECT_EQ(r.state(), MissionState::kReturnHome);
    auto l = in_state(s);
    EXPECT_TRUE(l.on_command(7, MissionCommand::kLand));
    EXPECT_EQ(l.state(), MissionState::kLanding);
  }
  auto m = in_state(MissionState::kReturnHome);
  EXPECT_TRUE(m.on_command(7, MissionCommand::kLand));
  EXPECT_EQ(m.state(), MissionState::kLanding);
  // Abort before take-off cancels the mission; a landed UAV ignores flight commands.
  auto pre = in_state(MissionState::kMissionReceived);
  EXPECT_TRUE(pre.on_command(7, MissionCommand::kAbort));
  EXPECT_EQ(pre.state(), MissionState::kReady);
  auto landed = in_state(MissionState::kLanded);
  EXPECT_FALSE(landed.on_command(7, MissionCommand::kLand));
  EXPECT_FALSE(landed.on_command(7, MissionCommand::kReturnHome));
}

TEST(MissionState, AbortHoversThenLands) {
  auto m = in_state(MissionState::kExecuting);
  m.on_command(7, MissionCommand::kAbort);
  FlightProgress p = with_state();
  EXPECT_FALSE(m.on_tick(p));
  p.hover_settled = true;
  EXPECT_TRUE(m.on_tick(p));
  EXPECT_EQ(m.state(), MissionState::kLanding);
}

TEST(MissionState, LostInputsEnterFailsafeThenLand) {
  auto m = in_state(MissionState::kExecuting);
  FlightProgress p = with_state();
  p.inputs_lost = true;
  EXPECT_TRUE(m.on_tick(p));
  EXPECT_EQ(m.state(), MissionState::kFailsafe);
  p.hover_settled = true;
  EXPECT_TRUE(m.on_tick(p));
  EXPECT_EQ(m.state(), MissionState::kLanding);
  // On the ground, lost inputs change nothing.
  auto ground = in_state(MissionState::kReady);
  EXPECT_FALSE(ground.on_tick(p));
}

TEST(MissionState, DroppedAgentStandsByAndTakesOffAgainOnExecute) {
  for (MissionState st : {MissionState::kTakeoff, MissionState::kExecuting,
                          MissionState::kReturnHome, MissionState::kLanding}) {
    MissionStateMachine m = in_state(st);
    ASSERT_EQ(m.state(), st);
    ASSERT_TRUE(m.on_dropped()) << to_string(st);
    EXPECT_EQ(m.state(), MissionState::kMissionReceived);
    EXPECT_FALSE(m.airborne_state());
    EXPECT_EQ(m.mission_id(), 7u);
    EXPECT_FALSE(m.on_dropped());  // once
    // Lost inputs do not matter on the ground; EXECUTE flies it again.
    FlightProgress lost = with_state();
    lost.inputs_lost = true;
    EXPECT_FALSE(m.on_tick(lost));
    ASSERT_TRUE(m.on_command(7, MissionCommand::kExecute));
    EXPECT_EQ(m.state(), MissionState::kTakeoff);
  }
  for (MissionState st :
       {MissionState::kReady, MissionState::kMissionReceived, MissionState::kLanded}) {
    MissionStateMachine m = in_state(st);
    EXPECT_FALSE(m.on_dropped()) << to_string(st);
    EXPECT_EQ(m.state(), st);
  }
  MissionStateMachine boot;
  EXPECT_FALSE(boot.on_dropped());
}

TEST(MissionState, NewerMissionReplacesOneNotYetStarted) {
  auto m = in_state(MissionState::kMissionReceived);
  EXPECT_TRUE(m.on_mission(8));
  EXPECT_EQ(m.mission_id(), 8u);
  EXPECT_FALSE(m.on_mission(8));  // same one again
  auto flying = in_state(MissionState::kExecuting);
  EXPECT_FALSE(flying.on_mission(9));
  EXPECT_EQ(flying.mission_id(), 7u);
}

// A UAV not selected stands by on the ground: EXECUTE does not move it,
// and a later mission that gives it a slot is taken.
TEST(MissionState, StandbyStaysOnTheGroundUntilAMissionSelectsIt) {
  MissionStateMachine m = in_state(MissionState::kReady);
  EXPECT_TRUE(m.on_standby(7));
  EXPECT_EQ(m.state(), MissionState::kStandby);
  EXPECT_EQ(m.mission_id(), 7u);
  EXPECT_FALSE(m.on_standby(7));
  EXPECT_FALSE(m.on_command(7, MissionCommand::kExecute));
  EXPECT_FALSE(m.airborne_state());
  EXPECT_TRUE(m.on_mission(8));
  EXPECT_EQ(m.state(), MissionState::kMissionReceived);
  // Not from the air.
  MissionStateMachine flying = in_state(MissionState::kExecuting);
  EXPECT_FALSE(flying.on_standby(9));
}

// A mission the agent cannot fly is rejected with its reason, before take-off
// only; EXECUTE then does nothing; a newer mission can still be taken.
TEST(MissionState, RejectedKeepsTheReasonAndTakesANewerMission) {
  MissionStateMachine m = in_state(MissionState::kReady);
  EXPECT_TRUE(m.on_rejected(7, "waypoint 1 misses its window"));
  EXPECT_EQ(m.state(), MissionState::kRejected);
  EXPECT_EQ(m.last_reason(), "waypoint 1 misses its window");
  EXPECT_FALSE(m.on_command(7, MissionCommand::kExecute));
  EXPECT_TRUE(m.on_mission(8));
  EXPECT_EQ(m.state(), MissionState::kMissionReceived);
  MissionStateMachine flying = in_state(MissionState::kTakeoff);
  EXPECT_FALSE(flying.on_rejected(7, "late"));
  EXPECT_EQ(flying.state(), MissionState::kTakeoff);
}

}  // namespace
}  // namespace swarm::agent
