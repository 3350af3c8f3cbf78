// Swarm membership: peers lost from the lockstep live list (the
// same view on every agent) or, in real time, from heartbeat age, DDS
// liveliness and missed deadlines; deterministic election of a new central
// (capability, then lowest id); rejoin in real time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "swarm/membership/swarm_membership.hpp"

namespace swarm::agent {
namespace {

using Kind = MembershipChange::Kind;

// Five members; UAV 1 is the mission's central (capability 0 = the centre
// slot), the four corners have equal capability.
std::vector<Member> square() { return {{1, 0}, {2, -2830}, {3, -2830}, {4, -2830}, {5, -2830}}; }

SwarmMembership make(uint16_t own) {
  SwarmMembership m(own, MembershipParams{});
  m.set_mission(square(), 1);
  return m;
}

bool has(const std::vector<MembershipChange>& changes, Kind kind, uint16_t id) {
  return std::any_of(changes.begin(), changes.end(),
                     [&](const MembershipChange& c) { return c.kind == kind && c.id == id; });
}

TEST(ElectCentral, HighestCapabilityThenLowestIdAmongLive) {
  std::vector<ElectionCandidate> c{{4, true, 5}, {2, true, 7}, {3, true, 7}, {1, false, 99}};
  EXPECT_EQ(elect_central(c), 2);
  c[1].live = false;
  EXPECT_EQ(elect_central(c), 3);
  c[1].live = true;
  c[1].capability = 8;
  EXPECT_EQ(elect_central(c), 2);
  for (auto& x : c) x.live = false;
  EXPECT_EQ(elect_central(c), std::nullopt);
}

TEST(ElectCentral, DoesNotDependOnCandidateOrder) {
  std::vector<ElectionCandidate> c;
  for (uint16_t id = 1; id <= 12; ++id)
    c.push_back({id, id % 3 != 0, static_cast<int64_t>(id % 4)});
  const auto expected = elect_central(c);
  ASSERT_TRUE(expected);
  // Live ids with capability 3 (the maximum): 7, 11 -> 7.
  EXPECT_EQ(*expected, 7);
  std::mt19937 rng(9);
  for (int i = 0; i < 50; ++i) {
    std::shuffle(c.begin(), c.end(), rng);
    EXPECT_EQ(elect_central(c), expected);
  }
}

TEST(SwarmMembership, LockstepViewDropsTheMissingPeerOnceOnEveryAgent) {
  std::vector<SwarmMembership> agents;
  for (uint16_t id = 1; id <= 5; ++id) agents.push_back(make(id));
  const std::vector<uint16_t> all{1, 2, 3, 4, 5};
  const std::vector<uint16_t> without3{1, 2, 4, 5};
  for (auto& a : agents) EXPECT_TRUE(a.on_lockstep_view(all).empty());
  for (uint16_t id = 1; id <= 5; ++id) {
    SwarmMembership& a = agents[id - 1];
    const auto changes = a.on_lockstep_view(without3);
    if (id == 3) {
      EXPECT_TRUE(a.self_dropped());
      EXPECT_FALSE(a.is_central());
    } else {
      ASSERT_EQ(changes.size(), 1u) << "agent " << id;
      EXPECT_TRUE(has(changes, Kind::kLost, 3));
      EXPECT_EQ(changes[0].reason, LossReason::kLockstepView);
      EXPECT_FALSE(a.self_dropped());
    }
    EXPECT_FALSE(a.is_live(3));
    EXPECT_EQ(a.live_members(), without3);
    EXPECT_EQ(a.lost_members(), std::vector<uint16_t>{3});
    EXPECT_EQ(a.central(), 1) << "a corner loss keeps the central";
    // Reported once.
    EXPECT_TRUE(a.on_lockstep_view(without3).empty());
    EXPECT_FALSE(a.is_live(3));
  }
}

TEST(SwarmMembership, ReadmittedMemberRejoinsOnEveryAgentAtTheSameViewAndCatchesUp) {
  std::vector<SwarmMembership> agents;
  for (uint16_t id = 1; id <= 5; ++id) agents.push_back(make(id));
  const std::vector<uint16_t> all{1, 2, 3, 4, 5};
  const std::vector<uint16_t> without3{1, 2, 4, 5};
  for (auto& a : agents) {
    a.on_lockstep_view(all);
    a.on_lockstep_view(without3);
    a.on_lockstep_view(without3);
  }
  for (uint16_t id = 1; id <= 5; ++id) {
    SwarmMembership& a = agents[id - 1];
    EXPECT_EQ(a.self_out(), id == 3);
    const auto changes = a.on_lockstep_view(all);
    ASSERT_EQ(changes.size(), 1u) << "agent " << id;
    EXPECT_TRUE(has(changes, Kind::kRejoined, 3)) << "agent " << id;
    EXPECT_TRUE(a.is_live(3));
    EXPECT_FALSE(a.self_dropped());
    EXPECT_FALSE(a.self_out());
    // Avoided (live) but not in the formation term while it catches up.
    EXPECT_TRUE(a.catching_up(3));
    EXPECT_FALSE(a.in_formation(3));
    EXPECT_TRUE(a.in_formation(id == 1 ? 2 : 1));
    EXPECT_EQ(a.catching_up_members(), std::vector<uint16_t>{3});
    EXPECT_EQ(a.live_members(), all);
    EXPECT_EQ(a.central(), 1) << "the rejoin changes no role";
    EXPECT_FALSE(a.on_slot_distance(3, 0.51));
    EXPECT_FALSE(a.on_slot_distance(3, std::nan("")));
    EXPECT_FALSE(a.on_slot_distance(2, 0.1)) << "not catching up";
    const auto back = a.on_slot_distance(3, 0.5);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->kind, Kind::kInFormation);
    EXPECT_EQ(back->id, 3);
    EXPECT_TRUE(a.in_formation(3));
    EXPECT_FALSE(a.on_slot_distance(3, 0.1)) << "reported once";
    EXPECT_TRUE(a.on_lockstep_view(all).empty());
  }
}

TEST(SwarmMembership, RestartedAgentIsOutUntilListedThenRejoinsItself) {
  // A new process for UAV 3: its first views do not list it (simworld has
  // not readmitted it); it takes the mission meanwhile.
  SwarmMembership a(3, MembershipParams{});
  EXPECT_TRUE(a.on_lockstep_view(std::vector<uint16_t>{1, 2, 4, 5}).empty());
  EXPECT_TRUE(a.self_out());
  EXPECT_FALSE(a.self_dropped()) << "never listed, so never dropped";
  a.set_mission(square(), 1);
  EXPECT_FALSE(a.is_live(3));
  EXPECT_FALSE(a.is_central());
  const auto lost = a.on_lockstep_view(std::vector<uint16_t>{2, 4, 5});
  EXPECT_TRUE(has(lost, Kind::kLost, 1));
  EXPECT_TRUE(has(lost, Kind::kCentralChanged, 2));
  const auto in = a.on_lockstep_view(std::vector<uint16_t>{2, 3, 4, 5});
  ASSERT_EQ(in.size(), 1u);
  EXPECT_TRUE(has(in, Kind::kRejoined, 3));
  EXPECT_FALSE(a.self_out());
  EXPECT_TRUE(a.is_live(3));
  EXPECT_TRUE(a.catching_up(3));
  EXPECT_FALSE(a.is_live(1));
  EXPECT_EQ(a.central(), 2);
  ASSERT_TRUE(a.on_slot_distance(3, 0.2));
  EXPECT_TRUE(a.in_formation(3));
}

TEST(SwarmMembership, LateJoinerIgnoresItsPredecessorsListing) {
  // Restarted before simworld noticed: the first views still list UAV 3
  // (the dead process); only a listing after a view without it is the
  // readmission of this process.
  SwarmMembership a(3, MembershipParams{});
  a.set_mission(square(), 1);
  a.begin_as_late_joiner();
  const std::vector<uint16_t> all{1, 2, 3, 4, 5};
  EXPECT_TRUE(a.on_lockstep_view(all).empty());
  EXPECT_TRUE(a.self_out());
  EXPECT_FALSE(a.is_live(3));
  EXPECT_TRUE(a.on_lockstep_view(std::vector<uint16_t>{1, 2, 4, 5}).empty())
      << "never listed as this process, so not dropped";
  EXPECT_FALSE(a.self_dropped());
  const auto in = a.on_lockstep_view(all);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_TRUE(has(in, Kind::kRejoined, 3));
  EXPECT_FALSE(a.self_out());
}

TEST(SwarmMembership, NormalStartIsNeverARejoin) {
  SwarmMembership a = make(4);
  EXPECT_TRUE(a.on_lockstep_view(std::vector<uint16_t>{1, 2, 3, 4, 5}).empty());
  EXPECT_FALSE(a.self_out());
  EXPECT_TRUE(a.catching_up_members().empty());
}

TEST(SwarmMembership, LosingTheCentralElectsTheSameSuccessorEverywhere) {
  for (uint16_t own = 2; own <= 5; ++own) {
    SwarmMembership a = make(own);
    a.on_lockstep_view(std::vector<uint16_t>{1, 2, 3, 4, 5});
    const auto changes = a.on_lockstep_view(std::vector<uint16_t>{2, 3, 4, 5});
    ASSERT_TRUE(has(changes, Kind::kLost, 1));
    ASSERT_TRUE(has(changes, Kind::kCentralChanged, 2));
    EXPECT_EQ(changes.back().previous, 1);
    EXPECT_EQ(a.central(), 2);
    EXPECT_EQ(a.is_central(), own == 2);
    // Two more at once (2 and 4): 3 is next by id among equal corners.
    const auto again = a.on_lockstep_view(std::vector<uint16_t>{3, 5});
    if (own == 2 || own == 4) {
      EXPECT_TRUE(a.self_dropped());
    } else {
      EXPECT_TRUE(has(again, Kind::kLost, 2));
      EXPECT_TRUE(has(again, Kind::kLost, 4));
    }
    EXPECT_EQ(a.central(), 3);
  }
}

TEST(SwarmMembership, CapabilityBeatsId) {
  SwarmMembership a(2, MembershipParams{});
  a.set_mission({{1, 10}, {2, 1}, {3, 1}, {4, 5}}, 1);
  a.on_lockstep_view(std::vector<uint16_t>{1, 2, 3, 4});
  a.on_lockstep_view(std::vector<uint16_t>{2, 3, 4});
  EXPECT_EQ(a.central(), 4);
}

TEST(SwarmMembership, NeverListedMemberIsLostAtTheFirstView) {
  SwarmMembership a = make(2);
  const auto changes = a.on_lockstep_view(std::vector<uint16_t>{1, 2, 4, 5});
  EXPECT_TRUE(has(changes, Kind::kLost, 3));
  EXPECT_FALSE(a.self_dropped());
}

TEST(SwarmMembership, RealTimeHeartbeatAgeLosesAfterTheConfiguredTime) {
  MembershipParams p;
  p.lost_after_s = 1.0;
  SwarmMembership a(1, p);
  a.set_mission(square(), 1);
  // Heartbeats every 0.25 s (exact in binary); UAV 4's last one is at 0.75 s.
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.25 * i;
    for (uint16_t id = 2; id <= 5; ++id) {
      if (id != 4 || i <= 3) a.on_heartbeat(id, t);
    }
    const auto changes = a.update_real_time(t);
    // Lost once its age exceeds 1 s: at t = 2.0 s, not at 1.75 s (age 1 s).
    EXPECT_EQ(a.is_live(4), i < 8) << t;
    EXPECT_EQ(has(changes, Kind::kLost, 4), i == 8) << t;
    if (i == 8) {
      EXPECT_EQ(changes[0].reason, LossReason::kHeartbeatTimeout);
    }
  }
  EXPECT_FALSE(a.is_live(4));
  for (uint16_t id : {2, 3, 5}) EXPECT_TRUE(a.is_live(id));
}

