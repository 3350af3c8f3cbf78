// LocalPlanner behaviour: parameters, stale-peer rule, result check, trigger,
// brake fallback, continuity, monotone optimization, formation membership.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "scenario_harness.hpp"
#include "swarm/bspline/fitting.hpp"
#include "swarm/planner/brake_fallback.hpp"
#include "swarm/planner/executed_reference.hpp"
#include "swarm/planner/guide_path.hpp"
#include "swarm/planner/local_planner.hpp"
#include "test_splines.hpp"

namespace swarm::planner {
namespace {

const std::string kConfig = std::string(SWARM_PLANNER_CONFIG_DIR) + "/local_planner.yaml";

using testing::straight_spline;

TEST(PlannerParams, DefaultFileMatchesCompiledDefaults) {
  const PlannerParams file = load_planner_params(kConfig);
  const PlannerParams compiled;
  EXPECT_EQ(file.spline.segment_count, compiled.spline.segment_count);
  EXPECT_EQ(file.spline.knot_interval_s, compiled.spline.knot_interval_s);
  EXPECT_EQ(file.collision.weight, compiled.collision.weight);
  EXPECT_EQ(file.collision.clearance_m, compiled.collision.clearance_m);
  EXPECT_EQ(file.avoidance.distance_m, compiled.avoidance.distance_m);
  EXPECT_EQ(file.formation.weight, compiled.formation.weight);
  EXPECT_EQ(file.limits.max_jerk_mps3, compiled.limits.max_jerk_mps3);
  EXPECT_EQ(file.check.min_obstacle_distance_m, compiled.check.min_obstacle_distance_m);
  EXPECT_EQ(file.peers.drop_age_s, compiled.peers.drop_age_s);
  EXPECT_EQ(file.guide.margin_m, compiled.guide.margin_m);
  EXPECT_EQ(file.optimizer.stall_speed_mps, compiled.optimizer.stall_speed_mps);
  EXPECT_EQ(file.visibility.weight, compiled.visibility.weight);
  EXPECT_EQ(file.visibility.half_fov_rad, compiled.visibility.half_fov_rad);
  EXPECT_EQ(file.visibility.yaw_rate_radps, compiled.visibility.yaw_rate_radps);
  EXPECT_EQ(file.visibility.free_speed_mps, compiled.visibility.free_speed_mps);
  EXPECT_EQ(file.guide.min_progress_m, compiled.guide.min_progress_m);
  EXPECT_EQ(file.tracking.weight, compiled.tracking.weight);
  EXPECT_EQ(file.tracking.clear_ramp_m, compiled.tracking.clear_ramp_m);
  EXPECT_EQ(file.tracking.engage_gap_m, compiled.tracking.engage_gap_m);
  EXPECT_EQ(file.tracking.release_gap_m, compiled.tracking.release_gap_m);
  EXPECT_EQ(file.altitude.hold_weight, compiled.altitude.hold_weight);
  EXPECT_EQ(file.optimizer.compare_guesses, compiled.optimizer.compare_guesses);
  EXPECT_EQ(file.trigger.obstacle_distance_m, compiled.trigger.obstacle_distance_m);
  EXPECT_EQ(file.recovery.after_failures, compiled.recovery.after_failures);
  EXPECT_EQ(file.recovery.margin_m, compiled.recovery.margin_m);
  EXPECT_EQ(file.recovery.clearance_m, compiled.recovery.clearance_m);
  EXPECT_EQ(file.recovery.max_expansions, compiled.recovery.max_expansions);
  EXPECT_EQ(file.recovery.min_progress_m, compiled.recovery.min_progress_m);
  EXPECT_EQ(file.recovery.keep_hop, compiled.recovery.keep_hop);
  EXPECT_DOUBLE_EQ(file.horizon_s(), 3.2);
}

// A cross-field rule broken in a file: the error names the file (found by
// the planner fuzz target; tests/fuzz/corpus/planner/regress-*).
TEST(PlannerParams, AFileBreakingACrossFieldRuleIsNamed) {
  const std::string path = ::testing::TempDir() + "planner_cross_field.yaml";
  {
    std::ofstream out(path);
    out << "peers: {stale_age_s: 2.0, drop_age_s: 1.0}\n";
  }
  try {
    (void)load_planner_params(path);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("drop_age_s"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(PlannerParams, RejectsUnknownKeysBadValuesAndInconsistency) {
  PlannerParams p;
  EXPECT_THROW(p.load(ConfigNode::from_string("collision: {wieght: 3}", "t")), ConfigError);
  EXPECT_THROW(p.load(ConfigNode::from_string("spline: {degree: 2}", "t")), ConfigError);
  EXPECT_THROW(p.load(ConfigNode::from_string("avoidance: {distance_m: -1}", "t")), ConfigError);
  PlannerParams q;
  q.load(ConfigNode::from_string("collision: {clearance_m: 0.3}", "t"));
  EXPECT_THROW(q.validate(), ConfigError);  // check distance 0.4 > tau
  PlannerParams r;
  r.load(ConfigNode::from_string("peers: {stale_age_s: 2.0, drop_age_s: 1.0}", "t"));
  EXPECT_THROW(r.validate(), ConfigError);
  PlannerParams s;  // 61 + 3 > 64 control points (swarm/trajectory bound)
  EXPECT_THROW(s.load(ConfigNode::from_string("spline: {segment_count: 61}", "t")), ConfigError);
}

TEST(PeerRule, FreshHeldDropped) {
  PeerParams params;  // stale 0.5 s, drop 3 s
  PeerTrajectory peer{7, straight_spline(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), 10.0),
                      true};
  EXPECT_EQ(classify_peer(peer, 10.3, params), PeerUse::kFresh);
  EXPECT_EQ(classify_peer(peer, 11.0, params), PeerUse::kHeld);
  EXPECT_EQ(classify_peer(peer, 13.5, params), PeerUse::kDropped);
  peer.live = false;
  EXPECT_EQ(classify_peer(peer, 10.1, params), PeerUse::kHeld);
  // Held peers stay where their spline puts them now.
  const std::vector<PeerTrajectory> peers{peer};
  const auto predictions = predict_peers(peers, 11.0, params);
  ASSERT_EQ(predictions.size(), 1u);
  EXPECT_LT((predictions[0].position(12.0) - Eigen::Vector3d(1, 0, 1)).norm(), 1e-9);
  peer.live = true;
  const std::vector<PeerTrajectory> fresh_peers{peer};
  const auto fresh = predict_peers(fresh_peers, 10.2, params);
  EXPECT_LT((fresh[0].position(12.0) - Eigen::Vector3d(2, 0, 1)).norm(), 1e-9);
}

TEST(BrakeFallback, StaysOnCurrentPathAndEndsAtRest) {
  const PlannerParams params;
  const auto line = straight_spline(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(2, 0, 0), 0.0);
  const double now = 0.35;
  std::vector<Eigen::Vector3d> state{line.evaluate(now, 0), line.evaluate(now, 1),
                                     line.evaluate(now, 2)};
  const Eigen::Matrix3Xd fixed = bspline::control_points_from_state(3, 0.4, state);
  const auto brake = brake_trajectory(&line, now, state[0], state[1], fixed, params);
  // Continuity with the current trajectory.
  for (int r = 0; r < 3; ++r) {
    EXPECT_LT((brake.evaluate(now, r) - state[r]).norm(), 1e-9) << "order " << r;
  }
  // On the line, stopping at v^2 / (2 a) ahead, at rest at the end.
  const double stop = 4.0 / (2.0 * params.fallback.brake_deceleration_mps2);
  for (double t = now; t <= brake.end_time(); t += 0.05) {
    EXPECT_LT(std::abs(brake.evaluate(t).y()), 1e-9);
    EXPECT_LT(brake.evaluate(t).x(), state[0].x() + stop + 0.05);
  }
  EXPECT_NEAR(brake.evaluate(brake.end_time()).x(), state[0].x() + stop, 1e-6);
  EXPECT_LT(brake.evaluate(brake.end_time(), 1).norm(), 1e-9);
}

class PlannerTest : public ::testing::Test {
 protected:
  PlannerParams params_ = load_planner_params(kConfig);
  testing::LineReference reference_{Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(30, 0, 1.5), 2.0,
                                    1.0};
  AnalyticDistanceField field_{{{Eigen::Vector2d(6, 0.1), 0.6, 0, 6}}, {}};
};

TEST_F(PlannerTest, OptimizerDecreasesCostMonotonically) {
  LocalPlanner planner(params_, FormationSpec{});
  PlannerInputs in;
  in.now_s = 2.0;
  in.state.position = reference_.sample(2.0).position + Eigen::Vector3d(0, 0.3, 0);
  in.state.velocity = reference_.sample(2.0).velocity;
  in.reference = &reference_;
  in.field = &field_;
  const PlanResult first = planner.replan(in);
  ASSERT_EQ(first.status, PlanStatus::kOptimized);
  // Re-run the optimizer from the cold guess (a straight line through the
  // cylinder) and record every accepted cost.
  PlanningCost& cost = planner.cost();
  LbfgsSolver solver(LbfgsParams{});
  bspline::SplineLayout layout{3, 2.0, 0.4, 11};
  const auto guess = bspline::fit_spline(
      layout, [&](double t) { return reference_.sample(t).position; }, 5,
      cost.problem().fixed_points);
  ASSERT_TRUE(guess.has_value());
  Eigen::VectorXd x = cost.variables(guess->control_points());
  std::vector<double> history;
  const LbfgsResult r = solver.minimize(cost, x, [&](int, double c) {
    history.push_back(c);
    return true;
  });
  ASSERT_GE(history.size(), 5u);
  double previous = r.initial_cost;
  for (double c : history) {
    EXPECT_LT(c, previous);
    previous = c;
  }
  EXPECT_LT(r.cost, 0.2 * r.initial_cost);  // the collision dominated the initial cost
}

TEST_F(PlannerTest, ReplanContinuesCurrentTrajectoryC2) {
  LocalPlanner planner(params_, FormationSpec{});
  PlannerInputs in;
  in.now_s = 0.0;
  in.state.position = reference_.sample(0.0).position;
  in.reference = &reference_;
  in.field = &field_;
  PlanResult r = planner.replan(in);
  ASSERT_EQ(r.status, PlanStatus::kOptimized);
  EXPECT_FALSE(r.warm_started);
  for (int k = 1; k <= 30; ++k) {
    const bspline::UniformBSpline current = r.trajectory;
    in.now_s = 0.1 * k;
    in.current = &current;
    r = planner.replan(in);
    ASSERT_EQ(r.status, PlanStatus::kOptimized) << "tick " << k;
    for (int order = 0; order < 3; ++order) {
      EXPECT_LT((r.trajectory.evaluate(in.now_s, order) - current.evaluate(in.now_s, order)).norm(),
                1e-8)
          << "order " << order << " tick " << k;
    }
    EXPECT_DOUBLE_EQ(r.trajectory.start_time(), in.now_s);
    EXPECT_EQ(r.trajectory.control_point_count(), 11);
  }
}

TEST_F(PlannerTest, FallsBackToBrakeWhenNoSafePlanExists) {
  // Flying at 2 m/s 0.5 m in front of a wide wall: no plan can keep 0.4 m.
  const AnalyticDistanceField wall({},
                                   {{Eigen::Vector3d(1.0, -20, -5), Eigen::Vector3d(2, 20, 20)}});
  LocalPlanner planner(params_, FormationSpec{});
  const auto current = straight_spline(Eigen::Vector3d(0.5, 0, 1.5), Eigen::Vector3d(2, 0, 0), 0.0);
  PlannerInputs in;
  in.now_s = 0.0;
  in.current = &current;
  in.reference = &reference_;
  in.field = &wall;
  const PlanResult r = planner.replan(in);
  EXPECT_EQ(r.status, PlanStatus::kFallbackBrake);
  // Warm and cold start, each with its penalty rounds (no way around the
  // wall for a guide): every attempt was checked and failed.
  EXPECT_FALSE(r.guided);
  EXPECT_EQ(r.attempts, 2 * (1 + params_.optimizer.penalty_rounds));
  ASSERT_EQ(r.attempt_failures.size(), static_cast<std::size_t>(r.attempts));
  for (const CheckFailure f : r.attempt_failures) EXPECT_NE(f, CheckFailure::kNone);
  EXPECT_FALSE(r.check.ok());
  EXPECT_LT(r.trajectory.evaluate(r.trajectory.end_time(), 1).norm(), 1e-9);
  EXPECT_LT((r.trajectory.evaluate(0.0, 1) - Eigen::Vector3d(2, 0, 0)).norm(), 1e-9);
}

TEST_F(PlannerTest, InvalidInputsAreReportedNotThrown) {
  LocalPlanner planner(params_, FormationSpec{});
  PlannerInputs in;
  EXPECT_EQ(planner.replan(in).status, PlanStatus::kInvalidInput);  // no reference
  in.reference = &reference_;
  in.state.position = Eigen::Vector3d(std::nan(""), 0, 0);
  EXPECT_EQ(planner.replan(in).status, PlanStatus::kInvalidInput);
  EXPECT_TRUE(planner.replan(in).trajectory.empty());
}

// UAV 1 ahead of members 2 and 3, 2 m behind it on either side.
FormationSpec three_member_formation() {
  Eigen::Matrix3Xd offsets(3, 3);
  offsets << 0, -2, -2, 0, 2, -2, 0, 0, 0;
  return FormationSpec{1, {1, 2, 3}, offsets};
}

TEST_F(PlannerTest, CatchingUpPeerIsAvoidedButNotInTheFormationNorIsACatchingUpSelf) {
  LocalPlanner planner(params_, three_member_formation());
  std::vector<PeerTrajectory> peers{
      {2, straight_spline(Eigen::Vector3d(-2, 2, 1.5), Eigen::Vector3d(2, 0, 0), 1.0), true},
      {3, straight_spline(Eigen::Vector3d(-2, -2, 1.5), Eigen::Vector3d(2, 0, 0), 1.0), true}};
  PlannerInputs in;
  in.now_s = 1.0;
  in.state.position = reference_.sample(1.0).position;
  in.reference = &reference_;
  in.peers = peers;
  EXPECT_EQ(planner.replan(in).formation_members, 3);
  peers[1].in_formation = false;  // 3 rejoined and catches up
  PlanResult r = planner.replan(in);
  EXPECT_EQ(r.formation_members, 2);
  EXPECT_EQ(r.avoided_peers, 2);
  peers[1].in_formation = true;
  in.own_in_formation = false;  // this UAV catches up: no formation term
  r = planner.replan(in);
  EXPECT_EQ(r.formation_members, 0);
  EXPECT_EQ(r.avoided_peers, 2);
  EXPECT_EQ(r.status, PlanStatus::kOptimized);
}

TEST_F(PlannerTest, FormationCountsOnlyFreshLivePeers) {
  LocalPlanner planner(params_, three_member_formation());
  std::vector<PeerTrajectory> peers{
      {2, straight_spline(Eigen::Vector3d(-2, 2, 1.5), Eigen::Vector3d(2, 0, 0), 1.0), true},
      {3, straight_spline(Eigen::Vector3d(-2, -2, 1.5), Eigen::Vector3d(2, 0, 0), 1.0), true},
      {9, straight_spline(Eigen::Vector3d(5, 5, 1.5), Eigen::Vector3d(2, 0, 0), 1.0), true}};
  PlannerInputs in;
  in.now_s = 1.0;
  in.state.position = reference_.sample(1.0).position;
  in.reference = &reference_;
  in.peers = peers;
  PlanResult r = planner.replan(in);
  EXPECT_EQ(r.formation_members, 3);  // id 9 is not a member, but is avoided
  EXPECT_EQ(r.avoided_peers, 3);
  peers[1].live = false;  // heartbeat lost: formation shrinks, still avoided
  r = planner.replan(in);
  EXPECT_EQ(r.formation_members, 2);
  EXPECT_EQ(r.avoided_peers, 3);
  peers[0].live = false;
  r = planner.replan(in);
  EXPECT_EQ(r.formation_members, 0);  // alone: the term is off
  in.now_s = 5.0;                     // every broadcast older than drop_age_s
  r = planner.replan(in);
  EXPECT_EQ(r.avoided_peers, 0);
}

TEST_F(PlannerTest, RecoversFromInsideTheClearanceMargin) {
  // Hovering 0.3 m from a wall (inside the 0.4 m check margin): braking in
  // place forever would be the only option without the recovery rule.
  const AnalyticDistanceField wall({},
                                   {{Eigen::Vector3d(-5, 0.3, -5), Eigen::Vector3d(40, 1, 20)}});
  LocalPlanner planner(params_, FormationSpec{});
  PlannerInputs in;
  in.now_s = 1.0;
  in.state.position = reference_.sample(1.0).position;
  in.state.velocity = reference_.sample(1.0).velocity;
  in.reference = &reference_;
  in.field = &wall;
  const PlanResult r = planner.replan(in);
  ASSERT_EQ(r.status, PlanStatus::kOptimized)
      << to_string(r.check.failure) << " v " << r.check.max_speed_mps << " a "
      << r.check.max_acceleration_mps2 << " j " << r.check.max_jerk_mps3;
  EXPECT_GE(r.check.min_obstacle_distance_m, 0.3 - 0.02);
  EXPECT_GT(wall.query(r.trajectory.evaluate(r.trajectory.end_time())).distance, 0.6);
}

TEST_F(PlannerTest, StopRequestEndsTheOptimizationEarly) {
  LocalPlanner planner(params_, FormationSpec{});
  PlannerInputs in;
  in.now_s = 2.0;
  in.state.position = reference_.sample(2.0).position;
  in.reference = &reference_;
  in.field = &field_;
  in.stop_requested = [] { return true; };
  const PlanResult r = planner.replan(in);
  EXPECT_EQ(r.optimizer.status, LbfgsStatus::kStopRequested);
  EXPECT_EQ(r.optimizer.iterations, 1);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_FALSE(r.trajectory.empty());
}

TEST(ExecutedReference, DerivativesOfTheSplineAndRestPastTheEnd) {
  const auto line = straight_spline(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(2, 0, 0), 0.0);
  const trajectory::FlatState s = executed_reference(line, 1.0);
  EXPECT_LT((s.position - Eigen::Vector3d(2, 0, 1)).norm(), 1e-12);
  EXPECT_LT((s.velocity - Eigen::Vector3d(2, 0, 0)).norm(), 1e-12);
  EXPECT_LT(s.acceleration.norm(), 1e-9);
  const trajectory::FlatState after = executed_reference(line, line.end_time() + 1.0);
  EXPECT_LT((after.position - line.evaluate(line.end_time())).norm(), 1e-12);
  EXPECT_EQ(after.velocity, Eigen::Vector3d::Zero());
}

TEST(LocalPlannerSpec, RejectsInconsistentFormations) {
  const PlannerParams params;
  Eigen::Matrix3Xd offsets = Eigen::Matrix3Xd::Zero(3, 2);
  offsets(0, 1) = 1.0;
  EXPECT_THROW(LocalPlanner(params, FormationSpec{5, {1, 2}, offsets}), ConfigError);
  EXPECT_THROW(LocalPlanner(params, FormationSpec{1, {1, 1}, offsets}), ConfigError);
  EXPECT_THROW(LocalPlanner(params, FormationSpec{1, {1, 2}, Eigen::Matrix3Xd::Zero(3, 2)}),
               ConfigError);
  EXPECT_NO_THROW(LocalPlanner(params, FormationSpec{1, {1, 2}, offsets}));
}

// The endpoint target is moved out of a tree the global reference crosses.
TEST(GoalOutOfObstacles, PushesTheGoalClearOfACylinder) {
  const AnalyticDistanceField field({CylinderObstacle{Eigen::Vector2d(0, 0), 0.6, 0.0, 10.0}}, {});
  constexpr double kTau = 1.0;
  // 0.2 m off the cylinder's surface, off its axis so the gradient has a direction.
  const Eigen::Vector3d inside(0.8, 0.1, 2.0);
  const Eigen::Vector3d out = goal_out_of_obstacles(inside, &field, kTau, 8);
  EXPECT_NEAR(field.query(out).distance, kTau, 1e-6);
  // Pushed radially: the direction from the axis is kept.
  EXPECT_NEAR(std::atan2(out.y(), out.x()), std::atan2(inside.y(), inside.x()), 1e-9);
  EXPECT_DOUBLE_EQ(out.z(), inside.z());
  // Already clear, no field, or no steps: unchanged.
  const Eigen::Vector3d clear(3.0, 0.0, 2.0);
  EXPECT_EQ(goal_out_of_obstacles(clear, &field, kTau, 8), clear);
  EXPECT_EQ(goal_out_of_obstacles(inside, nullptr, kTau, 8), inside);
  EXPECT_EQ(goal_out_of_obstacles(inside, &field, kTau, 0), inside);
}

// Length of a polyline [m].
// Independent of the library's polyline_length, which the test checks against it.
double summed_length(const std::vector<Eigen::Vector3d>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

TEST(GuidePath, GoesAroundATrunkOnTheLineWithClearance) {
  // A trunk of radius 0.6 m centred on the straight line from start to goal.
  const AnalyticDistanceField field({{Eigen::Vector2d(3, 0), 0.6, 0.0, 8.0}}, {});
  const GuideParams params;
  const Eigen::Vector3d start(0, 0, 2), goal(6, 0, 2);
  ASSERT_FALSE(segment_clear(field, start, goal, params.clearance_m, 0.05));
  const auto path = find_guide_path(field, start, goal, params);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->front(), start);
  EXPECT_EQ(path->back(), goal);
  // Every piece keeps the clearance (independently re-sampled every 1 cm).
  for (std::size_t i = 1; i < path->size(); ++i) {
    EXPECT_TRUE(segment_clear(field, (*path)[i - 1], (*path)[i], params.clearance_m, 0.01))
        << "piece " << i;
  }
  // Lower bound: the straight way is 6 m; the detour must leave the trunk's
  // clearance disc (radius 1.2 m) aside, so the path is longer. Upper bound:
  // the tangent detour around the disc plus grid slack (one cell per piece).
  const double length = summed_length(*path);
  const double r = 0.6 + params.clearance_m;
  const double tangent = std::sqrt(3.0 * 3.0 - r * r);
  const double detour = 2.0 * tangent + 2.0 * r * std::asin(r / 3.0);
  EXPECT_GT(length, 6.0);
  EXPECT_LT(length, detour + params.resolution_m * static_cast<double>(path->size()));
  // point_along walks the polyline by arc length.
  EXPECT_LT((point_along(*path, 0.0) - start).norm(), 1e-12);
  EXPECT_LT((point_along(*path, 1.0) - goal).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(polyline_length(*path), length);
}

TEST(GuidePath, PointAlongAnLShapedPolyline) {
  // 3 m east, then 1 m north: total 4 m.
  const std::vector<Eigen::Vector3d> l = {{0, 0, 1}, {3, 0, 1}, {3, 1, 1}};
  EXPECT_DOUBLE_EQ(polyline_length(l), 4.0);
  EXPECT_LT((point_along(l, 0.5) - Eigen::Vector3d(2, 0, 1)).norm(), 1e-12);
  EXPECT_LT((point_along(l, 0.875) - Eigen::Vector3d(3, 0.5, 1)).norm(), 1e-12);
}

TEST(GuidePath, EndsAtTheReachableCellNearestABlockedGoal) {
  const GuideParams params;
  // The goal lies inside a trunk: the path stops where the clearance begins.
  const AnalyticDistanceField trunk({{Eigen::Vector2d(6, 0), 0.6, 0.0, 8.0}}, {});
  const Eigen::Vector3d start(0, 0, 2), goal(6.2, 0, 2.5);
  const auto path = find_guide_path(trunk, start, goal, params);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->front(), start);
  const Eigen::Vector3d end = path->back();
  EXPECT_DOUBLE_EQ(end.z(), goal.z());  // the goal's altitude
  // Nearest reachable: on the clearance ring of the trunk (within a cell).
  const double end_distance = trunk.query(end).distance;
  EXPECT_GE(end_distance, params.clearance_m - 1e-9);
  EXPECT_LT(end_distance, params.clearance_m + params.resolution_m);
  EXPECT_LT((end - goal).head<2>().norm(), 0.2 + 0.6 + params.clearance_m + params.resolution_m);
  for (std::size_t i = 1; i < path->size(); ++i) {
    EXPECT_TRUE(segment_clear(trunk, (*path)[i - 1], (*path)[i], params.clearance_m, 0.01));
  }
}

TEST(GuidePath, WalledOffGoalGivesTheWayToTheWallOrNothing) {
  const GuideParams params;
  // A wall wider than the search grid (start/goal box + margin) between start and goal.
  const AnalyticDistanceField wall({},
                                   {{Eigen::Vector3d(2.5, -50, 0), Eigen::Vector3d(3.5, 50, 8)}});
  const auto path =
      find_guide_path(wall, Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(6, 0, 2), params);
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(path->back().x(), 2.5 - params.clearance_m, params.resolution_m);
  // Already at the wall: no cell is min_progress_m nearer, so there is no path.
  EXPECT_FALSE(find_guide_path(wall, Eigen::Vector3d(1.6, 0, 2), Eigen::Vector3d(6, 0, 2), params));
}

TEST(GuidePath, LeadsOutWhenTheStartIsInsideTheClearance) {
  // The UAV is 0.35 m from a trunk (inside the 0.6 m clearance); the goal is
  // past it. The path must exist and never get closer than the start.
  const AnalyticDistanceField field({{Eigen::Vector2d(1.0, 0.95), 0.6, 0.0, 8.0}}, {});
  const Eigen::Vector3d start(1.0, 0.0, 2.0), goal(6, 0, 2);
  const double start_distance = field.query(start).distance;
  ASSERT_NEAR(start_distance, 0.35, 1e-9);
  const auto path = find_guide_path(field, start, goal, GuideParams{});
  ASSERT_TRUE(path.has_value());
  for (std::size_t i = 1; i < path->size(); ++i) {
    EXPECT_TRUE(segment_clear(field, (*path)[i - 1], (*path)[i], start_distance - 0.03, 0.01));
  }
}

TEST(GuidePath, AStartInsideTheClearanceDoesNotOpenANarrowGapAhead) {
  // The UAV is at rest 0.455 m from trunk A, which
  // blocks the straight way; beside A, 0.91 m of air separate it from trunk
  // B (0.455 m to each surface in the middle). The optimizer cannot pass
  // that gap at the check's 0.4 m margin, so the guide must go round.
  const AnalyticDistanceField field(
      {{Eigen::Vector2d(0.9, -0.55), 0.6, 0.0, 8.0}, {Eigen::Vector2d(0.9, 1.56), 0.6, 0.0, 8.0}},
      {});
  const GuideParams params;
  const Eigen::Vector3d start(0, 0, 2), goal(6, 0, 2);
  const double start_distance = field.query(start).distance;
  ASSERT_NEAR(start_distance, std::hypot(0.9, 0.55) - 0.6, 1e-9);
  ASSERT_LT(start_distance, params.clearance_m);
  const auto path = find_guide_path(field, start, goal, params);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->back(), goal);
  // Re-sampled every 1 cm: near the start the path may be as close as the
  // start (less 2 cm); from 1 m on it keeps the full clearance (less 1 cm:
  // the guide checks its lines at half-cell steps), so it does not pass
  // through the gap.
  double far_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < path->size(); ++i) {
    const Eigen::Vector3d a = (*path)[i - 1], b = (*path)[i];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(k) / steps);
      const double d = field.query(p).distance;
      EXPECT_GE(d, start_distance - 0.02 - 1e-9);
      if ((p - start).head<2>().norm() >= 1.0) far_min = std::min(far_min, d);
    }
  }
  EXPECT_GE(far_min, params.clearance_m - 0.01);
}

