// The tick's stateless rules (tick_rules.hpp) and the state estimators
// (state_estimator.hpp).
#include <gtest/gtest.h>

#include <algorithm>

#include "core_harness.hpp"
#include "swarm/runtime/agent_params.hpp"
#include "swarm/runtime/state_estimator.hpp"
#include "swarm/runtime/tick_rules.hpp"

namespace swarm::agent::test {
namespace {

TEST(TickRules, DepthIsMappedFromExecutingOn) {
  for (MissionState s : {MissionState::kBoot, MissionState::kReady, MissionState::kMissionReceived,
                         MissionState::kTakeoff, MissionState::kLanded})
    EXPECT_FALSE(maps_depth_in(s)) << to_string(s);
  for (MissionState s : {MissionState::kExecuting, MissionState::kReturnHome,
                         MissionState::kLanding, MissionState::kFailsafe, MissionState::kAborted})
    EXPECT_TRUE(maps_depth_in(s)) << to_string(s);
}

TEST(TickRules, PlanCoverageCountsSamplesInUnobservedSpace) {
  perception::LocalMap map(perception::LocalMapParams{});  // 10 x 10 x 4 m around the origin
  // Observed: the voxels (0.1 m) from x = 0 to 2 m on the line y = z = 0.05 m,
  // one free by the own camera's class, one occupied as a peer's would be.
  for (int k = 0; k < 20; ++k) {
    map.set_voxel_class({0.1 * k + 0.05, 0.05, 0.05},
                        k == 7 ? perception::VoxelClass::kOccupied : perception::VoxelClass::kFree);
  }
  // 1 m/s along +x from x = 0.05 m for 4.5 s: samples every 0.1 s at voxel
  // centres 0.05, 0.15, ..., 4.55 m, the first 20 observed.
  const bspline::UniformBSpline plan = line(10.0, {0.05, 0.05, 0.05}, {1.0, 0.0, 0.0});
  ASSERT_NEAR(plan.end_time() - plan.start_time(), 4.5, 1e-12);
  PlanCoverage c = plan_coverage(map, plan, 10.0, 0.1);
  EXPECT_EQ(c.samples, 46);
  EXPECT_EQ(c.unobserved, 26);
  // Only the part ahead of `from_s` counts.
  c = plan_coverage(map, plan, 12.0, 0.1);
  EXPECT_EQ(c.samples, 26);
  EXPECT_EQ(c.unobserved, 26);
  // Beyond the window (x >= 5 m) counts as unobserved: 2 m/s reaches 9.05 m.
  c = plan_coverage(map, line(0.0, {0.05, 0.05, 0.05}, {2.0, 0.0, 0.0}), 0.0, 0.1);
  EXPECT_EQ(c.samples, 46);
  EXPECT_EQ(c.unobserved, 46 - 10);  // samples at 0.05 .. 1.85 m observed
  EXPECT_EQ(plan_coverage(map, bspline::UniformBSpline(), 0.0, 0.1).samples, 0);
}

TEST(TickRules, PeersAreMaskedWhereTheirPlanIsAtTheFrameStamp) {
  // The camera at the origin looks along +x; the frame sees a wall 3 m ahead.
  const perception::DepthImage clean = frame_at(2.0, {0, 0, 0});
  // A peer that is 3 m ahead at the frame's stamp (t = 2 s), elsewhere before.
  planner::PeerTrajectory peer{2, line(0.0, {3, -4, 0}, {0, 2, 0}), true, true};
  ASSERT_LT((peer.spline.evaluate(2.0, 0) - Eigen::Vector3d(3, 0, 0)).norm(), 1e-9);
  perception::DepthImage img = clean;
  const std::vector<planner::PeerTrajectory> peers{peer};
  const int masked = mask_peers(img, peers, 0.6);
  EXPECT_GT(masked, 0);
  EXPECT_EQ(std::count(img.depth_mm.begin(), img.depth_mm.end(), 0), masked);
  // At an earlier stamp the same peer is 4 m aside: nothing to mask.
  perception::DepthImage early = frame_at(0.0, {0, 0, 0});
  EXPECT_EQ(mask_peers(early, peers, 0.6), 0);
  EXPECT_EQ(early.depth_mm, clean.depth_mm);
}

TEST(TickRules, CentralCapabilityIsClosenessToTheFormationCentre) {
  MissionPlan plan;
  plan.slots = {{3, {2, 2, 0}}, {1, {0, 0, 0}}, {2, {-2, 2, 0}}, {4, {0, 1.5, 0}}};
  const std::vector<Member> members = mission_members(plan);
  ASSERT_EQ(members.size(), 4u);
  EXPECT_EQ(members[0].id, 3);
  EXPECT_EQ(members[1].capability, 0) << "the centre itself";
  EXPECT_EQ(members[3].capability, -1500) << "mm from the centre, negated";
  EXPECT_EQ(members[0].capability, members[2].capability) << "equal distances tie exactly";
  EXPECT_GT(members[3].capability, members[0].capability);
}

TEST(TickRules, PlanAtOrBelowTheAnnouncedSeq) {
  PlanHistory h;
  h.emplace(3, line(0.0, {3, 0, 0}, {0, 0, 0}));
  h.emplace(5, line(0.0, {5, 0, 0}, {0, 0, 0}));
  EXPECT_EQ(plan_at_or_below(h, 2), nullptr);
  ASSERT_NE(plan_at_or_below(h, 4), nullptr);
  EXPECT_NEAR(plan_at_or_below(h, 4)->evaluate(0.0, 0).x(), 3.0, 1e-12);
  EXPECT_NEAR(plan_at_or_below(h, 5)->evaluate(0.0, 0).x(), 5.0, 1e-12);
  EXPECT_NEAR(plan_at_or_below(h, 99)->evaluate(0.0, 0).x(), 5.0, 1e-12);
}

TEST(OdometryGrid, OnTheGridDespiteSummedTickTimes) {
  OdometryGrid grid(0.05);
  std::vector<int> due;
  double t = 0.0;
  for (int k = 0; k <= 100; ++k) {
    if (grid.due(t)) due.push_back(k);
    t += 0.01;  // sums of dt carry rounding, a little below or above k * 0.01
  }
  std::vector<int> every_fifth;
  for (int k = 0; k <= 100; k += 5) every_fifth.push_back(k);
  EXPECT_EQ(due, every_fifth);
}

TEST(OdometryGrid, AGapSkipsToTheNextGridPoint) {
  OdometryGrid grid(0.05);
  EXPECT_TRUE(grid.due(0.0));
  EXPECT_FALSE(grid.due(0.03));
  EXPECT_TRUE(grid.due(0.17)) << "late: published at once";
  EXPECT_FALSE(grid.due(0.19)) << "then on the grid again (0.20), not 0.17 + period";
  EXPECT_TRUE(grid.due(0.20));
}

TEST(OdometryGrid, ZeroPeriodIsEveryTick) {
  OdometryGrid grid(0.0);
  for (double t : {0.0, 0.001, 0.002}) EXPECT_TRUE(grid.due(t));
}

OwnState moving_state(int k) {
  OwnState s;
  s.tick = static_cast<uint64_t>(k);
  s.position = {0.1 * k, -0.05 * k, 1.0 + 0.01 * k};
  s.velocity = {1.0, -0.5, 0.1};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.02 * k, Eigen::Vector3d::UnitZ()));
  s.orientation_wxyz = {q.w(), q.x(), q.y(), q.z()};
  s.angular_velocity = {0.0, 0.0, 2.0};
  s.specific_force = {0.1 * k, 0.0, 9.81};
  return s;
}

