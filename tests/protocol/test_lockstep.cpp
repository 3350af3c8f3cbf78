// The lockstep protocol's bookkeeping: tick k+1 only after every live agent
// answered k; silent agents fail after the timeout and the others go on.
#include <gtest/gtest.h>

#include "swarm/simworld/lockstep.hpp"

namespace swarm::simworld {
namespace {

LockstepParams params() {
  LockstepParams p;
  p.answer_timeout_s = 1.0;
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

TEST(Lockstep, SilentAgentFailsAfterTimeoutOthersGoOn) {
  LockstepCoordinator c({1, 2, 3}, params());
  for (uint16_t id : {1, 2, 3}) c.mark_joined(id);
  c.finish_startup();
  c.begin_tick(1, 0.0);
  c.record_answer(1, 1, 0);
  c.record_answer(3, 1, 0);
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
}

}  // namespace
}  // namespace swarm::simworld