TEST_F(PlannerTest, FliesACollisionFreePlanOverTheLimitsWhenBrakingWouldCollide) {
  // At 3 m/s toward a trunk (radius 0.3 m, 0.3 m off the line) whose surface
  // is 1.9 m ahead: braking at 2.5 m/s^2 needs 1.8 m and ends inside the
  // 0.4 m margin. With the acceleration limit at 2.5 m/s^2 no swerve passes
  // the normal check (1.25 x 2.5), but one within the emergency factor
  // (2 x 2.5) does.
  PlannerParams params = params_;
  params.limits.max_acceleration_mps2 = 2.5;
  // A 1 m clearance makes the optimizer's swerves wide enough to clear the
  // trunk (over the limits); with a tighter tau every swerve of this scene
  // fails the obstacle check first and there is no emergency candidate.
  params.collision.clearance_m = 1.0;
  const AnalyticDistanceField trunk({{Eigen::Vector2d(2.4, 0.3), 0.3, 0.0, 8.0}}, {});
  const testing::LineReference fast(Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(30, 0, 1.5), 3.0,
                                    0.01);
  LocalPlanner planner(params, FormationSpec{});
  const auto current = straight_spline(Eigen::Vector3d(0.2, 0, 1.5), Eigen::Vector3d(3, 0, 0), 0.0);
  PlannerInputs in;
  in.now_s = 0.0;
  in.current = &current;
  in.reference = &fast;
  in.field = &trunk;
  const PlanResult r = planner.replan(in);
  std::string attempts;
  for (const CheckFailure f : r.attempt_failures) attempts += std::string(to_string(f)) + " ";
  ASSERT_EQ(r.status, PlanStatus::kEmergency)
      << to_string(r.status) << "; attempts: " << attempts << "a " << r.check.max_acceleration_mps2
      << " d " << r.check.min_obstacle_distance_m;
  PlannerParams emergency = params;
  emergency.check.limit_factor = params.check.emergency_limit_factor;
  const CheckReport safe = check_trajectory(r.trajectory, 0.0, &trunk, {}, emergency);
  EXPECT_TRUE(safe.ok()) << to_string(safe.failure);
  EXPECT_GE(safe.min_obstacle_distance_m, params.check.min_obstacle_distance_m - 1e-9);
}

