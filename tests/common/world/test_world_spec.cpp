// World files: YAML round trip, the shipped empty world, error messages.
#include <gtest/gtest.h>

#include <string>

#include "swarm/world/world_spec.hpp"

namespace swarm::world {
namespace {

const std::string kWorlds = std::string(SWARM_SOURCE_DIR) + "/config/worlds/";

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

}  // namespace
}  // namespace swarm::world
