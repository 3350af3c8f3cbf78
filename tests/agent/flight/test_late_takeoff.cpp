// The late take-off of a rejoining UAV (late_takeoff.hpp): when a take-off
// is late, the climb straight up within the vehicle limits, its
// announcement as a cubic B-spline, and the flight manager flying it.
#include <gtest/gtest.h>

#include <cmath>

#include "swarm/flight/flight_manager.hpp"
#include "swarm/flight/late_takeoff.hpp"
#include "swarm/testing/missions.hpp"

namespace swarm::agent {
namespace {

constexpr double kDt = 0.01;  // s, the control period

TEST(LateTakeoff, LateOnlyAfterTheFirstTickOfTheMission) {
  EXPECT_FALSE(takeoff_is_late(0.0, kDt));
  EXPECT_FALSE(takeoff_is_late(0.5 * kDt, kDt));  // EXECUTE between two ticks
  EXPECT_FALSE(takeoff_is_late(kDt, kDt));
  EXPECT_TRUE(takeoff_is_late(2.0 * kDt, kDt));
  EXPECT_TRUE(takeoff_is_late(30.0, kDt));
}

TEST(LateTakeoff, ClimbsStraightUpToTheCruiseAltitude) {
  const Eigen::Vector3d top = late_takeoff_climb_target({7.5, -3.25, 0.08}, 0.0, 2.0);
  EXPECT_EQ(top, Eigen::Vector3d(7.5, -3.25, 2.0));
  EXPECT_EQ(late_takeoff_climb_target({1, 2, 5.1}, 5.0, 2.5), Eigen::Vector3d(1, 2, 7.5));
}

// A rest-to-rest quintic over [t0, t0 + T] from a to b, held outside.
Eigen::Vector3d quintic(double t, double t0, double duration, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) {
  const double s = std::clamp((t - t0) / duration, 0.0, 1.0);
  return a + (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5)) * (b - a);
}

TEST(LateTakeoff, AnnouncedSplineFollowsThePathWithinItsSamplingError) {
  const Eigen::Vector3d a(1, 2, 0.08), b(1, 2, 2.0);
  const double t0 = 20.0, duration = 3.0, h = 0.4;
  const auto path = [&](double t) { return quintic(t, t0, duration, a, b); };
  const bspline::UniformBSpline s = sampled_cubic_bspline(path, t0, t0 + duration, h);
  EXPECT_EQ(s.degree(), 3);
  EXPECT_DOUBLE_EQ(s.start_time(), t0);
  EXPECT_GE(s.end_time(), t0 + duration - 1e-9);
  // Peak acceleration of the quintic: 5.7735 d / T^2; the error bound of
  // the knot sampling is h^2 / 6 times that.
  const double max_acc = 5.7735 * (b - a).norm() / (duration * duration);
  const double bound = h * h / 6.0 * max_acc + 1e-9;
  double worst = 0.0;
  for (double t = t0; t <= s.end_time(); t += 0.01)
    worst = std::max(worst, (s.evaluate(t) - path(t)).norm());
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.0) << "an exact fit would mean the test checks nothing";
  // Held at the top afterwards, as a peer's ended plan is.
  EXPECT_LT((s.evaluate(t0 + 100.0) - b).norm(), 1e-9);
}

TEST(LateTakeoff, LongSpanStaysWithinTheMessageBound) {
  const auto path = [](double t) { return Eigen::Vector3d(t, 0, 1); };
  const bspline::UniformBSpline s = sampled_cubic_bspline(path, 0.0, 100.0, 0.4);
  EXPECT_LE(s.control_point_count(), bspline::kMaxControlPoints);
  EXPECT_NEAR(s.end_time(), 100.0 + 2 * (100.0 / 59), 1e-9);  // two holding knots
  EXPECT_NEAR(s.evaluate(50.0).x(), 50.0, 1e-6);              // linear paths are exact
}

MissionPlan square_mission() { return swarm::testing::two_uav_square_mission(); }

ControllerState resting_at(const Eigen::Vector3d& p) {
  ControllerState s;
  s.position = p;
  return s;
}