TEST_F(PlannerTest, GuidedGuessGetsPastATrunkOnTheReference) {
  // Standing still right before a trunk that sits on the reference line: the
  // straight guesses straddle it; the plan must pass the check.
  const AnalyticDistanceField field({{Eigen::Vector2d(2.0, 0.0), 0.7, 0.0, 8.0}}, {});
  LocalPlanner planner(params_, FormationSpec{});
  PlannerInputs in;
  in.now_s = 0.0;
  in.state.position = Eigen::Vector3d(0.3, 0.0, 1.5);
  in.reference = &reference_;
  in.field = &field;
  const PlanResult r = planner.replan(in);
  EXPECT_TRUE(r.guided);
  ASSERT_EQ(r.status, PlanStatus::kOptimized) << to_string(r.check.failure);
  EXPECT_GE(r.check.min_obstacle_distance_m, params_.check.min_obstacle_distance_m);
}

TEST_F(PlannerTest, RescueHopLeavesAPocketOfTrunksWhenTheSlotIsFarAhead) {
  // At rest among three trunks (0.61, 1.14 and 1.61 m to their surfaces),
  // its slot and the formation 20 m ahead past trunk B (a scene from the
  // 7-UAV paper variant): the plans to the goal 6.7 m ahead fail the
  // obstacle check about 1 s out. The rescue hop flies 2 m along the guide
  // and stops.
  const Eigen::Vector3d start(19.18, 5.43, 2.74);
  const AnalyticDistanceField field({{Eigen::Vector2d(21.1375, 4.2867), 0.6602, 0.0, 8.0},
                                     {Eigen::Vector2d(20.7007, 6.5641), 0.7472, 0.0, 8.0},
                                     {Eigen::Vector2d(18.5459, 4.3714), 0.6242, 0.0, 8.0},
                                     {Eigen::Vector2d(22.3, 7.6), 0.6, 0.0, 8.0},
                                     {Eigen::Vector2d(22.6, 5.5), 0.6, 0.0, 8.0}},
                                    {});
  const testing::LineReference slot(Eigen::Vector3d(39.0, 9.5, 2.5), Eigen::Vector3d(60, 9.5, 2.5),
                                    2.0, 0.01, 49.0);
  Eigen::Matrix3Xd offsets(3, 2);
  offsets << 0, -3, 0, 0, 0, 0;
  const std::vector<std::uint16_t> ids{1, 5};
  const std::vector<PeerTrajectory> peers{
      {1, straight_spline(Eigen::Vector3d(42.0, 9.5, 2.5), Eigen::Vector3d(2, 0, 0), 49.0), true}};
  PlannerInputs in;
  in.now_s = 49.0;
  in.state.position = start;
  in.reference = &slot;
  in.field = &field;
  in.peers = peers;
  // The planner of the run: a 1 m clearance, the first passing guess flown,
  // no tracking pull (the current defaults get past this pocket without the
  // hop; the test is about the hop).
  PlannerParams params = params_;
  params.collision.clearance_m = 1.0;
  params.optimizer.compare_guesses = false;
  params.tracking.weight = 0.0;
  PlannerParams no_rescue = params;
  no_rescue.optimizer.rescue_hop_m = 0.0;
  LocalPlanner plain(no_rescue, FormationSpec{5, ids, offsets});
  const PlanResult stuck = plain.replan(in);
  LocalPlanner planner(params, FormationSpec{5, ids, offsets});
  const PlanResult r = planner.replan(in);
  // Without the hop the regular guesses fail here as in the run.
  EXPECT_NE(stuck.status, PlanStatus::kOptimized);
  ASSERT_EQ(r.status, PlanStatus::kOptimized) << to_string(r.check.failure);
  EXPECT_TRUE(r.rescued);
  EXPECT_TRUE(check_trajectory(r.trajectory, 49.0, &field, {}, params_).ok());
  // It ends near the hop's end, slowed down (the endpoint asks for rest,
  // softly), having moved.
  const double end = r.trajectory.end_time();
  EXPECT_LT(r.trajectory.evaluate(end, 1).norm(), 0.5);
  EXPECT_LT((r.trajectory.evaluate(end) - start).norm(), params_.optimizer.rescue_hop_m + 0.5);
  EXPECT_GT((r.trajectory.evaluate(end) - start).norm(), 0.5);
}

