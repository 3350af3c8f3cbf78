// What a tick does (AgentCore::step): commands wait for their effective
// time and EXECUTE waits while the agent is out of the swarm in lockstep;
// depth enters the map only from EXECUTING on; odometry on the k * period
// grid; heartbeats and the input timeout between ticks; the estimator
// chosen by the parameters.
#include <gtest/gtest.h>

#include <cmath>

#include "core_harness.hpp"

namespace swarm::agent::test {
namespace {

constexpr uint32_t kMission = 9;  // two_uav_mission()

TEST(CommandTiming, ACommandWaitsForItsEffectiveTime) {
  CoreDriver d;
  d.take_mission(two_uav_mission());
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.05, 1});
  for (uint64_t k = 1; k < 5; ++k) {
    d.tick(k, {{1, 0}});
    EXPECT_EQ(d.core.state(), MissionState::kMissionReceived) << "tick " << k;
  }
  d.tick(5, {{1, 0}});
  EXPECT_EQ(d.core.state(), MissionState::kTakeoff);
}

TEST(CommandTiming, OnlyNewerCommandSeqsCount) {
  CoreDriver d;
  d.take_mission(two_uav_mission());
  d.core.accept_command({kMission, MissionCommand::kExecute, 1.0, 4});
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 4});  // repeated seq
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 3});  // older seq
  d.tick(1, {{1, 0}});
  EXPECT_EQ(d.core.state(), MissionState::kMissionReceived);
}

// A hostile or stale participant's commands for another mission, with any
// seq, must not move this mission's newest seq: the ground station's next
// command (seq 1 here) still counts.
TEST(CommandTiming, AnotherMissionsCommandsChangeNothing) {
  constexpr uint32_t kForeignMission = 777;
  constexpr uint32_t kHugeSeq = 0xFFFFFFFFu;
  CoreDriver d;
  d.take_mission(two_uav_mission());
  d.core.accept_command({kForeignMission, MissionCommand::kAbort, 0.0, kHugeSeq});
  d.core.accept_command({kForeignMission, MissionCommand::kLand, 0.0, kHugeSeq - 1});
  EXPECT_EQ(d.core.counters().commands_dropped, 2u);
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 1});
  d.tick(1, {{1, 0}});
  EXPECT_EQ(d.core.state(), MissionState::kTakeoff);
}

TEST(CommandTiming, SeqsBeforeTheMissionAreKeptPerMission) {
  constexpr uint32_t kForeignMission = 777;
  constexpr uint32_t kHugeSeq = 0xFFFFFFFFu;
  CoreDriver d;
  // Before any mission a command cannot be told apart: it is kept, and
  // dropped with its seq once the mission is known.
  d.core.accept_command({kForeignMission, MissionCommand::kAbort, 0.0, kHugeSeq});
  d.take_mission(two_uav_mission());
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 1});
  d.tick(1, {{1, 0}});
  EXPECT_EQ(d.core.state(), MissionState::kTakeoff);
}

TEST(CommandTiming, CommandsOfTooManyMissionsOrTooManyWaitingAreDropped) {
  CoreDriver d;
  for (uint32_t m = 1; m <= AgentCore::kMaxCommandMissions + 2; ++m) {
    d.core.accept_command({1000 + m, MissionCommand::kLand, 0.0, 1});
  }
  EXPECT_EQ(d.core.counters().commands_dropped, 2u);
  d.take_mission(two_uav_mission());
  constexpr double kFar = 1.0e5;  // s: never due in this test
  const uint32_t queued = static_cast<uint32_t>(AgentCore::kMaxPendingCommands);
  for (uint32_t seq = 1; seq <= queued + 3; ++seq) {
    d.core.accept_command({kMission, MissionCommand::kLand, kFar, seq});
  }
  EXPECT_EQ(d.core.counters().commands_dropped, 2u + 3u);
}

TEST(CommandTiming, ExecuteIsHeldWhileOutOfTheSwarmInLockstep) {
  CoreDriver d;
  d.take_mission(two_uav_mission());
  d.tick(1, {{1, 0}, {2, 0}});
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 1});
  d.tick(2, {{2, 0}});  // simworld dropped this agent
  EXPECT_TRUE(d.core.membership().self_out());
  d.tick(3, {{2, 0}});
  EXPECT_EQ(d.core.state(), MissionState::kMissionReceived) << "no take-off while out";
  d.tick(4, {{1, 0}, {2, 0}});  // readmitted
  EXPECT_EQ(d.core.state(), MissionState::kTakeoff);
}

