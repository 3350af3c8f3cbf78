// World files and the seeded forest generator.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "swarm/simworld/forest_generator.hpp"

namespace swarm::simworld {
namespace {

const std::string kWorlds = std::string(SWARM_SOURCE_DIR) + "/config/worlds/";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PaperWorld, RegeneratesFromItsSeedToTheShippedFile) {
  const ForestParams params = ForestParams::load_file(kWorlds + "paper_forest.gen.yaml");
  const world::WorldSpec world = generate_forest(params);
  const std::string text = world.to_yaml(forest_file_header(params, "paper_forest.gen.yaml"));
  EXPECT_EQ(text, read_text(kWorlds + "paper_forest.yaml"))
      << "regenerate with: swarm-worldgen --config config/worlds/paper_forest.gen.yaml "
         "--output config/worlds/paper_forest.yaml";
  ForestParams other = params;
  other.seed += 1;
  EXPECT_NE(generate_forest(other).to_yaml(), world.to_yaml());
}

TEST(PaperWorld, SatisfiesCountRadiusGapAndKeepOutConstraints) {
  const world::WorldSpec world = world::WorldSpec::load_file(kWorlds + "paper_forest.yaml");
  const double uav_radius = 0.3;  // m, paper
  ASSERT_EQ(world.cylinders.size(), 110u);
  EXPECT_TRUE(world.boxes.empty());
  double smallest_gap = 1e9;
  for (std::size_t i = 0; i < world.cylinders.size(); ++i) {
    const world::Cylinder& a = world.cylinders[i];
    EXPECT_GE(a.radius, 0.5);
    EXPECT_LE(a.radius, 0.8);
    EXPECT_GE(a.x - a.radius, 0.0);
    EXPECT_LE(a.x + a.radius, 60.0);
    EXPECT_GE(a.y - a.radius, 0.0);
    EXPECT_LE(a.y + a.radius, 25.0);
    for (std::size_t j = i + 1; j < world.cylinders.size(); ++j) {
      const world::Cylinder& b = world.cylinders[j];
      smallest_gap = std::min(smallest_gap, std::hypot(a.x - b.x, a.y - b.y) - a.radius - b.radius);
    }
  }
  // Any two trunks leave room for the UAV's diameter (the file promises 0.8 m).
  EXPECT_GE(smallest_gap, 2.0 * uav_radius);
  EXPECT_GE(smallest_gap, 0.8 - 1e-12);
  ASSERT_GE(world.keep_out.size(), 2u);
  EXPECT_EQ(world.keep_out.front().label, "home");
  EXPECT_EQ(world.keep_out.front().x, world.home.x());
  EXPECT_EQ(world.keep_out.front().y, world.home.y());
  for (const world::KeepOutDisc& disc : world.keep_out) {
    for (const world::Cylinder& c : world.cylinders) {
      EXPECT_GE(std::hypot(c.x - disc.x, c.y - disc.y), disc.radius + c.radius)
          << disc.label << " contains a cylinder at (" << c.x << ", " << c.y << ")";
    }
  }
}

TEST(ForestGenerator, TooDenseForestsFailClearly) {
  ForestParams p;
  p.area_max = {5.0, 5.0};
  p.cylinder_count = 100;
  p.home = {-50.0, -50.0, 0.0};
  p.max_attempts = 20000;
  EXPECT_THROW(generate_forest(p), ConfigError);
  p.min_gap_m = 0.5;  // narrower than a 0.3 m-radius UAV
  EXPECT_THROW(p.validate(), ConfigError);
}

}  // namespace
}  // namespace swarm::simworld