TEST_F(PlannerTest, PlanFromAWaitThenGoTrajectoryMakesHeadway) {
  // The trajectory being executed holds still for 1.2 s, then moves off at
  // 2 m/s; the goal (the reference 3.2 s ahead) is far. A plan that kept the
  // wait, replaced every tick, would never leave: the plan used must make
  // headway in its first knot interval (speed at the first knot above the
  // stall speed). In this scene the warm start already does; the stall rule
  // that compares the guesses was found in the paper forest (seed 20250105).
  const double dt = params_.spline.knot_interval_s;
  Eigen::Matrix3Xd points(3, 11);
  for (int i = 0; i < 11; ++i) {
    points.col(i) = Eigen::Vector3d(std::max(0, i - 4) * 2.0 * dt, 0, 1.5);
  }
  const bspline::UniformBSpline wait_then_go(3, 0.0, dt, points);
  const testing::LineReference ahead(Eigen::Vector3d(4, 0, 1.5), Eigen::Vector3d(40, 0, 1.5), 2.0,
                                     0.01);
  LocalPlanner planner(params_, FormationSpec{});
  PlannerInputs in;
  in.now_s = 0.0;
  in.current = &wait_then_go;
  in.reference = &ahead;
  const PlanResult r = planner.replan(in);
  ASSERT_EQ(r.status, PlanStatus::kOptimized) << to_string(r.check.failure);
  EXPECT_GE(r.trajectory.evaluate(dt, 1).norm(), params_.optimizer.stall_speed_mps)
      << "warm started " << r.warm_started;
}

