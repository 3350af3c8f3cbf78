// The trajectory check and the replan trigger (trajectory_check.hpp): what
// they detect, and that the trigger's box test leaves no triggering peer out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "swarm/planner/distance_field.hpp"
#include "swarm/planner/local_planner.hpp"
#include "test_splines.hpp"

namespace swarm::planner {
namespace {

using testing::straight_spline;

TEST(TrajectoryCheck, DetectsObstaclePeerAndLimitViolations) {
  const PlannerParams params;
  const auto line = straight_spline(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(2, 0, 0), 0.0);
  EXPECT_TRUE(check_trajectory(line, 0.0, nullptr, {}, params).ok());
  const AnalyticDistanceField wall({}, {{Eigen::Vector3d(3, -5, 0), Eigen::Vector3d(3.5, 5, 5)}});
  const CheckReport hit = check_trajectory(line, 0.0, &wall, {}, params);
  EXPECT_EQ(hit.failure, CheckFailure::kObstacle);
  EXPECT_NEAR(hit.first_failure_time_s, (3.0 - params.check.min_obstacle_distance_m) / 2.0, 0.05);
  EXPECT_LT(hit.min_obstacle_distance_m, 0.0);
  // A peer crossing the path: both reach (3, 0, 1) at t = 1.5 s.
  const std::vector<PeerTrajectory> peers{
      {2, straight_spline(Eigen::Vector3d(3, -3, 1), Eigen::Vector3d(0, 2, 0), 0.0), true}};
  const auto predictions = predict_peers(peers, 0.0, params.peers);
  const CheckReport close = check_trajectory(line, 0.0, nullptr, predictions, params);
  EXPECT_EQ(close.failure, CheckFailure::kPeer);
  EXPECT_LT(close.min_peer_distance_m, 0.1);  // samples every 0.04 s
  // Recovery rule: a peer flying alongside 0.68 m away (inside the 0.7 m
  // margin already at the start, above the 0.65 m floor) is accepted while
  // it gets no closer.
  const std::vector<PeerTrajectory> alongside{
      {3, straight_spline(Eigen::Vector3d(0, 0.68, 1), Eigen::Vector3d(2, 0, 0), 0.0), true}};
  const auto beside = predict_peers(alongside, 0.0, params.peers);
  const CheckReport parallel = check_trajectory(line, 0.0, nullptr, beside, params);
  EXPECT_TRUE(parallel.ok());
  EXPECT_NEAR(parallel.min_peer_distance_m, 0.68, 1e-9);
  // Below the 0.65 m floor the tolerance is gone: 0.5 m alongside is still
  // accepted, a peer 2 mm closer at the end is not (the 2 cm tolerance
  // above the floor must not compound over replans).
  const std::vector<PeerTrajectory> too_close{
      {5, straight_spline(Eigen::Vector3d(0, 0.5, 1), Eigen::Vector3d(2, 0, 0), 0.0), true}};
  EXPECT_TRUE(
      check_trajectory(line, 0.0, nullptr, predict_peers(too_close, 0.0, params.peers), params)
          .ok());
  const std::vector<PeerTrajectory> creeping{
      {6, straight_spline(Eigen::Vector3d(0, 0.5, 1), Eigen::Vector3d(2, -0.002 / 3.2, 0), 0.0),
       true}};
  EXPECT_EQ(check_trajectory(line, 0.0, nullptr, predict_peers(creeping, 0.0, params.peers), params)
                .failure,
            CheckFailure::kPeer);
  const std::vector<PeerTrajectory> converging{
      {4, straight_spline(Eigen::Vector3d(0, 0.68, 1), Eigen::Vector3d(2, -0.2, 0), 0.0), true}};
  const auto closer = predict_peers(converging, 0.0, params.peers);
  EXPECT_EQ(check_trajectory(line, 0.0, nullptr, closer, params).failure, CheckFailure::kPeer);
  const auto fast = straight_spline(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(5, 0, 0), 0.0);
  EXPECT_EQ(check_trajectory(fast, 0.0, nullptr, {}, params).failure, CheckFailure::kLimits);
  // Descending from 1 m at 0.5 m/s crosses check.min_altitude_m (0.5 m) at 1 s.
  const auto sinking = straight_spline(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, -0.5), 0.0);
  const CheckReport low = check_trajectory(sinking, 0.0, nullptr, {}, params);
  EXPECT_EQ(low.failure, CheckFailure::kAltitude);
  EXPECT_NEAR(low.first_failure_time_s, (1.0 - params.check.min_altitude_m) / 0.5, 0.05);
}

TEST(ReplanTrigger, FiresForObstaclesAndPeersOnly) {
  const PlannerParams params;
  const auto line = straight_spline(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(2, 0, 0), 0.0);
  const AnalyticDistanceField far({{Eigen::Vector2d(3, 3), 0.5, 0, 5}}, {});
  const AnalyticDistanceField near({{Eigen::Vector2d(3, 0.9), 0.5, 0, 5}}, {});  // 0.4 m away
  EXPECT_EQ(check_replan_trigger(line, 0.0, &far, {}, params), ReplanTrigger::kNone);
  EXPECT_EQ(check_replan_trigger(line, 0.0, &near, {}, params), ReplanTrigger::kObstacle);
  // Already past the obstacle: no trigger.
  EXPECT_EQ(check_replan_trigger(line, 2.5, &near, {}, params), ReplanTrigger::kNone);
  const std::vector<PeerTrajectory> crossing{
      {3, straight_spline(Eigen::Vector3d(4, -3, 1), Eigen::Vector3d(0, 2, 0), 0.0), true}};
  EXPECT_EQ(check_replan_trigger(line, 0.0, nullptr, crossing, params), ReplanTrigger::kPeer);
}

// A plan accepted 0.6 m from a trunk (inside the 0.7 m trigger distance)
// triggers, beyond the near horizon, only when the field says it came
// closer than it was accepted with, by more than clearance_drop_m, or closer
// than the check allows.
TEST(ReplanTrigger, PlanAcceptedCloseTriggersOnlyWhenItsClearanceDrops) {
  PlannerParams params;
  params.collision.clearance_m = 1.0;
  params.trigger.obstacle_distance_m = 0.7;
  params.trigger.clearance_drop_m = 0.1;
  params.trigger.near_clearance_drop_m = 0.02;
  ASSERT_DOUBLE_EQ(params.check.min_obstacle_distance_m, 0.4);
  const auto line = straight_spline(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(2, 0, 0), 0.0);
  // Trunks of radius 0.5 m beside the path at x = 4 m (reached at t = 2 s,
  // beyond the near horizon); the line passes 1.1, 1.05, 0.95 m from their
  // axes: 0.6, 0.55, 0.45 m clearance.
  const AnalyticDistanceField accepted_with({{Eigen::Vector2d(4, 1.1), 0.5, 0, 5}}, {});
  const AnalyticDistanceField slightly_closer({{Eigen::Vector2d(4, 1.05), 0.5, 0, 5}}, {});
  const AnalyticDistanceField much_closer({{Eigen::Vector2d(4, 0.95), 0.5, 0, 5}}, {});
  const CheckReport accepted = check_trajectory(line, 0.0, &accepted_with, {}, params);
  ASSERT_TRUE(accepted.ok());
  ASSERT_NEAR(accepted.min_obstacle_distance_m, 0.6, 0.01);  // sampled every 0.08 m
  const double clearance = accepted.min_obstacle_distance_m;
  EXPECT_NEAR(obstacle_trigger_distance(clearance, params), 0.5, 0.01);
  // Unknown clearance (a fallback plan): the full trigger distance.
  EXPECT_EQ(check_replan_trigger(line, 0.0, &accepted_with, {}, params), ReplanTrigger::kObstacle);
  EXPECT_EQ(check_replan_trigger(line, 0.0, &accepted_with, {}, params, clearance),
            ReplanTrigger::kNone);
  EXPECT_EQ(check_replan_trigger(line, 0.0, &slightly_closer, {}, params, clearance),
            ReplanTrigger::kNone);
  EXPECT_EQ(check_replan_trigger(line, 0.0, &much_closer, {}, params, clearance),
            ReplanTrigger::kObstacle);
  // The threshold never leaves [check.min_obstacle_distance_m, obstacle_distance_m].
  EXPECT_DOUBLE_EQ(obstacle_trigger_distance(0.3, params), 0.4);
  EXPECT_DOUBLE_EQ(obstacle_trigger_distance(5.0, params), 0.7);
  EXPECT_DOUBLE_EQ(obstacle_trigger_distance(std::numeric_limits<double>::infinity(), params), 0.7);
  // Within near_horizon_s (1.2 s, here 2.4 m) of now the smaller drop
  // holds: the pass it was accepted with does not trigger there, 5 cm less
  // does (which beyond the near horizon does not).
  ASSERT_DOUBLE_EQ(params.trigger.near_horizon_s, 1.2);
  EXPECT_NEAR(obstacle_trigger_distance(clearance, params, /*near=*/true), 0.58, 0.01);
  EXPECT_EQ(check_replan_trigger(line, 1.0, &accepted_with, {}, params, clearance),
            ReplanTrigger::kNone);
  EXPECT_EQ(check_replan_trigger(line, 1.0, &slightly_closer, {}, params, clearance),
            ReplanTrigger::kObstacle);
  const AnalyticDistanceField ahead({{Eigen::Vector2d(1.0, 1.05), 0.5, 0, 5}}, {});
  EXPECT_EQ(check_replan_trigger(line, 0.0, &ahead, {}, params, clearance),
            ReplanTrigger::kObstacle);
  // A fallback (clearance unknown): the full trigger distance near and far.
  EXPECT_EQ(check_replan_trigger(line, 1.0, &accepted_with, {}, params), ReplanTrigger::kObstacle);
  // A plan accepted at 0.45 m (a recovery): below 0.4 m it triggers.
  const AnalyticDistanceField below_check({{Eigen::Vector2d(4, 0.85), 0.5, 0, 5}}, {});
  EXPECT_EQ(check_replan_trigger(line, 0.0, &much_closer, {}, params, 0.45), ReplanTrigger::kNone);
  EXPECT_EQ(check_replan_trigger(line, 0.0, &below_check, {}, params, 0.45),
            ReplanTrigger::kObstacle);
}

// The trigger's rule sampled over every peer, without the box test that
// check_replan_trigger uses to leave far peers out: the reference.
ReplanTrigger reference_trigger(const bspline::UniformBSpline& current, double now_s,
                                std::span<const PeerTrajectory> peers,
                                const PlannerParams& params) {
  const std::vector<PeerPrediction> predictions = predict_peers(peers, now_s, params.peers);
  const double start = std::max(now_s, current.start_time());
  const double step = current.knot_interval() / params.check.samples_per_segment;
  const int count = static_cast<int>(std::ceil((current.end_time() - start) / step));
  for (int k = 0; k <= count; ++k) {
    const double t = std::min(start + k * step, current.end_time());
    for (const PeerPrediction& peer : predictions) {
      if ((current.evaluate(t) - peer.position(t)).norm() < params.trigger.peer_distance_m)
        return ReplanTrigger::kPeer;
    }
  }
  return ReplanTrigger::kNone;
}

Eigen::Matrix3Xd random_points(std::mt19937& rng, int n, const Eigen::Vector3d& centre,
                               double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) p.col(i) = centre + Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng));
  return p;
}

