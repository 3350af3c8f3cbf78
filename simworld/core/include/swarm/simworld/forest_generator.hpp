// Seeded generator of forest worlds: vertical cylinders placed uniformly at
// random in a rectangle, kept apart so that a UAV can pass between any two
// and kept out of discs around home and the points of interest.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"
#include "swarm/world/world_spec.hpp"

namespace swarm::simworld {

struct ForestParams {
  std::string name = "forest";
  unsigned seed = 1;
  std::vector<double> area_min{0.0, 0.0};    // m, [x, y] corner of the forest rectangle
  std::vector<double> area_max{60.0, 25.0};  // m, [x, y] (paper: 60 m x 25 m)
  int cylinder_count = 110;                  // paper: 110 cylinders
  double radius_min_m = 0.5;                 // m, paper: 0.5-0.8 m
  double radius_max_m = 0.8;                 // m
  double height_m = 8.0;                     // m, taller than any flight altitude
  double uav_radius_m = 0.3;                 // m, paper's UAV radius
  // Minimum free gap between two cylinder surfaces; must let a UAV of
  // uav_radius_m through (>= its diameter).
  double min_gap_m = 0.8;                 // m = 0.6 m UAV diameter + 0.2 m margin
  Eigen::Vector3d home{-3.0, 12.5, 0.0};  // m
  double home_keep_out_radius_m = 5.0;    // m, room for the formation at take-off
  // Keep-out discs of the points of interest (label, x, y, radius).
  std::vector<world::KeepOutDisc> poi_keep_out;
  double bounds_margin_m = 10.0;  // m, world bounds = area (and home) grown by this
  double ceiling_m = 20.0;        // m, top of the world bounds
  // Coordinates are rounded to this grid before constraints are checked, so
  // the shipped text satisfies them exactly as read back.
  double coordinate_resolution_m = 1e-4;  // m
  int max_attempts = 1000000;             // random placements tried before giving up

  void load(const ConfigNode& node);
  void validate() const;
  static ForestParams load_file(const std::string& path);
};

// Generates the forest; throws ConfigError if the cylinders do not fit
// within max_attempts placements.
world::WorldSpec generate_forest(const ForestParams& params);

// Comment lines heading a generated world file: what made it and how to
// regenerate it (`config_name`: the generator file's name).
std::vector<std::string> forest_file_header(const ForestParams& params,
                                            const std::string& config_name);

// Smallest surface-to-surface gap between two cylinders (negative: overlap).
double cylinder_gap(const world::Cylinder& a, const world::Cylinder& b);

}  // namespace swarm::simworld