TEST_F(PlannerTest, GuidedPlanGoesRoundAPairOfTrunksWithANarrowGap) {
  // Hovering before two trunks whose 0.3 m gap lies on the reference line:
  // too narrow for the 0.4 m check, so the plan has to take the way round
  // and make headway, not settle in the gap.
  const AnalyticDistanceField field(
      {{Eigen::Vector2d(2.5, 0.75), 0.6, 0.0, 8.0}, {Eigen::Vector2d(2.5, -0.75), 0.6, 0.0, 8.0}},
      {});
  LocalPlanner planner(params_, FormationSpec{});
  PlannerInputs in;
  in.now_s = 0.0;
  in.state.position = Eigen::Vector3d(0.3, 0.0, 1.5);
  in.reference = &reference_;
  in.field = &field;
  const PlanResult r = planner.replan(in);
  EXPECT_TRUE(r.guided);
  ASSERT_EQ(r.status, PlanStatus::kOptimized) << to_string(r.check.failure);
  EXPECT_GE(r.check.min_obstacle_distance_m, params_.check.min_obstacle_distance_m);
  // Headway over the horizon, round the outside of a trunk.
  const Eigen::Vector3d end = r.trajectory.evaluate(r.trajectory.end_time(), 0);
  EXPECT_GT((end - in.state.position).norm(), 1.0);
  for (double t = 0.0; t <= r.trajectory.end_time(); t += 0.02) {
    const Eigen::Vector3d p = r.trajectory.evaluate(t, 0);
    if (std::abs(p.x() - 2.5) < 0.1) {
      EXPECT_GT(std::abs(p.y()), 1.35) << "t " << t;
    }
  }
}

TEST(ReachableGoal, ClampsAFarGoalToTheReachableDistance) {
  const PlannerParams params;
  const double reach = reachable_goal_distance(params);
  ASSERT_NEAR(reach, 0.7 * 3.0 * 3.2, 1e-12);
  const ReferenceSample far{Eigen::Vector3d(20, 0, 2), Eigen::Vector3d(2, 0, 0)};
  const ReferenceSample g = reachable_goal(far, Eigen::Vector3d(0, 0, 2), params);
  EXPECT_LT((g.position - Eigen::Vector3d(reach, 0, 2)).norm(), 1e-12);
  EXPECT_EQ(g.velocity, far.velocity);
  const ReferenceSample near{Eigen::Vector3d(3, 1, 2), Eigen::Vector3d(2, 0, 0)};
  EXPECT_EQ(reachable_goal(near, Eigen::Vector3d(0, 0, 2), params).position, near.position);
}

}  // namespace
}  // namespace swarm::planner