TEST(StateEstimator, FactoryFollowsTheParameter) {
  const NavigationEkfParams ekf;
  EXPECT_NE(dynamic_cast<DirectEstimator*>(make_state_estimator(Estimation::kDirect, ekf).get()),
            nullptr);
  EXPECT_NE(dynamic_cast<EkfEstimator*>(make_state_estimator(Estimation::kEkf, ekf).get()),
            nullptr);
}

TEST(StateEstimator, DirectPassesTheStateThrough) {
  DirectEstimator direct;
  const OwnState s = moving_state(7);
  const ControllerState c = direct.estimate(s, 0.01);
  EXPECT_EQ(c.position, s.position);
  EXPECT_EQ(c.velocity, s.velocity);
  EXPECT_EQ(c.orientation.coeffs(), Eigen::Quaterniond(s.orientation_wxyz[0], s.orientation_wxyz[1],
                                                       s.orientation_wxyz[2], s.orientation_wxyz[3])
                                        .coeffs());
  EXPECT_EQ(c.angular_velocity_body, s.angular_velocity);
}

TEST(StateEstimator, EkfPredictsWithThePreviousImuThenUpdatesBitForBit) {
  const NavigationEkfParams params;
  EkfEstimator estimator(params);
  NavigationEkf reference(params);
  constexpr double kStep = 0.01;
  for (int k = 0; k < 20; ++k) {
    const OwnState s = moving_state(k);
    const Eigen::Quaterniond q(s.orientation_wxyz[0], s.orientation_wxyz[1], s.orientation_wxyz[2],
                               s.orientation_wxyz[3]);
    if (k == 0) {
      reference.initialize(s.position, s.velocity, q);
    } else {
      const OwnState prev = moving_state(k - 1);
      reference.predict(prev.specific_force, prev.angular_velocity, kStep);
      reference.update_position(s.position);
      reference.update_velocity(s.velocity);
      reference.update_attitude(q);
    }
    const ControllerState c = estimator.estimate(s, kStep);
    EXPECT_EQ(c.position, reference.position()) << "tick " << k;
    EXPECT_EQ(c.velocity, reference.velocity()) << "tick " << k;
    EXPECT_EQ(c.orientation.coeffs(), reference.orientation().coeffs()) << "tick " << k;
    EXPECT_EQ(c.angular_velocity_body, s.angular_velocity);
  }
  EXPECT_NE(estimator.estimate(moving_state(20), kStep).position, moving_state(20).position)
      << "a filter, not a pass-through";
}

