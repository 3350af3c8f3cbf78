// Recovery of a UAV whose replans keep failing (planner_params.hpp
// RecoveryParams): after recovery.after_failures failed replans in a row the
// recovery search runs (whether or not the straight way looks clear) and the
// rescue hop flies a short way to rest along its path, without the
// formation term.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "scenario_harness.hpp"
#include "swarm/planner/local_planner.hpp"
#include "swarm/planner/trajectory_check.hpp"
#include "test_splines.hpp"

namespace swarm::planner {
namespace {

const std::string kConfig = std::string(SWARM_PLANNER_CONFIG_DIR) + "/local_planner.yaml";

// At rest among three trunks, its slot and the formation 20 m ahead past
// them (the pocket of planner_unit_test's rescue test, a scene from the
// 7-UAV paper variant), with the planner of that run: a 1 m clearance, the
// first passing guess flown, no tracking, and the regular guide's grid
// ending at the start and the goal (margin 0). The straight way to the goal
// 6.7 m ahead is clear at the guide's clearance, so there is no guide and no
// rescue hop, and every plan to that goal, with the formation pulling toward
// the slot, fails the check.
class RecoveryTest : public ::testing::Test {
 protected:
  RecoveryTest() {
    params_.collision.clearance_m = 1.0;
    params_.trigger.obstacle_distance_m = 0.7;
    params_.optimizer.compare_guesses = false;
    params_.tracking.weight = 0.0;
    params_.guide.margin_m = 0.0;
    offsets_ << 0, -3, 0, 0, 0, 0;
  }
  // At rest in the pocket, toward the slot's reference, among the trunks
  // and the peer.
  PlannerInputs pocket_inputs() const {
    PlannerInputs in;
    in.state.position = start_;
    in.reference = &slot_;
    in.field = &field_;
    in.peers = peers_;
    return in;
  }
  // `times` replans 0.1 s apart from rest, each from the last one's plan;
  // stops at the first optimized plan. Returns it or the last result, and
  // the number of replans made.
  std::pair<PlanResult, int> replan_until_optimized(const PlannerParams& params, int times) {
    LocalPlanner planner(params, FormationSpec{5, ids_, offsets_});
    PlannerInputs in = pocket_inputs();
    PlanResult r;
    bspline::UniformBSpline current;
    for (int k = 1; k <= times; ++k) {
      in.now_s = 49.0 + 0.1 * (k - 1);
      in.current = current.empty() ? nullptr : &current;
      r = planner.replan(in);
      if (r.status == PlanStatus::kOptimized) return {r, k};
      current = r.trajectory;
    }
    return {r, times};
  }