TEST(SwarmMembership, RealTimeLivelinessAndDeadlineLoseAtOnce) {
  SwarmMembership a = make(5);
  for (uint16_t id = 1; id <= 4; ++id) a.on_heartbeat(id, 0.0);
  a.on_liveliness(1, false, 0.1);
  a.on_deadline_missed(3, 0.1);
  const auto changes = a.update_real_time(0.1);
  EXPECT_TRUE(has(changes, Kind::kLost, 1));
  EXPECT_TRUE(has(changes, Kind::kLost, 3));
  EXPECT_TRUE(has(changes, Kind::kCentralChanged, 2));
  EXPECT_EQ(a.central(), 2);
  for (const auto& c : changes) {
    if (c.kind == Kind::kLost && c.id == 1) {
      EXPECT_EQ(c.reason, LossReason::kLivelinessLost);
    }
    if (c.kind == Kind::kLost && c.id == 3) {
      EXPECT_EQ(c.reason, LossReason::kDeadlineMissed);
    }
  }
}

TEST(SwarmMembership, LivelinessCanBeTurnedOff) {
  MembershipParams p;
  p.use_liveliness = false;
  p.use_deadline = false;
  SwarmMembership a(5, p);
  a.set_mission(square(), 1);
  a.on_heartbeat(1, 0.0);
  a.on_liveliness(1, false, 0.1);
  a.on_deadline_missed(1, 0.1);
  EXPECT_TRUE(a.update_real_time(0.1).empty());
  EXPECT_TRUE(a.is_live(1));
}