TEST(StateEstimator, ResetStartsTheFilterAfresh) {
  EkfEstimator estimator{NavigationEkfParams{}};
  for (int k = 0; k < 5; ++k) estimator.estimate(moving_state(k), 0.01);
  estimator.reset();
  EXPECT_FALSE(estimator.filter().initialized());
  const OwnState s = moving_state(40);
  EXPECT_EQ(estimator.estimate(s, 0.01).position, s.position) << "initialized on this state";
}

TEST(AgentParams, EstimationIsReadFromTheAgentSection) {
  AgentParams p;
  p.load(ConfigNode::from_string("estimation: ekf\nodometry_period_s: 0.1\n", "test"));
  EXPECT_EQ(p.estimation, Estimation::kEkf);
  EXPECT_EQ(p.odometry_period_s, 0.1);
  AgentParams q;
  EXPECT_THROW(q.load(ConfigNode::from_string("estimation: kalman\n", "test")), ConfigError);
  EXPECT_THROW(q.load(ConfigNode::from_string("estimaton: ekf\n", "test")), ConfigError);
}

// Landing obstacles: every UAV known to be on the ground, not only the lost
// bodies this agent saw fall (a standby agent on its spawn point; for a
// restarted agent, a body that came down before it ran).
bool has_spot(const std::vector<Eigen::Vector3d>& spots, const Eigen::Vector3d& p) {
  return std::any_of(spots.begin(), spots.end(),
                     [&](const Eigen::Vector3d& s) { return (s - p).norm() < 1e-12; });
}

