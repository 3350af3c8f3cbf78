// Clearance to obstacles and between UAVs (DESIGN.md safety), hand-computed.
#include <gtest/gtest.h>

#include <cmath>

#include "swarm/metrics/clearance.hpp"

namespace swarm::metrics {
namespace {

constexpr double kUavRadius_m = 0.3;  // the paper's UAV radius

truthlog::StateRecord state(double t, uint16_t id, const Eigen::Vector3d& p) {
  truthlog::StateRecord s;
  s.time = t;
  s.uav_id = id;
  s.position = p;
  return s;
}

TEST(Clearance, DistanceToSolids) {
  const CylinderObstacle c{{0.0, 0.0}, 0.5, 0.0, 8.0};
  EXPECT_DOUBLE_EQ(distance_to_cylinder({2.0, 0.0, 1.0}, c), 1.5);     // beside it
  EXPECT_DOUBLE_EQ(distance_to_cylinder({0.0, 0.0, 9.0}, c), 1.0);     // above the top
  EXPECT_DOUBLE_EQ(distance_to_cylinder({0.2, 0.0, 4.0}, c), 0.0);     // inside
  EXPECT_NEAR(distance_to_cylinder({3.5, 0.0, 12.0}, c), 5.0, 1e-12);  // 3-4-5 to the rim
  const BoxObstacle b{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}};
  EXPECT_NEAR(distance_to_box({2.0, 2.0, 2.0}, b), std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(distance_to_box({0.5, 3.0, 0.5}, b), 2.0);
  EXPECT_DOUBLE_EQ(distance_to_box({0.5, 0.5, 0.5}, b), 0.0);
}

TEST(Clearance, MinimaOverTheRunWithWhereAndWhen) {
  ObstacleSet obstacles;
  obstacles.cylinders.push_back({{0.0, 0.0}, 0.5, 0.0, 8.0});
  obstacles.cylinders.push_back({{10.0, 0.0}, 0.8, 0.0, 8.0});
  obstacles.boxes.push_back({{20.0, -1.0, 0.0}, {21.0, 1.0, 5.0}});
  truthlog::TruthLog truth;
  // t = 0: UAV 1 2 m from cylinder 0's axis (clearance 2 - 0.5 - 0.3 = 1.2),
  //        UAV 2 1.5 m from the box face (1.5 - 0.3 = 1.2).
  truth.states.push_back(state(0.0, 1, {2.0, 0.0, 1.0}));
  truth.states.push_back(state(0.0, 2, {18.5, 0.0, 1.0}));
  // t = 1: UAV 1 1.4 m from cylinder 1's axis (1.4 - 0.8 - 0.3 = 0.3); UAV 2
  //        at 1 m from UAV 1 (1.0 - 0.6 = 0.4), 10.4 m from the box.
  truth.states.push_back(state(1.0, 1, {8.6, 0.0, 1.0}));
  truth.states.push_back(state(1.0, 2, {8.6, 1.0, 1.0}));
  // t = 2: UAV 2 passes where UAV 1 was at t = 1: no pair, different times.
  truth.states.push_back(state(2.0, 2, {8.6, 0.0, 1.0}));
  const ClearanceResult r = compute_clearance(truth, obstacles, kUavRadius_m);
  EXPECT_NEAR(r.min_obstacle_clearance_m, 0.3, 1e-12);
  EXPECT_EQ(r.obstacle_index, 1);
  EXPECT_DOUBLE_EQ(r.obstacle_time_s, 1.0);
  EXPECT_NEAR(r.min_uav_clearance_m, 0.4, 1e-12);
  EXPECT_EQ(r.uav_pair_first, 1);
  EXPECT_EQ(r.uav_pair_second, 2);
  EXPECT_DOUBLE_EQ(r.uav_time_s, 1.0);
  EXPECT_NEAR(r.min_clearance_m(), 0.3, 1e-12);
  EXPECT_NEAR(r.per_uav_min_m.at(2), 0.3, 1e-12);  // t = 2 at cylinder 1
  EXPECT_EQ(r.obstacle_contact_samples, 0u);
  EXPECT_EQ(r.uav_contact_samples, 0u);
}

TEST(Clearance, ContactIsNegativeClearance) {
  ObstacleSet obstacles;
  obstacles.boxes.push_back({{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}});
  truthlog::TruthLog truth;
  truth.states.push_back(state(0.0, 1, {1.1, 0.5, 0.5}));  // 0.1 m from the face
  truth.states.push_back(state(0.0, 2, {1.1, 0.9, 0.5}));  // 0.4 m from UAV 1
  const ClearanceResult r = compute_clearance(truth, obstacles, kUavRadius_m);
  EXPECT_NEAR(r.min_obstacle_clearance_m, -0.2, 1e-12);
  EXPECT_NEAR(r.min_uav_clearance_m, -0.2, 1e-12);
  EXPECT_EQ(r.obstacle_contact_samples, 2u);
  EXPECT_EQ(r.uav_contact_samples, 1u);
  EXPECT_EQ(r.obstacle_index, 0);
}

TEST(Clearance, EmptyWorldAndSingleUavHaveNoMinimum) {
  truthlog::TruthLog truth;
  truth.states.push_back(state(0.0, 1, {0.0, 0.0, 1.0}));
  const ClearanceResult r = compute_clearance(truth, {}, kUavRadius_m);
  EXPECT_TRUE(std::isinf(r.min_clearance_m()));
}

}  // namespace
}  // namespace swarm::metrics
