// The static world: ground plane, bounds, obstacles, home, keep-out discs.
//
// World YAML (all keys but `cylinders`/`boxes`/`keep_out` entries optional):
//   name: paper_forest
//   ground_height_m: 0.0
//   bounds: {min: [x, y, z], max: [x, y, z]}   # m, ENU
//   home: [x, y, z]                            # m
//   cylinders:                                 # vertical, solid
//     - {x: 1.0, y: 2.0, radius: 0.6, height: 8.0}   # base_z defaults to the ground
//   boxes:                                     # axis-aligned, solid
//     - {min: [x, y, z], max: [x, y, z]}
//   keep_out:                                  # discs kept free of obstacles
//     - {label: home, x: 0.0, y: 0.0, radius: 5.0}
// Obstacles are indexed cylinders first, then boxes (SimEvent::obstacle_index).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"

namespace swarm::world {

struct Cylinder {
  double x = 0.0;       // m, axis position
  double y = 0.0;       // m
  double radius = 0.5;  // m
  double base_z = 0.0;  // m, bottom face
  double height = 1.0;  // m, top face at base_z + height
  double top_z() const { return base_z + height; }
};

struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d max = Eigen::Vector3d::Ones();  // m
};

struct KeepOutDisc {
  std::string label;
  double x = 0.0;       // m
  double y = 0.0;       // m
  double radius = 1.0;  // m
};

struct WorldSpec {
  std::string name = "unnamed";
  double ground_height_m = 0.0;                    // m, z of the ground plane
  Eigen::Vector3d bounds_min{-50.0, -50.0, 0.0};   // m
  Eigen::Vector3d bounds_max{50.0, 50.0, 30.0};    // m
  Eigen::Vector3d home = Eigen::Vector3d::Zero();  // m
  std::vector<Cylinder> cylinders;
  std::vector<Box> boxes;
  std::vector<KeepOutDisc> keep_out;

  int obstacle_count() const { return static_cast<int>(cylinders.size() + boxes.size()); }

  // Reads the format above; throws ConfigError naming file and key.
  void load(const ConfigNode& node);
  // Cross-field checks (bounds ordered, home inside, box min < max).
  void validate() const;
  static WorldSpec load_file(const std::string& path);
  // Canonical YAML text of this world (numbers in shortest round-trip form);
  // `header_comment` lines are written first, each prefixed with "# ".
  std::string to_yaml(const std::vector<std::string>& header_comment = {}) const;
};

}  // namespace swarm::world
