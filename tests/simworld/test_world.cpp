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
  const WorldSpec world = generate_forest(params);
  const std::string text = world.to_yaml(forest_file_header(params, "paper_forest.gen.yaml"));
  EXPECT_EQ(text, read_text(kWorlds + "paper_forest.yaml"))
      << "regenerate with: swarm-worldgen --config config/worlds/paper_forest.gen.yaml "
         "--output config/worlds/paper_forest.yaml";
  ForestParams other = params;
  other.seed += 1;
  EXPECT_NE(generate_forest(other).to_yaml(), world.to_yaml());
}

TEST(PaperWorld, SatisfiesCountRadiusGapAndKeepOutConstraints) {
  const WorldSpec world = WorldSpec::load_file(kWorlds + "paper_forest.yaml");
  const double uav_radius = 0.3;  // m, paper
  ASSERT_EQ(world.cylinders.size(), 110u);
  EXPECT_TRUE(world.boxes.empty());
  double smallest_gap = 1e9;
  for (std::size_t i = 0; i < world.cylinders.size(); ++i) {
    const Cylinder& a = world.cylinders[i];
    EXPECT_GE(a.radius, 0.5);
    EXPECT_LE(a.radius, 0.8);
    EXPECT_GE(a.x - a.radius, 0.0);
    EXPECT_LE(a.x + a.radius, 60.0);
    EXPECT_GE(a.y - a.radius, 0.0);
    EXPECT_LE(a.y + a.radius, 25.0);
    for (std::size_t j = i + 1; j < world.cylinders.size(); ++j) {
      const Cylinder& b = world.cylinders[j];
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
  for (const KeepOutDisc& disc : world.keep_out) {
    for (const Cylinder& c : world.cylinders) {
      EXPECT_GE(std::hypot(c.x - disc.x, c.y - disc.y), disc.radius + c.radius)
          << disc.label << " contains a cylinder at (" << c.x << ", " << c.y << ")";
    }
  }
}

TEST(WorldSpec, YamlRoundTripAndEmptyWorld) {
  WorldSpec w;
  w.name = "mixed";
  w.ground_height_m = -1.0;
  w.bounds_min = {-20, -20, -1};
  w.bounds_max = {20, 20, 10};
  w.home = {1.0 / 3.0, 0.0, -1.0};
  w.cylinders.push_back({2.0, 3.0, 0.5, -1.0, 4.0});
  w.cylinders.push_back({-2.0, 3.0, 0.7, 2.0, 1.5});  // floating
  w.boxes.push_back({{1, 1, -1}, {2, 3, 0.1}});
  w.keep_out.push_back({"home", 0.0, 0.0, 2.0});
  WorldSpec read;
  read.load(ConfigNode::from_string(w.to_yaml({"test"}), "roundtrip.yaml"));
  EXPECT_EQ(read.to_yaml({"test"}), w.to_yaml({"test"}));
  EXPECT_EQ(read.home.x(), 1.0 / 3.0);
  ASSERT_EQ(read.cylinders.size(), 2u);
  EXPECT_EQ(read.cylinders[0].base_z, -1.0);  // defaults to the ground
  EXPECT_EQ(read.cylinders[1].base_z, 2.0);

  const WorldSpec empty = WorldSpec::load_file(kWorlds + "empty.yaml");
  EXPECT_EQ(empty.obstacle_count(), 0);
}

TEST(WorldSpec, ErrorsNameTheFileAndKey) {
  auto message = [](const std::string& text) {
    try {
      WorldSpec w;
      w.load(ConfigNode::from_string(text, "bad_world.yaml"));
      w.validate();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("cylinders:\n  - {x: 1, y: 2, radius: -0.5, height: 3}\n")
                .find("cylinders[0].radius"),
            std::string::npos);
  EXPECT_NE(
      message("cylinders:\n  - {x: 1, y: 2, radius: 0.5, hieght: 3}\n").find("bad_world.yaml"),
      std::string::npos);
  EXPECT_NE(message("boxes:\n  - {min: [0, 0, 0], max: [1, -1, 1]}\n").find("boxes[0].max"),
            std::string::npos);
  EXPECT_NE(message("home: [1000, 0, 0]\n").find("outside"), std::string::npos);
  EXPECT_NE(message("colour: red\n").find("colour"), std::string::npos);
  EXPECT_THROW(WorldSpec::load_file(kWorlds + "does_not_exist.yaml"), ConfigError);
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