TEST(SwarmMembership, RealTimeRejoinKeepsTheNewCentral) {
  SwarmMembership a = make(3);
  a.on_heartbeat(1, 0.0);
  a.on_heartbeat(2, 0.0);
  a.on_liveliness(1, false, 0.5);
  a.update_real_time(0.5);
  ASSERT_EQ(a.central(), 2);
  // A stale heartbeat flag without liveliness back: still lost.
  a.on_heartbeat(1, 0.6);
  EXPECT_TRUE(a.update_real_time(0.6).empty());
  a.on_liveliness(1, true, 0.7);
  a.on_heartbeat(1, 0.8);
  const auto changes = a.update_real_time(0.8);
  EXPECT_TRUE(has(changes, Kind::kRejoined, 1));
  EXPECT_TRUE(a.is_live(1));
  EXPECT_EQ(a.central(), 2) << "the central role is not taken back";
}

TEST(MembershipParams, LoadsAndRejectsBadValues) {
  MembershipParams p;
  p.load(ConfigNode::from_string(
      "lost_after_s: 0.5\nuse_deadline: false\nbody_descent_speed_mps: 0.3\n", "m.yaml"));
  EXPECT_DOUBLE_EQ(p.lost_after_s, 0.5);
  EXPECT_DOUBLE_EQ(p.body_descent_speed_mps, 0.3);
  EXPECT_FALSE(p.use_deadline);
  EXPECT_TRUE(p.use_liveliness);
  EXPECT_THROW(p.load(ConfigNode::from_string("lost_after_s: 0\n", "m.yaml")), ConfigError);
  EXPECT_THROW(p.load(ConfigNode::from_string("lost_after: 1\n", "m.yaml")), ConfigError);
}

}  // namespace
}  // namespace swarm::agent