TEST(LateTakeoff, LateJoinerMayPrepareFromAnywhere) {
  const AgentFlightParams flight;
  const FlightManagerParams params;
  const Eigen::Vector3d far_body(14.0, 8.0, 0.08);
  const auto strict = prepare_mission(square_mission(), 2, far_body, flight, params);
  ASSERT_TRUE(std::holds_alternative<std::string>(strict));
  EXPECT_NE(std::get<std::string>(strict).find("take-off"), std::string::npos);
  EXPECT_TRUE(std::holds_alternative<PreparedMission>(
      prepare_mission(square_mission(), 2, far_body, flight, params, false)));
}

TEST(LateTakeoff, FlightManagerClimbsInPlaceAnnouncesItAndEndsWithinTheLimits) {
  const vehicle::VehicleParams vehicle;
  const AgentFlightParams flight;
  const FlightManagerParams params;
  const Eigen::Vector3d body(14.0, 8.0, 0.08);
  auto prepared = prepare_mission(square_mission(), 2, body, flight, params, false);
  ASSERT_TRUE(std::holds_alternative<PreparedMission>(prepared));
  FlightManager fm(2, vehicle, flight, params, planner::PlannerParams{});
  fm.set_mission(std::get<PreparedMission>(std::move(prepared)));
  fm.set_execute_time(1.0);
  const double t_join = 31.0;  // mission time 30 s: far into the route
  FlightProgress progress;
  FlightOutput out = fm.step(MissionState::kTakeoff, t_join, kDt, resting_at(body), true, progress);
  EXPECT_TRUE(fm.late_takeoff());
  EXPECT_FALSE(progress.takeoff_done) << "late: done when the climb is, not by mission time";
  ASSERT_TRUE(out.new_plan) << "the climb is announced at once";
  EXPECT_LT((out.new_plan->evaluate(t_join) - body).norm(), 0.02);
  EXPECT_LT((out.new_plan->evaluate(t_join + 60.0) - Eigen::Vector3d(14.0, 8.0, 2.0)).norm(), 1e-6);
  EXPECT_LT((out.reference.position - body).norm(), 1e-9) << "starts where the body lies";
  const double v_max = params.transfer_limit_fraction * flight.time_allocation.max_speed_mps;
  const double a_max =
      params.transfer_limit_fraction * flight.time_allocation.max_acceleration_mps2;
  double t = t_join;
  int announcements = 1;
  while (!progress.takeoff_done && t < t_join + 30.0) {
    t += kDt;
    progress = FlightProgress{};
    out = fm.step(MissionState::kTakeoff, t, kDt, resting_at(out.reference.position), false,
                  progress);
    if (out.new_plan) ++announcements;
    EXPECT_NEAR(out.reference.position.x(), body.x(), 1e-9);
    EXPECT_NEAR(out.reference.position.y(), body.y(), 1e-9);
    EXPECT_LE(out.reference.velocity.norm(), v_max * (1.0 + 1e-6));
    EXPECT_LE(out.reference.acceleration.norm(), a_max * (1.0 + 1e-6));
  }
  ASSERT_TRUE(progress.takeoff_done);
  EXPECT_NEAR(out.reference.position.z(), 2.0, 1e-6);
  const double climb_s = t - t_join;
  EXPECT_GE(climb_s, params.min_transfer_time_s - kDt);
  // Re-announced at the replan rate (the peers' stale-peer rule).
  EXPECT_NEAR(announcements, climb_s / params.replan_period_s, 2.0);
}

TEST(LateTakeoff, TakeoffAtMissionStartIsTheNormalOne) {
  const vehicle::VehicleParams vehicle;
  const AgentFlightParams flight;
  const FlightManagerParams params;
  const Eigen::Vector3d spawn(-2.0, 2.0, 0.08);
  auto prepared = prepare_mission(square_mission(), 2, spawn, flight, params);
  ASSERT_TRUE(std::holds_alternative<PreparedMission>(prepared));
  FlightManager fm(2, vehicle, flight, params, planner::PlannerParams{});
  fm.set_mission(std::get<PreparedMission>(std::move(prepared)));
  fm.set_execute_time(1.0);
  FlightProgress progress;
  const FlightOutput out =
      fm.step(MissionState::kTakeoff, 1.0 + 0.5 * kDt, kDt, resting_at(spawn), true, progress);
  EXPECT_FALSE(fm.late_takeoff());
  EXPECT_FALSE(out.new_plan);
  progress = FlightProgress{};
  fm.step(MissionState::kTakeoff, 9.0, kDt, resting_at(spawn), false, progress);
  EXPECT_TRUE(progress.takeoff_done);
}

}  // namespace
}  // namespace swarm::agent
