// steer_yaw: turns toward the plan's horizontal direction by the shortest
// way, at the rate bound, and holds when the plan is (nearly) at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "swarm/flight/flight_manager.hpp"
#include "swarm/flight/yaw_steering.hpp"

namespace swarm::agent {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.01;  // s, the control period

TEST(YawSteering, ReachesTheVelocityHeadingAtTheRateBound) {
  const YawSteeringParams params;  // 3 rad/s
  // Flying along +y from yaw 0: the target is pi/2, reached after
  // (pi/2) / max_rate s, monotonically, never overshooting.
  double yaw = 0.0;
  int steps = 0;
  while (std::abs(yaw - kPi / 2) > 1e-12 && steps < 1000) {
    const YawCommand c = steer_yaw(yaw, Eigen::Vector3d(0, 2, 0.5), kDt, params);
    EXPECT_LE(std::abs(c.rate_radps), params.max_rate_radps + 1e-12);
    EXPECT_GE(c.yaw_rad, yaw);
    EXPECT_LE(c.yaw_rad, kPi / 2 + 1e-12);
    yaw = c.yaw_rad;
    ++steps;
  }
  EXPECT_EQ(steps, static_cast<int>(std::ceil((kPi / 2) / (params.max_rate_radps * kDt))));
}

TEST(YawSteering, TurnsTheShortWayAcrossPi) {
  const YawSteeringParams params;
  // From 170 deg toward -170 deg: +20 deg through pi, not -340 deg.
  const double from = 170.0 * kPi / 180.0;
  const Eigen::Vector3d v(std::cos(-170.0 * kPi / 180.0), std::sin(-170.0 * kPi / 180.0), 0);
  const YawCommand c = steer_yaw(from, v, kDt, params);
  EXPECT_NEAR(c.rate_radps, params.max_rate_radps, 1e-9);
}

TEST(YawSteering, HoldsWhenSlowOrVertical) {
  const YawSteeringParams params;
  EXPECT_EQ(steer_yaw(0.7, Eigen::Vector3d(0.1, 0.1, 0), kDt, params).yaw_rad, 0.7);
  EXPECT_EQ(steer_yaw(0.7, Eigen::Vector3d(0, 0, 2.0), kDt, params).yaw_rad, 0.7);
  EXPECT_EQ(steer_yaw(0.7, Eigen::Vector3d(1, 0, 0), 0.0, params).yaw_rad, 0.7);
}

TEST(YawSteering, PlannerVisibilityConeMayNotOutrunTheYaw) {
  // The planner's visibility cone widens at visibility.yaw_rate_radps; the
  // flight manager refuses a cone faster than the yaw it steers.
  const vehicle::VehicleParams vehicle;
  const AgentFlightParams flight;
  FlightManagerParams manager;
  planner::PlannerParams planner;
  planner.visibility.yaw_rate_radps = manager.yaw.max_rate_radps;
  EXPECT_NO_THROW(FlightManager(1, vehicle, flight, manager, planner));
  planner.visibility.yaw_rate_radps = manager.yaw.max_rate_radps + 0.5;
  EXPECT_THROW(FlightManager(1, vehicle, flight, manager, planner), ConfigError);
  // No yaw steering or no visibility term: nothing to check.
  planner.visibility.weight = 0.0;
  EXPECT_NO_THROW(FlightManager(1, vehicle, flight, manager, planner));
}

}  // namespace
}  // namespace swarm::agent
