// Settings of the evaluation, from the scenario's optional `evaluation`
// section (every key optional; defaults below):
//
//   evaluation:
//     world_generator: ../worlds/paper_forest.gen.yaml  # swarm-worldgen config
//     vary_world: true          # false: every run flies the scenario's world
//     footprint_radius_m: 2.0   # sensor footprint disc of the coverage raster
//     raster_resolution_m: 0.1  # coverage raster cell
//     snapshot_period_s: 10.0   # formation snapshots in the map figure
//     wall_per_sim_s: 6.0       # wall seconds allowed per simulated second
//     startup_allowance_s: 300  # wall seconds on top (start-up, planning)
//
// Without `world_generator`, a generator config named like the world file
// with `.gen.yaml` (config/worlds/paper_forest.yaml ->
// paper_forest.gen.yaml) is used when it exists, so paper.yaml needs no
// evaluation section. Each run k regenerates the world with seed seed0 + k.
#pragma once

#include <string>

#include "swarm/common/config.hpp"
#include "swarm/common/scenario.hpp"

namespace swarm::eval {

struct EvaluationParams {
  std::string world_generator;  // absolute path; empty: the world is not varied
  bool vary_world = true;
  // m: a nadir camera with a 90 deg field of view at the 2 m cruise
  // altitude of the default scenario sees a disc of radius 2 m (tan 45 deg x 2 m).
  double footprint_radius_m = 2.0;
  double raster_resolution_m = 0.1;  // m, 1/20 of the footprint diameter
  double snapshot_period_s = 10.0;   // s simulated between formation snapshots
  // s wall per s simulated: lockstep runs here at 1-4x real time; a run
  // slower than 1/6 real time is treated as hung.
  double wall_per_sim_s = 6.0;
  // s wall: process start-up, agents joining, the ground station's TSP.
  double startup_allowance_s = 300.0;
  // s simulated: the scenario's simworld.max_duration_s (read, not owned).
  double max_duration_s = 300.0;

  // The `evaluation` section of `scenario` plus simworld.max_duration_s;
  // throws ConfigError naming the key.
  static EvaluationParams from_scenario(const Scenario& scenario);
  // s wall after which a run is killed.
  double run_timeout_s() const { return startup_allowance_s + wall_per_sim_s * max_duration_s; }
};

}  // namespace swarm::eval
