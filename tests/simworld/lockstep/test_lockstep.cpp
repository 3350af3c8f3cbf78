// The lockstep protocol's bookkeeping: tick k+1 only after every live agent
// answered k; silent agents fail after the timeout and the others go on.
#include <gtest/gtest.h>

#include "swarm/lockstep/lockstep.hpp"

namespace swarm::simworld {
namespace {

LockstepParams params() {
  LockstepParams p;
  p.answer_timeout_s = 1.0;
  p.stall_timeout_s = 4.0;
  p.startup_timeout_s = 5.0;
  return p;
}

TEST(Lockstep, StartsWhenAllJoinedAndFailsTheMissing) {
  LockstepCoordinator c({1, 2, 3}, params());
  c.begin_startup(0.0);
  c.mark_joined(1);
  c.mark_joined(3);
  c.mark_joined(7);  // not expected: ignored
  EXPECT_FALSE(c.all_joined());
  EXPECT_FALSE(c.startup_expired(4.9));
  EXPECT_TRUE(c.startup_expired(5.0));
  EXPECT_EQ(c.finish_startup(), std::vector<uint16_t>{2});
  EXPECT_EQ(c.live(), (std::set<uint16_t>{1, 3}));
  EXPECT_EQ(c.failed(), (std::set<uint16_t>{2}));
}

TEST(Lockstep, TickCompletesOnlyWhenEveryLiveAgentAnswered) {
  LockstepCoordinator c({1, 2}, params());
  c.mark_joined(1);
  c.mark_joined(2);
  ASSERT_TRUE(c.all_joined());
  c.finish_startup();
  c.begin_tick(1, 10.0);
  EXPECT_FALSE(c.all_answered());
  EXPECT_EQ(c.record_answer(1, 1, 0), AnswerStatus::kAccepted);
  EXPECT_FALSE(c.all_answered());
  EXPECT_EQ(c.record_answer(1, 1, 0), AnswerStatus::kDuplicate);
  EXPECT_EQ(c.record_answer(2, 2, 0), AnswerStatus::kFuture);
  EXPECT_FALSE(c.all_answered());
  EXPECT_EQ(c.record_answer(2, 1, 5), AnswerStatus::kAccepted);
  EXPECT_TRUE(c.all_answered());
  EXPECT_EQ(c.trajectory_seq(2), 5u);
  c.begin_tick(2, 10.1);
  EXPECT_FALSE(c.all_answered());
  EXPECT_EQ(c.record_answer(1, 1, 0), AnswerStatus::kStale);
  EXPECT_EQ(c.record_answer(9, 2, 0), AnswerStatus::kUnknownAgent);
}

TEST(Lockstep, SilentAgentWithDeadWriterFailsAfterAnswerTimeoutOthersGoOn) {
  LockstepCoordinator c({1, 2, 3}, params());
  for (uint16_t id : {1, 2, 3}) c.mark_joined(id);
  c.finish_startup();
  c.begin_tick(1, 0.0);
  c.record_answer(1, 1, 0);
  c.record_answer(3, 1, 0);
  c.set_writer_alive(2, false);         // DDS: its heartbeat writer's lease expired
  EXPECT_TRUE(c.expire(0.99).empty());  // not yet
  EXPECT_EQ(c.expire(1.0), std::vector<uint16_t>{2});
  EXPECT_TRUE(c.all_answered());
  EXPECT_EQ(c.live(), (std::set<uint16_t>{1, 3}));
  // The failed agent's late answers are not counted.
  EXPECT_EQ(c.record_answer(2, 1, 0), AnswerStatus::kFailedAgent);
  c.begin_tick(2, 1.0);
  c.record_answer(1, 2, 0);
  c.record_answer(3, 2, 0);
  EXPECT_TRUE(c.all_answered());
}

TEST(Lockstep, SecondOfTwoDeadAgentsIsNotWaitedForTwice) {
  // Agents 2 and 3 die together; 3 had answered tick 1 just before. 2 fails
  // on tick 1; on tick 2 agent 3 has already been quiet for the timeout.
  LockstepCoordinator c({1, 2, 3}, params());
  for (uint16_t id : {1, 2, 3}) c.mark_joined(id);
  c.finish_startup();
  c.begin_tick(1, 0.0);
  c.record_answer(1, 1, 0, 0.05);
  c.record_answer(3, 1, 0, 0.1);
  c.set_writer_alive(2, false);
  c.set_writer_alive(3, false);
  EXPECT_EQ(c.expire(1.0), std::vector<uint16_t>{2});
  c.begin_tick(2, 1.0);
  c.record_answer(1, 2, 0, 1.01);
  EXPECT_EQ(c.expire(1.1), std::vector<uint16_t>{3});
}

TEST(Lockstep, SlowAgentWithLiveWriterIsWaitedForUntilTheStallTimeout) {
  // Heavy load: agent 2 takes 3 s for a tick but its process runs, so DDS
  // keeps its liveliness. It is not failed at the answer timeout.
  LockstepCoordinator c({1, 2}, params());
  c.mark_joined(1);
  c.mark_joined(2);
  c.finish_startup();
  c.begin_tick(1, 10.0);
  c.record_answer(1, 1, 0);
  EXPECT_TRUE(c.expire(11.5).empty());
  EXPECT_TRUE(c.expire(13.9).empty());
  EXPECT_EQ(c.record_answer(2, 1, 0), AnswerStatus::kAccepted);
  EXPECT_TRUE(c.all_answered());
  EXPECT_TRUE(c.failed().empty());
  // A hung agent (alive for DDS, never answering) fails at the stall timeout.
  c.begin_tick(2, 20.0);
  c.record_answer(1, 2, 0);
  EXPECT_TRUE(c.expire(23.99).empty());
  EXPECT_EQ(c.expire(24.0), std::vector<uint16_t>{2});
}

TEST(Lockstep, AnsweringAgentIsNotFailedWhateverItsLiveliness) {
  LockstepCoordinator c({1, 2}, params());
  c.mark_joined(1);
  c.mark_joined(2);
  c.finish_startup();
  c.set_writer_alive(2, false);
  c.begin_tick(1, 0.0);
  c.record_answer(1, 1, 0);
  c.record_answer(2, 1, 0);
  EXPECT_TRUE(c.expire(10.0).empty());
  // Liveliness back (e.g. a continued process): the fast rule no longer applies.
  c.set_writer_alive(2, true);
  EXPECT_TRUE(c.writer_alive(2));
  c.begin_tick(2, 10.0);
  c.record_answer(1, 2, 0);
  EXPECT_TRUE(c.expire(12.0).empty());
}

TEST(Lockstep, TrajectorySeqNeverGoesBack) {
  LockstepCoordinator c({1}, params());
  c.mark_joined(1);
  c.finish_startup();
  c.begin_tick(1, 0.0);
  c.record_answer(1, 1, 4);
  c.begin_tick(2, 0.0);
  c.record_answer(1, 2, 3);
  EXPECT_EQ(c.trajectory_seq(1), 4u);
}

TEST(LockstepParams, LoadsAndRejectsBadValues) {
  LockstepParams p;
  p.load(ConfigNode::from_string("answer_timeout_s: 0.5\n", "l.yaml"));
  EXPECT_DOUBLE_EQ(p.answer_timeout_s, 0.5);
  EXPECT_THROW(p.load(ConfigNode::from_string("answer_timeout_s: -1\n", "l.yaml")), ConfigError);
  EXPECT_THROW(p.load(ConfigNode::from_string("answer_timeout: 1\n", "l.yaml")), ConfigError);
  // The stall rule must not be shorter than the liveliness rule.
  EXPECT_THROW(
      p.load(ConfigNode::from_string("answer_timeout_s: 3\nstall_timeout_s: 2\n", "l.yaml")),
      ConfigError);
  EXPECT_THROW(p.load(ConfigNode::from_string("keepalive_period_s: 0.5\n", "l.yaml")), ConfigError);
}

TEST(Lockstep, FailedAgentIsReadmittedOnlyWhenItAsksAfterTheFailureAndRuns) {
  LockstepCoordinator c({1, 2, 3}, params());
  for (uint16_t id : {1, 2, 3}) c.mark_joined(id);
  c.finish_startup();
  c.begin_tick(1, 0.0);
  c.request_rejoin(2, 1);  // live: not a request to rejoin
  c.set_writer_alive(2, false);
  c.record_answer(1, 1, 5);
  c.record_answer(3, 1, 5);
  c.record_answer(2, 1, 7);
  c.begin_tick(2, 0.1);
  c.record_answer(1, 2, 5);
  c.record_answer(3, 2, 5);
  ASSERT_EQ(c.expire(1.2), std::vector<uint16_t>{2});
  EXPECT_TRUE(c.rejoin_candidates().empty());  // no request after the failure
  EXPECT_FALSE(c.readmit(2));
  c.request_rejoin(2, 2);  // its last tick is the one it failed in
  EXPECT_TRUE(c.rejoin_candidates().empty());
  c.request_rejoin(2, 3);                      // it has run a tick that does not list it
  EXPECT_TRUE(c.rejoin_candidates().empty());  // writer still not alive
  c.set_writer_alive(2, true);
  EXPECT_EQ(c.rejoin_candidates(), std::vector<uint16_t>{2});
  EXPECT_FALSE(c.readmit(1));  // live, not a candidate
  ASSERT_TRUE(c.readmit(2));
  EXPECT_TRUE(c.rejoin_candidates().empty());
  EXPECT_EQ(c.live(), (std::set<uint16_t>{1, 2, 3}));
  EXPECT_TRUE(c.failed().empty());
  // The trajectory seq is kept: the rejoiner continues above it.
  EXPECT_EQ(c.trajectory_seq(2), 7u);
  // It must answer from the next tick on, and its silence counts from the
  // tick's opening, not from its last answer before the failure.
  c.begin_tick(3, 10.0);
  c.record_answer(1, 3, 5);
  c.record_answer(3, 3, 5);
  EXPECT_FALSE(c.all_answered());
  c.set_writer_alive(2, false);
  EXPECT_TRUE(c.expire(10.4).empty());
  EXPECT_EQ(c.expire(10.5 + params().answer_timeout_s), std::vector<uint16_t>{2});
  EXPECT_EQ(c.record_answer(2, 3, 8), AnswerStatus::kFailedAgent);
}

TEST(Lockstep, ANewProcessReplacingALiveAgentFailsTheOldOneAtOnce) {
  LockstepCoordinator c({1, 2}, params());
  c.mark_joined(1);
  c.mark_joined(2);
  c.finish_startup();
  c.begin_tick(1, 0.0);
  c.record_answer(1, 1, 3);
  EXPECT_TRUE(c.writer_replaced(2));
  EXPECT_EQ(c.failed(), (std::set<uint16_t>{2}));
  EXPECT_TRUE(c.all_answered()) << "the dead process is not waited for";
  EXPECT_FALSE(c.writer_replaced(2)) << "already failed";
  // The new process asks to rejoin and is readmitted like any other.
  c.request_rejoin(2, 2);
  EXPECT_TRUE(c.readmit(2));
}

TEST(Lockstep, ARequestBeforeAFailureDoesNotCountAndReadmissionCanBeOff) {
  LockstepParams p = params();
  LockstepCoordinator c({1, 2}, p);
  c.mark_joined(1);
  c.mark_joined(2);
  c.finish_startup();
  c.declare_failed(2);
  c.request_rejoin(2, 1);
  c.declare_failed(2);  // failed again (e.g. crashed): the request is void
  EXPECT_TRUE(c.rejoin_candidates().empty());
  p.readmit_failed = false;
  LockstepCoordinator off({1, 2}, p);
  off.mark_joined(1);
  off.finish_startup();
  off.request_rejoin(2, 1);
  EXPECT_TRUE(off.rejoin_candidates().empty());
  EXPECT_FALSE(off.readmit(2));
  EXPECT_EQ(off.failed(), (std::set<uint16_t>{2}));
}

}  // namespace
}  // namespace swarm::simworld
