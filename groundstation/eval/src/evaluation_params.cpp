#include "swarm/eval/evaluation_params.hpp"

#include <filesystem>

namespace swarm::eval {

EvaluationParams EvaluationParams::from_scenario(const Scenario& scenario) {
  EvaluationParams p;
  const ConfigNode node = scenario.section("evaluation");
  std::string generator;
  node.read("world_generator", generator);
  node.read("vary_world", p.vary_world);
  node.read("footprint_radius_m", p.footprint_radius_m, Bounds<double>{0.05, 100.0});
  node.read("raster_resolution_m", p.raster_resolution_m, Bounds<double>{0.01, 10.0});
  node.read("snapshot_period_s", p.snapshot_period_s, Bounds<double>{0.5, 3600.0});
  node.read("wall_per_sim_s", p.wall_per_sim_s, Bounds<double>{0.1, 1000.0});
  node.read("startup_allowance_s", p.startup_allowance_s, Bounds<double>{1.0, 36000.0});
  node.reject_unknown_keys();
  if (!generator.empty()) {
    p.world_generator = scenario.resolve(generator);
    if (!std::filesystem::exists(p.world_generator)) {
      node.fail("world_generator", "names a missing file: " + p.world_generator);
    }
  } else {
    std::filesystem::path world(scenario.world_file());
    const std::filesystem::path sibling =
        world.parent_path() / (world.stem().string() + ".gen.yaml");
    if (std::filesystem::exists(sibling)) p.world_generator = sibling.string();
  }
  if (!p.vary_world) p.world_generator.clear();
  // Only this key of the simworld section matters here; simworld checks the rest.
  scenario.section("simworld").read("max_duration_s", p.max_duration_s, Bounds<double>{1.0, 1.0e6});
  return p;
}

}  // namespace swarm::eval
