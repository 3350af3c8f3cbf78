// Scenario files and the spawn rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "swarm/common/scenario.hpp"

namespace swarm {
namespace {

std::string source_dir() { return SWARM_SOURCE_DIR; }

TEST(Scenario, DefaultScenarioLoads) {
  const Scenario s = Scenario::load(source_dir() + "/config/scenarios/default.yaml");
  EXPECT_EQ(s.name(), "default");
  EXPECT_EQ(s.swarm().count, 5);
  EXPECT_EQ(s.swarm().central_id, 1);
  EXPECT_TRUE(std::filesystem::exists(s.world_file())) << s.world_file();
  EXPECT_TRUE(std::filesystem::exists(s.vehicle_file())) << s.vehicle_file();
}

TEST(Scenario, AgentCountOverride) {
  const Scenario s = Scenario::load(source_dir() + "/config/scenarios/default.yaml", 9);
  EXPECT_EQ(s.swarm().count, 9);
  EXPECT_EQ(s.swarm().ids().size(), 9u);
  EXPECT_THROW(Scenario::load(source_dir() + "/config/scenarios/default.yaml", 0), ConfigError);
}

TEST(Scenario, UnknownTopLevelKeyAndMissingFileAreErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "swarm_scenario_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "bad.yaml")
        << "world: " << source_dir() << "/config/worlds/empty.yaml\nvehicle: " << source_dir()
        << "/config/vehicles/hummingbird.yaml\nsimwrold: {}\n";
  }
  try {
    Scenario::load((dir / "bad.yaml").string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'simwrold'"), std::string::npos) << e.what();
  }
  { std::ofstream(dir / "missing.yaml") << "world: nowhere.yaml\nvehicle: nowhere.yaml\n"; }
  try {
    Scenario::load((dir / "missing.yaml").string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("missing file"), std::string::npos) << e.what();
  }
}

TEST(SpawnLayout, FiveUavsFormThePapersSquare) {
  SwarmSpec spec;  // 5 UAVs, radius 2.83 m, first at 45 deg
  const Eigen::Vector3d home(1, 2, 0);
  const auto spawns = ring_spawn_layout(spec, home);
  ASSERT_EQ(spawns.size(), 5u);
  EXPECT_EQ(spawns[0].uav_id, 1);
  EXPECT_TRUE(spawns[0].position.isApprox(home));
  // The four corners are 4 m apart along the square's edges.
  for (int i = 1; i <= 4; ++i) {
    EXPECT_NEAR((spawns[i].position - home).norm(), 2.83, 1e-9);
    const int next = i % 4 + 1;
    EXPECT_NEAR((spawns[i].position - spawns[next].position).norm(), 2.83 * std::sqrt(2.0), 1e-9);
  }
}

TEST(SpawnLayout, LargeSwarmsKeepTheMinimumSpacing) {
  SwarmSpec spec;
  spec.count = 25;
  const auto spawns = ring_spawn_layout(spec, Eigen::Vector3d::Zero());
  double closest = 1e9;
  for (std::size_t i = 0; i < spawns.size(); ++i) {
    for (std::size_t j = i + 1; j < spawns.size(); ++j) {
      closest = std::min(closest, (spawns[i].position - spawns[j].position).norm());
    }
  }
  EXPECT_GE(closest, spec.min_spawn_spacing_m - 1e-9);
}

TEST(SpawnLayout, RingFollowsTheAngularOrderOfTheSlots) {
  SwarmSpec spec;  // 5 UAVs on a 2.83 m ring
  // Slots at 270, 90, 0 and 180 deg for UAVs 2..5: the ring starts at the
  // first slot angle (0 deg, UAV 4) and goes round in slot order.
  const std::map<uint16_t, Eigen::Vector3d> slots = {
      {1, {0, 0, 0}}, {2, {0, -2, 1}}, {3, {0, 2, -1}}, {4, {2, 0, 0}}, {5, {-2, 0, 0}}};
  const auto spawns = ring_spawn_layout(spec, Eigen::Vector3d::Zero(), slots);
  ASSERT_EQ(spawns.size(), 5u);
  for (const SpawnPose& p : spawns) {
    if (p.uav_id == 1) {
      EXPECT_TRUE(p.position.isZero());
      continue;
    }
    const Eigen::Vector3d& slot = slots.at(p.uav_id);
    EXPECT_NEAR(p.position.norm(), 2.83, 1e-9) << "UAV " << p.uav_id;
    // Same direction as the slot: the normalized horizontal vectors agree.
    EXPECT_LT((p.position.head<2>().normalized() - slot.head<2>().normalized()).norm(), 1e-9)
        << "UAV " << p.uav_id;
  }
}

TEST(SpawnLayout, AMemberWithoutASlotIsAnError) {
  SwarmSpec spec;
  EXPECT_THROW(ring_spawn_layout(spec, Eigen::Vector3d::Zero(), {{1, {0, 0, 0}}, {2, {1, 0, 0}}}),
               ConfigError);
}

}  // namespace
}  // namespace swarm
