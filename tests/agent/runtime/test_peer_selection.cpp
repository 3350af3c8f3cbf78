// Which peers the local planner sees at a tick (AgentCore::peers_for_tick):
// the plan the clock announces, not a newer one; lost peers as constant
// bodies where predict_lost_body() puts them; rejoined peers avoided but
// out of the formation term.
#include <gtest/gtest.h>

#include "core_harness.hpp"

namespace swarm::agent::test {
namespace {

const planner::PeerTrajectory* find_peer(const std::vector<planner::PeerTrajectory>& peers,
                                         uint16_t id) {
  for (const planner::PeerTrajectory& p : peers) {
    if (p.uav_id == id) return &p;
  }
  return nullptr;
}

// Where a spline is at t, to compare two peers' plans.
Eigen::Vector3d at(const planner::PeerTrajectory& p, double t) { return p.spline.evaluate(t, 0); }

TEST(PeerSelection, LockstepTakesThePlanTheClockAnnouncesNotANewerOne) {
  CoreDriver d;
  const auto announced = line(0.0, {0, 0, 1}, {1, 0, 0});
  const auto newer = line(0.0, {0, 5, 1}, {1, 0, 0});
  d.core.accept_peer_trajectory(2, 3, announced);
  d.core.accept_peer_trajectory(2, 4, newer);
  const auto peers = d.core.peers_for_tick(clock_at(5, {{1, 0}, {2, 3}}));
  const planner::PeerTrajectory* p = find_peer(peers, 2);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(at(*p, 0.5), announced.evaluate(0.5, 0));
  EXPECT_TRUE(p->live);
  // An announced seq between two received ones: the newest at or below it.
  d.core.accept_peer_trajectory(2, 6, line(0.0, {0, 9, 1}, {1, 0, 0}));
  const auto later = d.core.peers_for_tick(clock_at(6, {{1, 0}, {2, 5}}));
  ASSERT_NE(find_peer(later, 2), nullptr);
  EXPECT_EQ(at(*find_peer(later, 2), 0.5), newer.evaluate(0.5, 0));
}

TEST(PeerSelection, AnnouncedPlanNotReceivedLeavesThePeerOut) {
  CoreDriver d;
  d.core.accept_peer_trajectory(2, 4, line(0.0, {0, 0, 1}, {1, 0, 0}));
  const auto peers = d.core.peers_for_tick(clock_at(5, {{1, 0}, {2, 3}}));
  EXPECT_EQ(find_peer(peers, 2), nullptr) << "only plans at or below the announced seq count";
}

TEST(PeerSelection, RealTimeTakesTheNewest) {
  CoreDriver d(1, core_params(), false);
  const auto newer = line(0.0, {0, 5, 1}, {1, 0, 0});
  d.core.accept_peer_trajectory(2, 3, line(0.0, {0, 0, 1}, {1, 0, 0}));
  d.core.accept_peer_trajectory(2, 4, newer);
  const auto peers = d.core.peers_for_tick(clock_at(5, {{1, 0}, {2, 3}}, false));
  ASSERT_NE(find_peer(peers, 2), nullptr);
  EXPECT_EQ(at(*find_peer(peers, 2), 0.5), newer.evaluate(0.5, 0));
  EXPECT_TRUE(find_peer(peers, 2)->live);
}

TEST(PeerSelection, UnlistedPeerBeforeTheMissionIsNotLive) {
  CoreDriver d;
  d.core.accept_peer_trajectory(2, 3, line(0.0, {0, 0, 1}, {1, 0, 0}));
  const auto peers = d.core.peers_for_tick(clock_at(5, {{1, 0}}));
  ASSERT_NE(find_peer(peers, 2), nullptr);
  EXPECT_FALSE(find_peer(peers, 2)->live);
  EXPECT_TRUE(find_peer(peers, 2)->in_formation);
}

TEST(PeerSelection, OwnPlansAreNeverPeers) {
  CoreDriver d;
  d.core.accept_peer_trajectory(1, 3, line(0.0, {0, 0, 1}, {1, 0, 0}));
  EXPECT_TRUE(d.core.peers_for_tick(clock_at(5, {{1, 3}})).empty());
}

TEST(PeerSelection, LostPeerBecomesAConstantBodyAtItsPredictedPosition) {
  CoreDriver d;
  d.take_mission(two_uav_mission());
  const auto announced = line(0.0, {-2, 2, 2}, {1, 0, 0});
  d.core.accept_peer_trajectory(2, 1, announced);
  d.tick(1, {{1, 0}, {2, 1}});
  // A newer plan arrives, but the peer is lost on the plan the last clock
  // announced: the same one on every agent.
  d.core.accept_peer_trajectory(2, 2, line(0.0, {-2, 9, 2}, {0, 1, 0}));
  d.tick(2, {{1, 0}});
  EXPECT_FALSE(d.core.membership().is_live(2));
  const double lost_at = 2 * kDt;
  const double now = 50 * kDt;
  const auto peers = d.core.peers_for_tick(clock_at(50, {{1, 0}}));
  ASSERT_EQ(peers.size(), 1u) << "the body only, not its plans";
  const planner::PeerTrajectory& body = peers.front();
  EXPECT_EQ(body.uav_id, 2);
  EXPECT_FALSE(body.live);
  const Eigen::Vector3d expected =
      predict_lost_body(announced.evaluate(lost_at, 0), announced.evaluate(lost_at, 1),
                        now - lost_at, 0.0, MembershipParams{});
  EXPECT_LT((at(body, now) - expected).norm(), 1e-12);
  EXPECT_LT((at(body, now + 3.0) - expected).norm(), 1e-12) << "constant over the tick's horizon";
  EXPECT_GT((expected - announced.evaluate(now, 0)).norm(), 0.1)
      << "the body brakes and descends instead of following its plan";
}

TEST(PeerSelection, RejoinedPeerIsAvoidedOutOfTheFormationUntilBackInItsSlot) {
  CoreDriver d;
  d.take_mission(two_uav_mission());
  d.core.accept_peer_trajectory(2, 1, line(0.0, {-2, 2, 2}, {0, 0, 0}));
  d.tick(1, {{1, 0}, {2, 1}});
  d.tick(2, {{1, 0}});          // lost
  d.tick(3, {{1, 0}, {2, 1}});  // readmitted: its body stays avoided
  auto peers = d.core.peers_for_tick(clock_at(4, {{1, 0}, {2, 1}}));
  ASSERT_EQ(peers.size(), 1u);
  EXPECT_FALSE(peers.front().live) << "still the body until a newer plan is announced";
  // Its climb, announced by the clock: the peer's own plan, live, catching up.
  d.core.accept_peer_trajectory(2, 2, line(0.0, {-20, 20, 2}, {0, 0, 0}));
  d.tick(4, {{1, 0}, {2, 2}});
  peers = d.core.peers_for_tick(clock_at(5, {{1, 0}, {2, 2}}));
  ASSERT_EQ(peers.size(), 1u);
  EXPECT_TRUE(peers.front().live);
  EXPECT_FALSE(peers.front().in_formation) << "far from its slot: out of the formation term";
  EXPECT_TRUE(d.core.membership().catching_up(2));
}

}  // namespace
}  // namespace swarm::agent::test
