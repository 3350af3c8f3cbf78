// swarm-worldgen: writes a seeded forest world (see forest_generator.hpp).
//
//   swarm-worldgen --config config/worlds/paper_forest.gen.yaml
//                  --output config/worlds/paper_forest.yaml
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "swarm/simworld/forest_generator.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Seeded forest world generator (world YAML for simworld)"};
  std::string config_path;
  std::string output_path;
  std::optional<unsigned> seed;
  app.add_option("--config", config_path, "generator parameters (YAML)")->required();
  app.add_option("--output", output_path, "world file to write; '-' for standard output")
      ->required();
  app.add_option("--seed", seed, "override the seed of the parameter file");
  CLI11_PARSE(app, argc, argv);

  try {
    swarm::simworld::ForestParams params = swarm::simworld::ForestParams::load_file(config_path);
    if (seed) params.seed = *seed;
    const swarm::world::WorldSpec world = swarm::simworld::generate_forest(params);
    const std::string text = world.to_yaml(swarm::simworld::forest_file_header(
        params, std::filesystem::path(config_path).filename().string()));
    if (output_path == "-") {
      std::cout << text;
    } else {
      std::ofstream out(output_path);
      out << text;
      if (!out) {
        std::cerr << "swarm-worldgen: cannot write " << output_path << "\n";
        return 1;
      }
    }
    std::cerr << "swarm-worldgen: " << world.cylinders.size() << " cylinders, seed " << params.seed
              << (output_path == "-" ? std::string() : " -> " + output_path) << "\n";
  } catch (const swarm::ConfigError& e) {
    std::cerr << "swarm-worldgen: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
