// simworld's view of which agents' heartbeat writers are alive: named
// liveliness reports, and the losses DDS counts but does not name (merged
// reports: two agents killed together).
#include <gtest/gtest.h>

#include "swarm/lockstep/writer_liveliness.hpp"

namespace swarm::simworld {
namespace {

constexpr double kSilenceS = 1.0;  // s, the heartbeat liveliness lease

// Writers 101..105 of UAVs 1..5, each with a heartbeat at wall time `t`,
// and the report of the last one's first assertion (5 alive).
WriterLiveliness five_agents(double t) {
  WriterLiveliness w(kSilenceS);
  for (uint16_t id = 1; id <= 5; ++id) w.on_heartbeat(100 + id, id, t);
  w.on_report(105, true, 5);
  return w;
}

TEST(WriterLiveliness, FirstHeartbeatMakesAWriterAlive) {
  WriterLiveliness w(kSilenceS);
  EXPECT_FALSE(w.alive(1, 0.0));
  EXPECT_EQ(w.on_heartbeat(11, 1, 0.0), WriterLiveliness::Seen::kFirstWriter);
  EXPECT_EQ(w.on_heartbeat(11, 1, 0.2), WriterLiveliness::Seen::kKnown);
  EXPECT_TRUE(w.alive(1, 0.2));
  EXPECT_EQ(w.uavs(), (std::set<uint16_t>{1}));
}

TEST(WriterLiveliness, NamedLossAndRegain) {
  WriterLiveliness w = five_agents(0.0);
  w.on_report(103, false, 4);
  EXPECT_FALSE(w.alive(3, 0.1));
  EXPECT_TRUE(w.alive(2, 0.1));
  EXPECT_EQ(w.unnamed_losses(), 0u);
  w.on_report(103, true, 5);  // continued after a freeze
  EXPECT_TRUE(w.alive(3, 0.2));
}

TEST(WriterLiveliness, CountsAgreeingKeepASilentWriterAlive) {
  // A slow agent whose heartbeats pause is not failed on silence alone:
  // only the stall timeout fails it while DDS reports it alive.
  WriterLiveliness w = five_agents(0.0);
  EXPECT_TRUE(w.alive(4, 30.0));
}

TEST(WriterLiveliness, MergedReportOfTwoLossesFindsTheSilentOne) {
  // UAVs 3 and 5 killed at t = 0.1: one report names 5 with counts of two
  // writers (direction unknown); the reader counts 3 alive.
  WriterLiveliness w = five_agents(0.0);
  for (uint16_t id : {1, 2, 4}) w.on_heartbeat(100 + id, id, 1.05);
  w.on_report(105, std::nullopt, 3);
  EXPECT_EQ(w.unnamed_losses(), 2u);
  EXPECT_FALSE(w.alive(3, 1.2));
  EXPECT_FALSE(w.alive(5, 1.2));
  for (uint16_t id : {1, 2, 4}) EXPECT_TRUE(w.alive(id, 1.2)) << id;
  // Within the lease of its last heartbeat a writer is not taken for a loss.
  EXPECT_TRUE(w.alive(3, 0.9));
}

TEST(WriterLiveliness, OneNamedAndOneHiddenLoss) {
  // The merged report names 5 as lost; the count shows a second loss.
  WriterLiveliness w = five_agents(0.0);
  for (uint16_t id : {1, 2, 4}) w.on_heartbeat(100 + id, id, 1.05);
  w.on_report(105, false, 3);
  EXPECT_EQ(w.unnamed_losses(), 1u);
  EXPECT_FALSE(w.alive(5, 1.1));
  EXPECT_FALSE(w.alive(3, 1.1));
  EXPECT_TRUE(w.alive(4, 1.1));
  // The participant lease ends: the hidden writer is named; counts agree.
  w.on_report(103, false, 3);
  EXPECT_EQ(w.unnamed_losses(), 0u);
  EXPECT_FALSE(w.alive(3, 20.0));
  EXPECT_TRUE(w.alive(4, 20.0));  // silent again, but counts agree
}

TEST(WriterLiveliness, RestartedAgentHasANewWriter) {
  WriterLiveliness w = five_agents(0.0);
  w.on_report(102, false, 4);
  EXPECT_FALSE(w.alive(2, 1.0));
  EXPECT_EQ(w.on_heartbeat(202, 2, 5.0), WriterLiveliness::Seen::kNewWriter);
  w.on_report(202, true, 5);
  EXPECT_TRUE(w.alive(2, 5.1));
  // The old writer's late reports do not touch the new one.
  w.on_report(102, false, 5);
  EXPECT_TRUE(w.alive(2, 5.2));
}

TEST(WriterLiveliness, ReportsOfWritersWithoutHeartbeatAreIgnored) {
  WriterLiveliness w = five_agents(0.0);
  w.on_report(999, false, 5);
  for (uint16_t id = 1; id <= 5; ++id) EXPECT_TRUE(w.alive(id, 0.5)) << id;
}

}  // namespace
}  // namespace swarm::simworld