TEST(CommandTiming, RealTimeDoesNotHoldExecute) {
  CoreDriver d(1, core_params(), false);
  d.take_mission(two_uav_mission());
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 1});
  d.tick(1, {{2, 0}}, {0, 0, 0.08}, false);
  EXPECT_EQ(d.core.state(), MissionState::kTakeoff);
}

TEST(DepthGating, NoMappingBeforeExecutingThenEveryFrame) {
  CoreDriver d;
  d.take_mission(two_uav_mission());
  const double execute_at = 0.05;
  d.core.accept_command({kMission, MissionCommand::kExecute, execute_at, 1});
  uint64_t k = 1;
  uint32_t seq = 0;
  for (; d.core.state() != MissionState::kExecuting && k < 2000; ++k) {
    d.core.accept_depth(frame_at(static_cast<double>(k) * kDt, {0, 0, 1}), ++seq);
    d.tick(k, {{1, 0}});
    if (d.core.state() != MissionState::kExecuting) {
      EXPECT_EQ(d.core.counters().depth_frames, 0u) << to_string(d.core.state());
    }
  }
  ASSERT_EQ(d.core.state(), MissionState::kExecuting);
  EXPECT_NEAR(static_cast<double>(k) * kDt, execute_at + two_uav_mission().takeoff_duration,
              2 * kDt);
  EXPECT_EQ(d.core.counters().depth_frames, 0u)
      << "the frame of the tick that entered EXECUTING was taken in TAKEOFF";
  d.core.accept_depth(frame_at(static_cast<double>(k) * kDt, {0, 0, 1}), ++seq);
  d.tick(k++, {{1, 0}});
  EXPECT_EQ(d.core.counters().depth_frames, 1u);
  d.tick(k++, {{1, 0}});
  EXPECT_EQ(d.core.counters().depth_frames, 1u) << "a frame is mapped once";
}

TEST(Odometry, PublishedOnTheGridOfItsPeriod) {
  AgentParams params = core_params();
  params.odometry_period_s = 0.05;
  CoreDriver d(1, params);
  std::vector<uint64_t> published;
  for (uint64_t k = 1; k <= 40; ++k) {
    if (d.tick(k, {{1, 0}}).odometry) published.push_back(k);
  }
  EXPECT_EQ(published, (std::vector<uint64_t>{1, 5, 10, 15, 20, 25, 30, 35, 40}));
}

TEST(Odometry, ZeroPeriodPublishesEveryTick) {
  AgentParams params = core_params();
  params.odometry_period_s = 0.0;
  CoreDriver d(1, params);
  for (uint64_t k = 1; k <= 5; ++k) EXPECT_TRUE(d.tick(k, {{1, 0}}).odometry) << k;
}

TEST(Odometry, CarriesTheStampOfTheStateAndTheEstimate) {
  CoreDriver d;
  const TickOutputs out = d.tick(1, {{1, 0}}, {1.5, -2.0, 0.08});
  ASSERT_TRUE(out.odometry);
  EXPECT_EQ(out.odometry->stamp, state_at(1).stamp);
  EXPECT_EQ(out.odometry->position, Eigen::Vector3d(1.5, -2.0, 0.08));
  EXPECT_EQ(out.odometry->uav_id, 1);
}

TEST(Supervision, PeriodicHeartbeatOnThePassedWallTime) {
  AgentParams params = core_params();
  params.heartbeat_period_s = 0.2;
  CoreDriver d(1, params);
  const uint32_t first = d.core.heartbeat(0.5).seq;
  EXPECT_FALSE(d.core.supervise(0.6));
  const auto hb = d.core.supervise(0.75);
  ASSERT_TRUE(hb);
  EXPECT_EQ(hb->seq, first + 1);
  EXPECT_EQ(hb->state, MissionState::kReady);
  EXPECT_FALSE(d.core.supervise(0.85)) << "the period counts from the last heartbeat";
}

