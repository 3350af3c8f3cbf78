// The reference tracking term in the local planner (planner_params.hpp
// TrackingParams): the pull along the horizon, its obstacle scale and its
// fade with the distance from the reference.
#include <gtest/gtest.h>

#include <cstddef>
#include <string>

#include "scenario_harness.hpp"
#include "swarm/planner/local_planner.hpp"

namespace swarm::planner {
namespace {

const std::string kConfig = std::string(SWARM_PLANNER_CONFIG_DIR) + "/local_planner.yaml";

// A straight reference along x at 2 m/s, 1.5 m up, through a cylinder at
// (6, 0.1) of radius 0.6 (the same scene as planner_unit_test's).
class TrackingTest : public ::testing::Test {
 protected:
  PlannerParams params_ = load_planner_params(kConfig);
  testing::LineReference reference_{Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(30, 0, 1.5), 2.0,
                                    1.0};
  AnalyticDistanceField field_{{{Eigen::Vector2d(6, 0.1), 0.6, 0, 6}}, {}};
};

// A UAV 1 m beside its reference, in open space: with the tracking pull the
// plan closes the gap along the whole horizon, not only by its end.
TEST_F(TrackingTest, TrackingPullsTheHorizonTowardTheReference) {
  auto mean_gap = [&](double weight) {
    PlannerParams params = params_;
    params.tracking.weight = weight;
    LocalPlanner planner(params, FormationSpec{});
    PlannerInputs in;
    in.now_s = 2.0;
    in.state.position = reference_.sample(2.0).position + Eigen::Vector3d(0, 1.0, 0);
    in.state.velocity = reference_.sample(2.0).velocity;
    in.reference = &reference_;
    const PlanResult r = planner.replan(in);
    EXPECT_EQ(r.status, PlanStatus::kOptimized);
    double sum = 0.0;
    constexpr int kSamples = 32;
    for (int k = 1; k <= kSamples; ++k) {
      const double t = in.now_s + params.horizon_s() * k / kSamples;
      sum += (r.trajectory.evaluate(t) - reference_.sample(t).position).norm();
    }
    return sum / kSamples;
  };
  const double free = mean_gap(0.0);
  const double tracked = mean_gap(4.0);
  EXPECT_LT(tracked, 0.8 * free) << "free " << free << " tracked " << tracked;
}

// The pull is off at the samples whose reference point lies within tau of
// the cylinder the reference runs through, and full well away from it.
TEST_F(TrackingTest, TrackingIsOffWhereTheReferencePassesAnObstacle) {
  PlannerParams params = params_;
  params.tracking.weight = 4.0;
  LocalPlanner planner(params, FormationSpec{});
  PlannerInputs in;
  in.now_s = 1.5;
  in.state.position = reference_.sample(1.5).position;
  in.state.velocity = reference_.sample(1.5).velocity;
  in.reference = &reference_;
  in.field = &field_;
  planner.replan(in);
  const ProblemSetup& problem = planner.cost().problem();
  ASSERT_EQ(static_cast<int>(problem.track_scale.size()), planner.cost().sample_count());
  int off = 0, full = 0;
  for (int k = 0; k < planner.cost().sample_count(); ++k) {
    const double d = field_.query(problem.track_target.col(k)).distance;
    const double scale = problem.track_scale[static_cast<std::size_t>(k)];
    if (d < params.collision.clearance_m) {
      EXPECT_EQ(scale, 0.0) << "sample " << k;
      ++off;
    } else if (d > params.collision.clearance_m + params.tracking.clear_ramp_m) {
      EXPECT_EQ(scale, 1.0) << "sample " << k;
      ++full;
    }
  }
  EXPECT_GT(off, 0);
  EXPECT_GT(full, 0);
}

// The pull keeps a UAV on its track but does not drag back one far from it:
// full within engage_gap_m of the reference at t0, off beyond release_gap_m.
TEST_F(TrackingTest, TrackingFadesWithTheDistanceFromTheReference) {
  PlannerParams params = params_;
  params.tracking.weight = 4.0;
  auto scales = [&](double gap) {
    LocalPlanner planner(params, FormationSpec{});
    PlannerInputs in;
    in.now_s = 2.0;
    in.state.position = reference_.sample(2.0).position + Eigen::Vector3d(0, gap, 0);
    in.reference = &reference_;  // open space: only the gap scales the pull
    planner.replan(in);
    return planner.cost().problem().track_scale;
  };
  const double engage = params.tracking.engage_gap_m, release = params.tracking.release_gap_m;
  for (const double s : scales(0.5 * engage)) EXPECT_EQ(s, 1.0);
  for (const double s : scales(0.5 * (engage + release))) EXPECT_NEAR(s, 0.5, 1e-9);
  for (const double s : scales(release + 0.5)) EXPECT_EQ(s, 0.0);
}

}  // namespace
}  // namespace swarm::planner
