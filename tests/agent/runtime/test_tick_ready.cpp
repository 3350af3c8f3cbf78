// When a lockstep tick may run (AgentCore::tick_ready): on the own state of
// the tick, the depth frame that state announces (unless the agent is out
// of the swarm), each live peer's announced trajectory, or the peer-sync
// timeout measured on the wall time passed in; real time never waits.
#include <gtest/gtest.h>

#include "core_harness.hpp"

namespace swarm::agent::test {
namespace {

TEST(TickReady, NoTickNoRun) {
  CoreDriver d;
  d.core.accept_state(state_at(3), 0.0);
  EXPECT_FALSE(d.core.tick_ready(0.0));
}

TEST(TickReady, WaitsForTheOwnStateOfTheTick) {
  CoreDriver d;
  d.core.accept_state(state_at(4), 0.0);
  d.core.accept_clock(clock_at(5, {{1, 0}}), 0.0);
  EXPECT_FALSE(d.core.tick_ready(0.0)) << "state of tick 4 for tick 5";
  d.core.accept_state(state_at(5), 0.0);
  EXPECT_TRUE(d.core.tick_ready(0.0));
}

TEST(TickReady, OlderStatesDoNotReplaceTheNewest) {
  CoreDriver d;
  d.core.accept_state(state_at(5), 0.0);
  d.core.accept_state(state_at(4), 0.0);
  d.core.accept_clock(clock_at(5, {{1, 0}}), 0.0);
  EXPECT_TRUE(d.core.tick_ready(0.0));
}

TEST(TickReady, WaitsForTheDepthFrameTheStateAnnounces) {
  CoreDriver d;
  d.core.accept_state(state_at(5, {0, 0, 0.08}, 3), 0.0);
  d.core.accept_clock(clock_at(5, {{1, 0}}), 0.0);
  d.core.accept_depth(frame_at(0.04, {0, 0, 0.1}), 2);
  EXPECT_FALSE(d.core.tick_ready(0.0)) << "frame 2, the state announces 3";
  d.core.accept_depth(frame_at(0.05, {0, 0, 0.1}), 3);
  EXPECT_TRUE(d.core.tick_ready(0.0));
}

TEST(TickReady, OutOfTheSwarmDoesNotWaitForDepthNorAnswer) {
  CoreDriver d;
  // A view that does not list this agent: it is out of the swarm.
  const TickOutputs out = d.tick(1, {{2, 0}});
  EXPECT_TRUE(d.core.membership().self_out());
  EXPECT_FALSE(out.answer) << "simworld does not list it: no answer";
  d.core.accept_state(state_at(2, {0, 0, 0.08}, 7), 0.0);
  d.core.accept_clock(clock_at(2, {{2, 0}}), 0.0);
  EXPECT_TRUE(d.core.tick_ready(0.0)) << "no frames are rendered for an unlisted UAV";
}

TEST(TickReady, ListedAgentAnswers) {
  CoreDriver d;
  EXPECT_TRUE(d.tick(1, {{1, 0}}).answer);
}

TEST(TickReady, LateJoinerIsOutUntilSimworldReadmitsIt) {
  CoreDriver fresh;
  fresh.tick(1, {{1, 0}});
  EXPECT_FALSE(fresh.core.membership().self_out()) << "present from tick 0";
  // A process whose first state is of a later tick was restarted: a view
  // that still lists its id is its predecessor's.
  AgentCore late(1, vehicle::VehicleParams{}, core_params(), true);
  late.accept_state(state_at(40), 0.0);
  late.accept_clock(clock_at(40, {{1, 0}}), 0.0);
  ASSERT_TRUE(late.tick_ready(0.0));
  EXPECT_FALSE(late.step(0.0).answer);
  EXPECT_TRUE(late.membership().self_out());
  late.accept_state(state_at(41), 0.0);
  late.accept_clock(clock_at(41, {}), 0.0);  // simworld failed the predecessor
  ASSERT_TRUE(late.tick_ready(0.0));
  EXPECT_FALSE(late.step(0.0).answer);
  late.accept_state(state_at(42), 0.0);
  late.accept_clock(clock_at(42, {{1, 0}}), 0.0);  // readmitted
  ASSERT_TRUE(late.tick_ready(0.0));
  EXPECT_TRUE(late.step(0.0).answer);
  EXPECT_FALSE(late.membership().self_out());
}

TEST(TickReady, WaitsForEachLivePeersAnnouncedTrajectory) {
  CoreDriver d;
  d.core.accept_state(state_at(5), 0.0);
  // Own entry and peers without a plan yet (seq 0) are not waited for.
  d.core.accept_clock(clock_at(5, {{1, 9}, {2, 3}, {3, 2}, {4, 0}}), 0.0);
  d.core.accept_peer_trajectory(2, 3, line(0.0, {0, 0, 1}, {1, 0, 0}));
  d.core.accept_peer_trajectory(3, 1, line(0.0, {0, 2, 1}, {1, 0, 0}));
  EXPECT_FALSE(d.core.tick_ready(0.0)) << "peer 3 announced seq 2, only seq 1 arrived";
  d.core.accept_peer_trajectory(3, 2, line(0.0, {0, 2, 1}, {1, 0, 0}));
  EXPECT_TRUE(d.core.tick_ready(0.0));
}

TEST(TickReady, NewerPeerPlanThanAnnouncedIsEnough) {
  CoreDriver d;
  d.core.accept_state(state_at(5), 0.0);
  d.core.accept_clock(clock_at(5, {{1, 0}, {2, 3}}), 0.0);
  d.core.accept_peer_trajectory(2, 4, line(0.0, {0, 0, 1}, {1, 0, 0}));
  EXPECT_TRUE(d.core.tick_ready(0.0));
}

TEST(TickReady, PeerSyncTimeoutOnTheWallTimePassedIn) {
  AgentParams params = core_params();
  params.peer_sync_timeout_s = 0.5;
  CoreDriver d(1, params);
  d.core.accept_state(state_at(5), 0.0);
  d.core.accept_clock(clock_at(5, {{1, 0}, {2, 3}}), 0.0);
  EXPECT_FALSE(d.core.tick_ready(10.0)) << "the wait begins";
  EXPECT_FALSE(d.core.tick_ready(10.4));
  EXPECT_FALSE(d.core.tick_ready(10.5)) << "not beyond the timeout yet";
  EXPECT_TRUE(d.core.tick_ready(10.51)) << "planning without the missing peer";
  d.core.step(10.51);
  // The next tick's wait is measured afresh.
  d.core.accept_state(state_at(6), 0.0);
  d.core.accept_clock(clock_at(6, {{1, 0}, {2, 4}}), 0.0);
  EXPECT_FALSE(d.core.tick_ready(20.0));
  EXPECT_FALSE(d.core.tick_ready(20.3));
  EXPECT_TRUE(d.core.tick_ready(20.6));
}

TEST(TickReady, RealTimeDoesNotWait) {
  CoreDriver d(1, core_params(), false);
  d.core.accept_state(state_at(5, {0, 0, 0.08}, 3), 0.0);
  d.core.accept_clock(clock_at(5, {{1, 0}, {2, 3}}, false), 0.0);
  EXPECT_TRUE(d.core.tick_ready(0.0)) << "no depth frame, no peer plan: real time runs anyway";
}

TEST(TickReady, AnsweredAndOlderTicksAreNotPendingAgain) {
  CoreDriver d;
  d.tick(3, {{1, 0}});
  EXPECT_EQ(d.core.answered_tick(), 3u);
  d.core.accept_clock(clock_at(3, {{1, 0}}), 0.0);  // republished while simworld waits
  d.core.accept_clock(clock_at(2, {{1, 0}}), 0.0);
  EXPECT_FALSE(d.core.pending_tick());
  d.core.accept_clock(clock_at(5, {{1, 0}}), 0.0);
  d.core.accept_clock(clock_at(4, {{1, 0}}), 0.0);
  ASSERT_TRUE(d.core.pending_tick());
  EXPECT_EQ(d.core.pending_tick()->tick, 5u) << "the newest tick is the one pending";
}

}  // namespace
}  // namespace swarm::agent::test