TEST(LandingObstacles, StandbyAndDownedUavsButNotLiveMembers) {
  const std::vector<uint16_t> live = {1, 2, 6};
  const std::map<uint16_t, GroundSighting> seen = {
      {1, {{0, 0, 0.1}, false}},   // self: never its own obstacle
      {2, {{4, 0, 0.1}, false}},   // a live member's spawn point: it flies
      {6, {{0, 4, 0.1}, true}},    // a live member that landed: avoided by its plan
      {5, {{-4, 0, 0.1}, false}},  // standby on its spawn point
      {3, {{2, 2, 0.1}, true}}};   // lost, came down where reported
  const std::vector<Eigen::Vector3d> spots = landing_obstacles(1, live, {}, seen);
  ASSERT_EQ(spots.size(), 2u);
  EXPECT_TRUE(has_spot(spots, {-4, 0, 0.1}));
  EXPECT_TRUE(has_spot(spots, {2, 2, 0.1}));
}

TEST(LandingObstacles, APredictedRestReplacesTheSpawnPointNotATouchDown) {
  const std::map<uint16_t, Eigen::Vector3d> rest = {{3, {5, 5, 0}}, {4, {7, 7, 0}}};
  const std::map<uint16_t, GroundSighting> seen = {
      {3, {{1, 1, 0.1}, false}},      // spawned there, then flew: left it
      {4, {{7.2, 7.1, 0.1}, true}}};  // landed: both spots count
  const std::vector<Eigen::Vector3d> spots =
      landing_obstacles(1, std::vector<uint16_t>{1}, rest, seen);
  ASSERT_EQ(spots.size(), 3u);
  EXPECT_TRUE(has_spot(spots, {5, 5, 0}));
  EXPECT_TRUE(has_spot(spots, {7, 7, 0}));
  EXPECT_TRUE(has_spot(spots, {7.2, 7.1, 0.1}));
  EXPECT_FALSE(has_spot(spots, {1, 1, 0.1}));
}

TEST(LandingObstacles, ARejoinedMemberStillAvoidedUntilItsBodyIsReleased) {
  // Live again, its body still in the lost bodies until its climb is
  // announced: the predicted rest counts, its old touch-down does not.
  const std::map<uint16_t, Eigen::Vector3d> rest = {{3, {5, 5, 0}}};
  const std::map<uint16_t, GroundSighting> seen = {{3, {{5.1, 5, 0.1}, true}}};
  const std::vector<Eigen::Vector3d> spots =
      landing_obstacles(1, std::vector<uint16_t>{1, 3}, rest, seen);
  ASSERT_EQ(spots.size(), 1u);
  EXPECT_TRUE(has_spot(spots, {5, 5, 0}));
}

// The reproductions: a home slot 0.5998 m (fleet.yaml, standby UAV 7) and
// 0.5995 m (soak mission 18, a body down before the restarted agent ran)
// from a UAV on the ground, closer than two radii (0.6 m). The landing
// target keeps the clearance the lost bodies get.
TEST(LandingObstacles, TheLandingTargetKeepsTheClearanceFromUavsOnTheGround) {
  const double clearance = MembershipParams{}.body_landing_clearance_m;
  const Eigen::Vector3d home_slot(3.0, -1.0, 2.0);
  for (const bool touched_down : {false, true}) {
    const double gap = touched_down ? 0.5995 : 0.5998;
    const Eigen::Vector3d ground(home_slot.x() + gap, home_slot.y(), 0.1);
    const std::map<uint16_t, GroundSighting> seen = {{7, {ground, touched_down}}};
    const std::vector<Eigen::Vector3d> spots =
        landing_obstacles(2, std::vector<uint16_t>{1, 2, 3, 4}, {}, seen);
    const Eigen::Vector3d target = landing_spot_clear_of(home_slot, spots, clearance);
    EXPECT_GE((target - ground).head<2>().norm(), clearance - 1e-9) << touched_down;
    EXPECT_NEAR((target - home_slot).head<2>().norm(), clearance - gap,
                1e-9);  // as little as it takes
    EXPECT_DOUBLE_EQ(target.z(), home_slot.z());
  }
}

}  // namespace
}  // namespace swarm::agent::test