  PlannerParams params_ = load_planner_params(kConfig);
  Eigen::Vector3d start_{19.18, 5.43, 2.74};
  AnalyticDistanceField field_{{{Eigen::Vector2d(21.1375, 4.2867), 0.6602, 0.0, 8.0},
                                {Eigen::Vector2d(20.7007, 6.5641), 0.7472, 0.0, 8.0},
                                {Eigen::Vector2d(18.5459, 4.3714), 0.6242, 0.0, 8.0},
                                {Eigen::Vector2d(22.3, 7.6), 0.6, 0.0, 8.0},
                                {Eigen::Vector2d(22.6, 5.5), 0.6, 0.0, 8.0}},
                               {}};
  testing::LineReference slot_{Eigen::Vector3d(39.0, 9.5, 2.5), Eigen::Vector3d(60, 9.5, 2.5), 2.0,
                               0.01, 49.0};
  Eigen::Matrix3Xd offsets_{3, 2};
  std::vector<std::uint16_t> ids_{1, 5};
  std::vector<PeerTrajectory> peers_{
      {1, testing::straight_spline(Eigen::Vector3d(42.0, 9.5, 2.5), Eigen::Vector3d(2, 0, 0), 49.0),
       true}};
};

TEST_F(RecoveryTest, WithoutRecoveryEveryReplanFails) {
  PlannerParams params = params_;
  params.recovery.after_failures = 0;
  const auto [r, replans] = replan_until_optimized(params, 8);
  EXPECT_NE(r.status, PlanStatus::kOptimized);
  EXPECT_FALSE(r.recovery_tried);
  EXPECT_FALSE(r.guided);
  EXPECT_FALSE(r.rescued);
  // Recovery needs the hop: with rescue_hop_m = 0 it never runs.
  PlannerParams no_hop = params_;
  no_hop.optimizer.rescue_hop_m = 0.0;
  const auto [h, hop_replans] = replan_until_optimized(no_hop, 8);
  EXPECT_NE(h.status, PlanStatus::kOptimized);
  EXPECT_FALSE(h.recovery_tried);
}

TEST_F(RecoveryTest, TheRecoveryHopGetsOutAfterTheConfiguredFailures) {
  for (const int after : {1, 3, 5}) {
    PlannerParams params = params_;
    params.recovery.after_failures = after;
    const auto [r, replans] = replan_until_optimized(params, 8);
    ASSERT_EQ(r.status, PlanStatus::kOptimized) << "after " << after;
    EXPECT_EQ(replans, after) << "the search runs at the configured failure, not before";
    EXPECT_TRUE(r.recovered);
    EXPECT_TRUE(r.recovery_tried && r.recovery_guide);
    EXPECT_TRUE(
        check_trajectory(r.trajectory, r.trajectory.start_time(), &field_, {}, params).ok());
    // A hop: it leaves the pocket by about the rescue hop's length.
    const double moved = (r.trajectory.evaluate(r.trajectory.end_time()) - start_).norm();
    EXPECT_GT(moved, 0.5);
    EXPECT_LT(moved, params.optimizer.rescue_hop_m + 0.5);
  }
}

// The first recovery hop from the pocket, and the planner that accepted it
// (replans 0.1 s apart from rest, each from the last one's plan).
struct Hop {
  std::unique_ptr<LocalPlanner> planner;
  bspline::UniformBSpline trajectory;
  double accepted_s = 0.0;
};

TEST_F(RecoveryTest, AFailedReplanFliesOnTheUnfinishedHop) {
  const auto first_hop = [&](bool keep_hop) {
    PlannerParams params = params_;
    params.recovery.keep_hop = keep_hop;
    Hop hop{std::make_unique<LocalPlanner>(params, FormationSpec{5, ids_, offsets_}), {}, 0.0};
    PlannerInputs in = pocket_inputs();
    bspline::UniformBSpline current;
    for (int k = 0; k < 8 && hop.trajectory.empty(); ++k) {
      in.now_s = 49.0 + 0.1 * k;
      in.current = current.empty() ? nullptr : &current;
      PlanResult r = hop.planner->replan(in);
      if (r.recovered) {
        hop.trajectory = r.trajectory;
        hop.accepted_s = in.now_s;
      }
      current = std::move(r.trajectory);
    }
    return hop;
  };
  // A replan from the hop that gives no new plan: it runs out of its
  // deadline (PlannerInputs::stop_requested) before any guess passes.
  const auto replan_out_of_time = [&](Hop& hop, double t) {
    PlannerInputs in = pocket_inputs();
    in.now_s = t;
    in.current = &hop.trajectory;
    in.stop_requested = [] { return true; };
    return hop.planner->replan(in);
  };
  Hop kept = first_hop(true);
  ASSERT_FALSE(kept.trajectory.empty()) << "no recovery hop";
  const double next = kept.accepted_s + 0.1;
  const PlanResult on = replan_out_of_time(kept, next);
  EXPECT_EQ(on.status, PlanStatus::kKeptHop);
  EXPECT_TRUE(on.trajectory.empty()) << "the hop in force goes on";
  EXPECT_TRUE(on.check.ok());
  EXPECT_TRUE(check_trajectory(kept.trajectory, next, &field_,
                               predict_peers(peers_, next, params_.peers), params_)
                  .ok());
  // Without the rule the same replan brakes the hop.
  Hop braked = first_hop(false);
  ASSERT_FALSE(braked.trajectory.empty());
  EXPECT_EQ(replan_out_of_time(braked, braked.accepted_s + 0.1).status, PlanStatus::kFallbackBrake);
  // A finished hop holds at rest: it is not kept, so the recovery search
  // can run again.
  Hop finished = first_hop(true);
  EXPECT_NE(replan_out_of_time(finished, finished.trajectory.end_time() + 0.05).status,
            PlanStatus::kKeptHop);
}

TEST_F(RecoveryTest, AHopThatNoLongerPassesTheCheckIsBraked) {
  PlannerParams params = params_;
  params.recovery.keep_hop = true;
  LocalPlanner planner(params, FormationSpec{5, ids_, offsets_});
  PlannerInputs in = pocket_inputs();
  bspline::UniformBSpline hop;
  double t = 49.0;
  for (int k = 0; k < 8 && hop.empty(); ++k, t += 0.1) {
    in.now_s = t;
    const PlanResult r = planner.replan(in);
    if (r.recovered) hop = r.trajectory;
  }
  ASSERT_FALSE(hop.empty()) << "no recovery hop";
  // A peer parked on the hop's end: the hop fails the peer check, so the
  // next failed replan (out of its deadline) brakes instead of flying on.
  const Eigen::Vector3d end = hop.evaluate(hop.end_time());
  std::vector<PeerTrajectory> blocked = peers_;
  blocked.push_back({9, testing::straight_spline(end, Eigen::Vector3d::Zero(), t), true});
  in.peers = blocked;
  in.now_s = t;
  in.current = &hop;
  in.stop_requested = [] { return true; };
  const PlanResult r = planner.replan(in);
  EXPECT_TRUE(r.status == PlanStatus::kFallbackBrake || r.status == PlanStatus::kEmergency)
      << to_string(r.status);
  EXPECT_FALSE(
      check_trajectory(hop, t, &field_, predict_peers(blocked, t, params.peers), params).ok());
}

TEST_F(RecoveryTest, ValidationRejectsASearchLooserThanTheCheck) {
  PlannerParams p = params_;
  p.recovery.clearance_m = p.check.min_obstacle_distance_m - 0.05;
  EXPECT_THROW(p.validate(), ConfigError);
  PlannerParams q = params_;
  q.guide.margin_m = 3.0;
  q.recovery.margin_m = 2.0;
  EXPECT_THROW(q.validate(), ConfigError);
  PlannerParams y;
  EXPECT_THROW(y.load(ConfigNode::from_string("recovery: {after_failurs: 3}", "t")), ConfigError);
}

}  // namespace
}  // namespace swarm::planner