TEST(Supervision, HeartbeatsTellTheStateTheRoleAndTheFlightTimeLeft) {
  CoreDriver d;
  d.take_mission(two_uav_mission());
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 1});
  const TickOutputs out = d.tick(1, {{1, 0}, {2, 0}});
  EXPECT_EQ(d.core.state(), MissionState::kTakeoff);
  const Heartbeat hb = d.core.heartbeat(d.wall);
  EXPECT_EQ(hb.state, MissionState::kTakeoff);
  EXPECT_TRUE(hb.is_central) << "the mission's central";
  EXPECT_EQ(hb.mission_id, kMission);
  EXPECT_EQ(hb.last_tick, 1u);
  EXPECT_DOUBLE_EQ(hb.flight_time_left, AgentParams{}.endurance_s - kDt);
  EXPECT_EQ(hb.stamp, kDt) << "simulation time of the last tick";
  (void)out;
}

// A ground station restarted during the mission republishes this EXECUTE
// for agents that join later: every heartbeat says which one was taken.
TEST(Supervision, HeartbeatsTellTheExecuteTaken) {
  CoreDriver d;
  d.take_mission(two_uav_mission());
  Heartbeat before = d.core.heartbeat(d.wall);
  EXPECT_EQ(before.execute_time, Heartbeat::kNoExecute);
  EXPECT_EQ(before.execute_seq, 0u);
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 4});
  d.tick(1, {{1, 0}, {2, 0}});
  ASSERT_EQ(d.core.state(), MissionState::kTakeoff);
  const Heartbeat hb = d.core.heartbeat(d.wall);
  EXPECT_DOUBLE_EQ(hb.execute_time, 0.0);
  EXPECT_EQ(hb.execute_seq, 4u);
}

TEST(Supervision, SilentInputsWhileFlyingMeanFailsafe) {
  AgentParams params = core_params();
  params.input_timeout_s = 2.0;
  CoreDriver d(1, params);
  d.take_mission(two_uav_mission());
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 1});
  d.tick(1, {{1, 0}});
  ASSERT_EQ(d.core.state(), MissionState::kTakeoff);
  const double last_input = d.wall;
  for (double w = last_input; w < last_input + 2.0; w += 0.05) d.core.supervise(w);
  EXPECT_EQ(d.core.state(), MissionState::kTakeoff) << "not beyond the timeout yet";
  d.core.supervise(last_input + 2.05);
  EXPECT_EQ(d.core.state(), MissionState::kFailsafe);
}

TEST(Supervision, AStoppedProcessJudgesItsInputsAfresh) {
  AgentParams params = core_params();
  params.input_timeout_s = 2.0;
  CoreDriver d(1, params);
  d.take_mission(two_uav_mission());
  d.core.accept_command({kMission, MissionCommand::kExecute, 0.0, 1});
  d.tick(1, {{1, 0}});
  d.core.supervise(d.wall);
  // The loop itself did not run for 30 s (SIGSTOP): no verdict on the gap.
  const double resumed = d.wall + 30.0;
  d.core.supervise(resumed);
  EXPECT_EQ(d.core.state(), MissionState::kTakeoff);
  // Running again, the loop checks every few tens of ms; the inputs stay silent.
  for (double w = resumed; w < resumed + 1.9; w += 0.05) d.core.supervise(w);
  EXPECT_EQ(d.core.state(), MissionState::kTakeoff);
  for (double w = resumed + 1.9; w < resumed + 2.2; w += 0.05) d.core.supervise(w);
  EXPECT_EQ(d.core.state(), MissionState::kFailsafe) << "silent after it ran again";
}

TEST(EstimatorSelection, TheParametersChooseTheEstimator) {
  AgentParams direct = core_params();
  direct.estimation = Estimation::kDirect;
  AgentParams ekf = core_params();
  ekf.estimation = Estimation::kEkf;
  CoreDriver a(1, direct), b(1, ekf);
  EXPECT_NE(dynamic_cast<const DirectEstimator*>(&a.core.estimator()), nullptr);
  EXPECT_NE(dynamic_cast<const EkfEstimator*>(&b.core.estimator()), nullptr);
  EXPECT_TRUE(dynamic_cast<const EkfEstimator&>(b.core.estimator()).filter().initialized() ==
              false);
  b.tick(1, {{1, 0}});
  EXPECT_TRUE(dynamic_cast<const EkfEstimator&>(b.core.estimator()).filter().initialized())
      << "the tick's estimate went through the EKF";
}

}  // namespace
}  // namespace swarm::agent::test