namespace swarm::agent {
namespace {

TEST(PredictLostBody, BrakesExponentiallyAndDescendsToTheGround) {
  MembershipParams p;
  p.body_brake_time_s = 1.0;
  p.body_descent_speed_mps = 0.4;
  const Eigen::Vector3d p0(1.0, 2.0, 2.0), v0(2.0, 0.0, 0.3);
  EXPECT_TRUE(predict_lost_body(p0, v0, 0.0, 0.0, p).isApprox(p0));
  EXPECT_TRUE(predict_lost_body(p0, v0, -1.0, 0.0, p).isApprox(p0)) << "no extrapolation back";
  // x: p0 + v0 T (1 - e^{-t/T}); z: linear descent; the vertical velocity
  // of the plan is not followed (the failsafe descends).
  const Eigen::Vector3d one = predict_lost_body(p0, v0, 1.0, 0.0, p);
  EXPECT_NEAR(one.x(), 1.0 + 2.0 * (1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(one.y(), 2.0, 1e-12);
  EXPECT_NEAR(one.z(), 1.6, 1e-12);
  // Long after: at rest on the ground, v0 T ahead.
  const Eigen::Vector3d late = predict_lost_body(p0, v0, 60.0, 0.1, p);
  EXPECT_NEAR(late.x(), 3.0, 1e-9);
  EXPECT_NEAR(late.z(), 0.1, 1e-12);
  // A body already below the given ground stays where it is.
  EXPECT_NEAR(predict_lost_body(Eigen::Vector3d(0, 0, -1), v0, 10.0, 0.0, p).z(), -1.0, 1e-12);
}

}  // namespace
}  // namespace swarm::agent

namespace swarm::agent {
namespace {

TEST(LandingSpotClearOf, MovesTheSlotAwayFromBodiesHorizontally) {
  const std::vector<Eigen::Vector3d> bodies{{0.0, 0.0, 0.0}};
  // Far enough: unchanged.
  EXPECT_TRUE(
      landing_spot_clear_of({2.0, 0.0, 2.0}, bodies, 1.0).isApprox(Eigen::Vector3d(2, 0, 2)));
  // Too close: pushed out along the line from the body, height kept.
  const Eigen::Vector3d out = landing_spot_clear_of({0.3, 0.4, 2.0}, bodies, 1.0);
  EXPECT_NEAR(out.x(), 0.6, 1e-12);
  EXPECT_NEAR(out.y(), 0.8, 1e-12);
  EXPECT_NEAR(out.z(), 2.0, 1e-12);
  // Straight above the body: a fixed direction, still clear.
  EXPECT_NEAR(landing_spot_clear_of({0.0, 0.0, 2.0}, bodies, 1.0).head<2>().norm(), 1.0, 1e-12);
  // Two bodies: clear of both when that is possible.
  const std::vector<Eigen::Vector3d> two{{0.0, 0.0, 0.0}, {1.5, 0.0, 0.0}};
  const Eigen::Vector3d both = landing_spot_clear_of({0.5, 0.2, 2.0}, two, 1.0);
  for (const auto& b : two) EXPECT_GE((both - b).head<2>().norm(), 1.0 - 1e-6) << both.transpose();
  // No bodies: unchanged.
  EXPECT_TRUE(
      landing_spot_clear_of({0.1, 0.1, 1.0}, {}, 1.0).isApprox(Eigen::Vector3d(0.1, 0.1, 1.0)));
}

}  // namespace
}  // namespace swarm::agent
