#include "swarm/eval/run_scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "swarm/common/config.hpp"

namespace swarm::eval {
namespace {

void make_absolute(YAML::Node node, const std::string& key, const std::filesystem::path& base) {
  if (!node || !node.IsMap() || !node[key] || !node[key].IsScalar()) return;
  std::filesystem::path p(node[key].as<std::string>());
  if (p.is_relative()) node[key] = (base / p).lexically_normal().string();
}

}  // namespace

void write_run_scenario(const std::string& source_scenario, const std::string& world_file,
                        unsigned seed, const std::string& out_path, std::optional<bool> map_share) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(source_scenario);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_scenario + ": " + e.what());
  }
  if (!root.IsMap()) throw ConfigError(source_scenario + ": the top level must be a mapping");
  const std::filesystem::path base = std::filesystem::absolute(source_scenario).parent_path();
  make_absolute(root, "world", base);
  make_absolute(root, "vehicle", base);
  make_absolute(root["mission"], "poi_file", base);
  if (root["mission"]) make_absolute(root["mission"]["fleet"], "file", base);
  make_absolute(root["evaluation"], "world_generator", base);
  if (!world_file.empty()) root["world"] = std::filesystem::absolute(world_file).string();
  root["simworld"]["simulation"]["seed"] = seed;
  if (map_share) root["agent"]["map_share"]["enabled"] = *map_share;
  YAML::Emitter out;
  out << root;
  std::ofstream file(out_path);
  file << "# Per-run copy of " << std::filesystem::absolute(source_scenario).string()
       << " written by swarm-eval (seed " << seed << ")\n"
       << out.c_str() << "\n";
  if (!file) throw ConfigError(out_path + ": cannot write the run's scenario");
}

}  // namespace swarm::eval
