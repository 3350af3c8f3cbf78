#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "swarm/monitor/formation_error.hpp"

namespace swarm::monitor {
namespace {

// The paper's square with a centre (DESIGN.md: 4 m edge, d0 = 2.83 m).
std::vector<MissionSlot> square_slots() {
  return {{1, {0, 0, 0}}, {2, {2, 2, 0}}, {3, {2, -2, 0}}, {4, {-2, -2, 0}}, {5, {-2, 2, 0}}};
}

// Independent reference of paper Eq. 1: L = I - D^-1/2 A D^-1/2 with
// A_ij = ||p_i - p_j||, f = ||L(p) - L(q)||_F^2, written out element-wise.
double reference_f(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& q) {
  const std::size_t n = p.size();
  auto laplacian = [n](const std::vector<Eigen::Vector3d>& x) {
    std::vector<double> degree(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) degree[i] += (x[i] - x[j]).norm();
    std::vector<std::vector<double>> l(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        l[i][j] = (i == j ? 1.0 : 0.0) - (x[i] - x[j]).norm() / std::sqrt(degree[i] * degree[j]);
    return l;
  };
  const auto lp = laplacian(p);
  const auto lq = laplacian(q);
  double f = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) f += (lp[i][j] - lq[i][j]) * (lp[i][j] - lq[i][j]);
  return f;
}

TEST(MonitorFormationError, RigidMotionOfTheDesiredShapeHasZeroError) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
            .toRotationMatrix();
    const Eigen::Vector3d t(u(rng), u(rng), u(rng));
    std::map<uint16_t, Eigen::Vector3d> positions;
    for (const MissionSlot& s : square_slots()) positions[s.uav_id] = r * s.offset + t;
    const FormationError fe = formation_error(square_slots(), positions, 1);
    ASSERT_TRUE(fe.laplacian.has_value());
    EXPECT_NEAR(*fe.laplacian, 0.0, 1e-12);
    EXPECT_EQ(fe.members, 5);
    ASSERT_EQ(fe.deviation_m.size(), 4u);
    for (const auto& [id, e] : fe.deviation_m) {
      EXPECT_NEAR(e, 0.0, 1e-9) << id;
      EXPECT_NEAR(fe.desired_distance_m.at(id), std::sqrt(8.0), 1e-12);
    }
  }
}

TEST(MonitorFormationError, RadialDisplacementGivesItsLengthAsDeviation) {
  std::map<uint16_t, Eigen::Vector3d> positions;
  for (const MissionSlot& s : square_slots())
    positions[s.uav_id] = s.offset + Eigen::Vector3d(5, 1, 2);
  // UAV 3 moves 0.7 m further away from the central along its radius; UAV 4
  // moves 0.4 m sideways (tangentially): its distance grows to sqrt(8 + 0.16).
  positions[3] += 0.7 * Eigen::Vector3d(2, -2, 0).normalized();
  positions[4] += 0.4 * Eigen::Vector3d(1, -1, 0).normalized();
  const FormationError fe = formation_error(square_slots(), positions, 1);
  EXPECT_NEAR(fe.deviation_m.at(3), 0.7, 1e-12);
  EXPECT_NEAR(fe.deviation_m.at(4), std::sqrt(8.0 + 0.16) - std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(fe.deviation_m.at(2), 0.0, 1e-12);
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3d> q;
  for (const MissionSlot& s : square_slots()) {
    p.push_back(positions[s.uav_id]);
    q.push_back(s.offset);
  }
  ASSERT_TRUE(fe.laplacian.has_value());
  EXPECT_GT(*fe.laplacian, 1e-4);
  EXPECT_NEAR(*fe.laplacian, reference_f(p, q), 1e-12);
}

TEST(MonitorFormationError, OnlyLiveSlottedUavsCount) {
  std::map<uint16_t, Eigen::Vector3d> positions;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (const MissionSlot& s : square_slots()) {
    if (s.uav_id == 3) continue;  // lost
    positions[s.uav_id] = s.offset + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  }
  positions[9] = {100, 100, 100};  // not in the mission
  const FormationError fe = formation_error(square_slots(), positions, 1);
  EXPECT_EQ(fe.members, 4);
  EXPECT_EQ(fe.deviation_m.count(3), 0u);
  EXPECT_EQ(fe.deviation_m.count(9), 0u);
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3d> q;
  for (const MissionSlot& s : square_slots()) {
    if (s.uav_id == 3) continue;
    p.push_back(positions[s.uav_id]);
    q.push_back(s.offset);
  }
  EXPECT_NEAR(*fe.laplacian, reference_f(p, q), 1e-12);
}

TEST(MonitorFormationError, UndefinedCasesGiveNoValue) {
  std::map<uint16_t, Eigen::Vector3d> one = {{1, {0, 0, 0}}};
  EXPECT_FALSE(formation_error(square_slots(), one, 1).laplacian.has_value());
  // Everybody at one point: the degrees are zero, the metric is undefined.
  std::map<uint16_t, Eigen::Vector3d> heap;
  for (const MissionSlot& s : square_slots()) heap[s.uav_id] = {1, 1, 1};
  EXPECT_FALSE(formation_error(square_slots(), heap, 1).laplacian.has_value());
  // Without the central's position there is no per-UAV deviation.
  std::map<uint16_t, Eigen::Vector3d> no_central = {{2, {2, 2, 0}}, {3, {2, -2, 0}}};
  const FormationError fe = formation_error(square_slots(), no_central, 1);
  EXPECT_TRUE(fe.deviation_m.empty());
  EXPECT_NEAR(*fe.laplacian, 0.0, 1e-12);
}

}  // namespace
}  // namespace swarm::monitor