TEST(ReplanTrigger, LeavingFarPeersOutChangesNoTrigger) {
  const PlannerParams params;
  int peer_triggers = 0;
  for (unsigned seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> where(-6.0, 6.0);
    const bspline::UniformBSpline current(3, 0.0, 0.3, random_points(rng, 10, {0, 0, 2}, 2.0));
    std::vector<PeerTrajectory> peers;
    for (uint16_t id = 2; id <= 9; ++id) {
      const Eigen::Vector3d centre(where(rng), where(rng), 2.0);
      // Some peers' plans are old (held at their position now), some fresh.
      const double start = id % 3 == 0 ? -5.0 : 0.0;
      peers.push_back(
          {id, bspline::UniformBSpline(3, start, 0.3, random_points(rng, 8, centre, 1.5)), true});
    }
    const double now = 0.1 * (seed % 7);
    const ReplanTrigger expected = reference_trigger(current, now, peers, params);
    peer_triggers += expected == ReplanTrigger::kPeer ? 1 : 0;
    EXPECT_EQ(check_replan_trigger(current, now, nullptr, peers, params), expected)
        << "seed " << seed;
  }
  // The scenes mix both outcomes, so the comparison means something.
  EXPECT_GT(peer_triggers, 30);
  EXPECT_LT(peer_triggers, 270);
}

TEST(ReplanTrigger, APeerJustInsideTheTriggerDistanceIsNotLeftOut) {
  // Parallel straight plans: their boxes are as tight as they can be, so the
  // box distance is the true distance and a peer at 0.99 of the trigger
  // distance must still trigger while one at 1.01 must not.
  const PlannerParams params;
  const double d = params.trigger.peer_distance_m;
  const auto own = straight_spline(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(2, 0, 0), 0.0);
  for (const double factor : {0.6, 0.8, 0.99, 1.01, 1.2}) {
    const std::vector<PeerTrajectory> beside{
        {2, straight_spline(Eigen::Vector3d(0, factor * d, 2), Eigen::Vector3d(2, 0, 0), 0.0),
         true}};
    const ReplanTrigger expected = factor < 1.0 ? ReplanTrigger::kPeer : ReplanTrigger::kNone;
    EXPECT_EQ(reference_trigger(own, 0.0, beside, params), expected) << factor;
    EXPECT_EQ(check_replan_trigger(own, 0.0, nullptr, beside, params), expected) << factor;
  }
}

}  // namespace
}  // namespace swarm::planner
