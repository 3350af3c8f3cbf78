// Closed-loop scenarios of the acceptance list (no DDS, ideal
// tracking of the executed spline; see scenario_harness.hpp for why).
#include <gtest/gtest.h>

#include <random>

#include "scenario_harness.hpp"
#include "swarm/perception/esdf.hpp"
#include "swarm/planner/distance_field.hpp"
#include "swarm/planner/esdf_distance_field.hpp"

namespace swarm::planner {
namespace {

using testing::LineReference;
using testing::OffsetReference;
using testing::run_scenario;
using testing::ScenarioAgent;

constexpr double kUavRadius = 0.3;  // m, DESIGN.md reference scenario
constexpr double kAltitude = 1.5;   // m

// The ground (z <= 0) as an obstacle: without it a squeezed formation may
// dive to the floor.
BoxObstacle ground() { return {Eigen::Vector3d(-100, -100, -5), Eigen::Vector3d(100, 100, 0)}; }

PlannerParams default_params() {
  return load_planner_params(std::string(SWARM_PLANNER_CONFIG_DIR) + "/local_planner.yaml");
}

// Seeded cylinder field over x in [2, 22] (20 m), y in [-4, 4], radius
// 0.5..0.8 m, surfaces at least 1.4 m apart (a UAV of radius 0.3 fits with
// margin), plus three cylinders forced onto the flight line.
std::vector<CylinderObstacle> cylinder_field(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(3.0, 21.0), y(-4.0, 4.0), r(0.5, 0.8);
  std::vector<CylinderObstacle> out;
  auto fits = [&](const CylinderObstacle& c) {
    for (const auto& o : out) {
      if ((o.center - c.center).norm() - o.radius_m - c.radius_m < 1.4) return false;
    }
    return true;
  };
  for (double on_line : {6.0, 12.0, 18.0}) {
    CylinderObstacle c{Eigen::Vector2d(on_line, y(rng) * 0.05), r(rng), 0.0, 6.0};
    out.push_back(c);
  }
  for (int attempt = 0; attempt < 400 && out.size() < 16; ++attempt) {
    CylinderObstacle c{Eigen::Vector2d(x(rng), y(rng)), r(rng), 0.0, 6.0};
    if (fits(c)) out.push_back(c);
  }
  return out;
}

class CylinderFieldTest : public ::testing::TestWithParam<int> {};

TEST_P(CylinderFieldTest, SingleUavCrossesWithoutCollision) {
  const AnalyticDistanceField field(cylinder_field(40 + GetParam()), {ground()});
  const Eigen::Vector3d start(0, 0, kAltitude), goal(24, 0, kAltitude);
  const LineReference reference(start, goal, 2.0, 1.0);
  std::vector<ScenarioAgent> agents(1);
  agents[0].id = 1;
  agents[0].planner = std::make_unique<LocalPlanner>(default_params(), FormationSpec{});
  agents[0].reference = &reference;
  const auto log = run_scenario(agents, &field, reference.end_time() + 3.0);

  double min_clearance = 1e9;
  for (const auto& p : log.positions[0]) {
    min_clearance = std::min(min_clearance, field.query(p).distance);
  }
  EXPECT_GE(min_clearance, kUavRadius) << "collision with a cylinder";
  EXPECT_EQ(log.invalid, 0);
  EXPECT_LT((log.positions[0].back() - goal).norm(), 0.3) << "did not reach the goal";
  RecordProperty("min_clearance_m", std::to_string(min_clearance));
  RecordProperty("fallbacks", log.fallbacks);
  std::cout << "seed " << GetParam() << ": min clearance " << min_clearance << " m, "
            << log.fallbacks << " fallbacks of " << log.replans << " replans\n";
}

INSTANTIATE_TEST_SUITE_P(Seeds, CylinderFieldTest, ::testing::Range(0, 3));

// The same crossing with the obstacles known only through the perception
// ESDF (0.1 m voxels, trilinear), the way the agent's planner sees them;
// clearance is measured against the true geometry.
TEST(CylinderFieldEsdf, SingleUavCrossesWithoutCollision) {
  const AnalyticDistanceField truth(cylinder_field(40), {ground()});
  perception::WindowGeometry geometry(0.1, Eigen::Vector3i(300, 120, 40));
  geometry.set_origin(Eigen::Vector3i(-20, -60, -5));
  perception::Esdf esdf(geometry, false, 2.0);
  for (int ix = 0; ix < geometry.size().x(); ++ix) {
    for (int iy = 0; iy < geometry.size().y(); ++iy) {
      for (int iz = 0; iz < geometry.size().z(); ++iz) {
        const Eigen::Vector3i g = geometry.origin() + Eigen::Vector3i(ix, iy, iz);
        if (truth.query(geometry.voxel_center(g)).distance < 0.0) {
          esdf.set_occupied(geometry.index(g), true);
        }
      }
    }
  }
  esdf.update();
  const EsdfDistanceField field(esdf);
  const Eigen::Vector3d start(0, 0, kAltitude), goal(24, 0, kAltitude);
  const LineReference reference(start, goal, 2.0, 1.0);
  std::vector<ScenarioAgent> agents(1);
  agents[0].id = 1;
  agents[0].planner = std::make_unique<LocalPlanner>(default_params(), FormationSpec{});
  agents[0].reference = &reference;
  const auto log = run_scenario(agents, &field, reference.end_time() + 3.0);
  double min_clearance = 1e9;
  for (const auto& p : log.positions[0]) {
    min_clearance = std::min(min_clearance, truth.query(p).distance);
  }
  EXPECT_GE(min_clearance, kUavRadius);
  EXPECT_LT((log.positions[0].back() - goal).norm(), 0.3);
  std::cout << "esdf: min clearance " << min_clearance << " m, " << log.fallbacks
            << " fallbacks of " << log.replans << " replans\n";
}

TEST(HeadOnSwap, TwoUavsKeepDistanceAndSwap) {
  // A small lateral offset breaks the mirror symmetry (a perfectly aligned
  // head-on pair only has a repulsion along the line between them).
  const Eigen::Vector3d a_start(0, 0.05, kAltitude), a_goal(12, 0.05, kAltitude);
  const Eigen::Vector3d b_start(12, -0.05, kAltitude), b_goal(0, -0.05, kAltitude);
  const LineReference a_ref(a_start, a_goal, 2.0, 1.0), b_ref(b_start, b_goal, 2.0, 1.0);
  std::vector<ScenarioAgent> agents(2);
  agents[0].id = 1;
  agents[0].reference = &a_ref;
  agents[1].id = 2;
  agents[1].reference = &b_ref;
  for (auto& a : agents)
    a.planner = std::make_unique<LocalPlanner>(default_params(), FormationSpec{});
  const auto log = run_scenario(agents, nullptr, a_ref.end_time() + 4.0);
  double min_distance = 1e9;
  for (std::size_t k = 0; k < log.times.size(); ++k) {
    min_distance = std::min(min_distance, (log.positions[0][k] - log.positions[1][k]).norm());
  }
  EXPECT_GE(min_distance, 0.6);
  EXPECT_LT((log.positions[0].back() - a_goal).norm(), 0.3);
  EXPECT_LT((log.positions[1].back() - b_goal).norm(), 0.3);
  std::cout << "head-on: min centre distance " << min_distance << " m, " << log.fallbacks
            << " fallbacks\n";
}

TEST(FormationGap, SquareDeformsThroughGapAndRecovers) {
  // 5 UAVs: central UAV 1 and a 4 m square (d0 = 2.83 m), DESIGN.md.
  Eigen::Matrix3Xd offsets(3, 5);
  offsets << 0, 2, -2, -2, 2,  //
      0, 2, 2, -2, -2,         //
      0, 0, 0, 0, 0;
  const std::vector<std::uint16_t> ids{1, 2, 3, 4, 5};
  // A wall across the path at x in [14, 15] with a 3.2 m gap (|y| < 1.6):
  // narrower than the 4 m formation (4.6 m with the UAV radius).
  const double wall_end_x = 15.0;
  const AnalyticDistanceField field(
      {}, {{Eigen::Vector3d(14, 1.6, 0), Eigen::Vector3d(wall_end_x, 12, 8)},
           {Eigen::Vector3d(14, -12, 0), Eigen::Vector3d(wall_end_x, -1.6, 8)},
           ground()});
  const LineReference central(Eigen::Vector3d(0, 0, kAltitude), Eigen::Vector3d(32, 0, kAltitude),
                              2.0, 1.0);
  std::vector<std::unique_ptr<OffsetReference>> refs;
  std::vector<ScenarioAgent> agents(5);
  for (int i = 0; i < 5; ++i) {
    refs.push_back(std::make_unique<OffsetReference>(central, offsets.col(i)));
    agents[i].id = ids[i];
    agents[i].reference = refs.back().get();
    agents[i].planner =
        std::make_unique<LocalPlanner>(default_params(), FormationSpec{ids[i], ids, offsets});
  }
  const auto log = run_scenario(agents, &field, central.end_time() + 2.0);

  const double d0 = offsets.col(1).norm();
  double min_clearance = 1e9, min_peer = 1e9, max_deviation_in_gap = 0.0;
  double exit_time = -1.0;
  for (std::size_t k = 0; k < log.times.size(); ++k) {
    bool all_past = true;
    for (int i = 0; i < 5; ++i) {
      const Eigen::Vector3d& p = log.positions[i][k];
      min_clearance = std::min(min_clearance, field.query(p).distance);
      all_past = all_past && p.x() > wall_end_x + 1.0;
      for (int j = i + 1; j < 5; ++j) {
        min_peer = std::min(min_peer, (p - log.positions[j][k]).norm());
      }
      if (i > 0) {
        const double e = std::abs((p - log.positions[0][k]).norm() - d0);
        if (exit_time < 0.0) max_deviation_in_gap = std::max(max_deviation_in_gap, e);
      }
    }
    if (all_past && exit_time < 0.0) exit_time = log.times[k];
  }
  ASSERT_GT(exit_time, 0.0) << "the formation never passed the gap";
  // Deformation happened (the square cannot pass undeformed) ...
  EXPECT_GT(max_deviation_in_gap, 0.2);
  // ... and recovered: deviation under 0.2 m from 3 s after the exit to the end.
  double max_deviation_after = 0.0;
  for (std::size_t k = 0; k < log.times.size(); ++k) {
    if (log.times[k] < exit_time + 3.0) continue;
    for (int i = 1; i < 5; ++i) {
      max_deviation_after = std::max(
          max_deviation_after, std::abs((log.positions[i][k] - log.positions[0][k]).norm() - d0));
    }
  }
  EXPECT_LT(max_deviation_after, 0.2);
  EXPECT_GE(min_clearance, kUavRadius);
  EXPECT_GE(min_peer, 2 * kUavRadius);
  std::cout << "gap: exit at " << exit_time << " s, max deviation in gap " << max_deviation_in_gap
            << " m, after +3 s " << max_deviation_after << " m, min clearance " << min_clearance
            << " m, min peer distance " << min_peer << " m, " << log.fallbacks << " fallbacks of "
            << log.replans << "\n";
}

}  // namespace
}  // namespace swarm::planner
