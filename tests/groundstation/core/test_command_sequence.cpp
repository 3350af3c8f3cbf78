// The shared sequence space of a mission's commands: two writers that each
// continue above what they have seen give seqs that every agent takes in
// the order written (the agents' rule: a seq above the newest taken for
// the mission, written out here as the reference).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <map>
#include <vector>

#include "swarm/groundstation/command_sequence.hpp"

namespace swarm::groundstation {
namespace {

// AgentCore::accept_command's ordering rule, per mission.
struct AgentSeqRule {
  std::map<uint32_t, uint32_t> newest;
  bool take(uint32_t mission_id, uint32_t seq) {
    uint32_t& n = newest[mission_id];
    if (seq <= n) return false;
    n = seq;
    return true;
  }
};

TEST(CommandSequence, CountsFromOneAlone) {
  CommandSequence s(7);
  EXPECT_EQ(s.next(), 1u);
  EXPECT_EQ(s.next(), 2u);
  EXPECT_EQ(s.newest(), 2u);
}

TEST(CommandSequence, ContinuesAboveAnotherWritersCommand) {
  // The console's RETURN_HOME (seq 1000) reached the agents before the
  // dispatch's EXECUTE: the EXECUTE must exceed it.
  CommandSequence dispatch(7);
  dispatch.observe(7, 1000);
  EXPECT_EQ(dispatch.next(), 1001u);
}

TEST(CommandSequence, OtherMissionsChangeNothing) {
  CommandSequence s(7);
  s.observe(6, 5000);
  s.observe(8, 9);
  EXPECT_EQ(s.next(), 1u);
  EXPECT_EQ(s.mission_id(), 7u);
}

TEST(CommandSequence, OlderSeqsDoNotLowerIt) {
  CommandSequence s(7);
  s.observe(7, 40);
  s.observe(7, 3);
  EXPECT_EQ(s.newest(), 40u);
  EXPECT_EQ(s.next(), 41u);
}

TEST(CommandSequence, InterleavedWritersAreEachTaken) {
  // Two writers, each seeing every sample written (gs/command is reliable),
  // alternate in a fixed pattern; the agents take every command.
  CommandSequence a(3);
  CommandSequence b(3);
  AgentSeqRule agent;
  const std::vector<int> writer = {0, 0, 1, 0, 1, 1, 1, 0, 1, 0};
  for (int w : writer) {
    CommandSequence& mine = w == 0 ? a : b;
    CommandSequence& other = w == 0 ? b : a;
    const std::optional<uint32_t> seq = mine.next();
    ASSERT_TRUE(seq.has_value());
    other.observe(3, *seq);
    mine.observe(3, *seq);  // a writer's reader also delivers its own sample
    EXPECT_TRUE(agent.take(3, *seq)) << "seq " << *seq << " of writer " << w;
  }
  // What counting alone would have done: writer b's first command (seq 1)
  // after a's two is dropped.
  AgentSeqRule alone;
  EXPECT_TRUE(alone.take(3, 1));
  EXPECT_TRUE(alone.take(3, 2));
  EXPECT_FALSE(alone.take(3, 1));
}

TEST(CommandSequence, ExhaustedAfterTheHighestSeq) {
  CommandSequence s(7);
  s.observe(7, std::numeric_limits<uint32_t>::max());
  EXPECT_FALSE(s.next().has_value());
  EXPECT_EQ(s.newest(), std::numeric_limits<uint32_t>::max());
}

}  // namespace
}  // namespace swarm::groundstation
