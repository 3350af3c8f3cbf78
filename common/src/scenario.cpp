#include "swarm/common/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <utility>

namespace swarm {
namespace {

// Top-level keys of a scenario file; each process reads its own section and
// ignores the others, but a key outside this list is a typo.
const char* const kSections[] = {"simworld",   "agent",   "groundstation", "mission",
                                 "perception", "planner", "evaluation"};

// Largest swarm the message bounds allow (idl/common.idl MAX_UAVS).
constexpr int kMaxSwarmSize = 64;

}  // namespace

void SwarmSpec::load(const ConfigNode& node) {
  node.read("count", count, Bounds<int>{1, kMaxSwarmSize});
  int central = central_id;
  node.read("central_id", central, Bounds<int>{1, kMaxSwarmSize});
  central_id = static_cast<uint16_t>(central);
  node.read("spawn_radius_m", spawn_radius_m, Bounds<double>{0.5, 1000.0});
  node.read("min_spawn_spacing_m", min_spawn_spacing_m, Bounds<double>{0.5, 100.0});
  if (node.has("spawn_start_angle_rad")) {
    double a = 0.0;
    node.read("spawn_start_angle_rad", a, Bounds<double>{-10.0, 10.0});
    spawn_start_angle_rad = a;
  }
  node.reject_unknown_keys();
  if (central_id > count) node.fail("central_id", "must be one of the ids 1..count");
}

std::vector<uint16_t> SwarmSpec::ids() const {
  std::vector<uint16_t> out;
  for (int i = 1; i <= count; ++i) out.push_back(static_cast<uint16_t>(i));
  return out;
}

std::vector<SpawnPose> ring_spawn_layout(const SwarmSpec& spec, const Eigen::Vector3d& home,
                                         const std::map<uint16_t, Eigen::Vector3d>& slot_offsets) {
  const int ring = spec.count - 1;
  // Chord between neighbours on a ring of radius r is 2 r sin(pi / ring).
  double radius = spec.spawn_radius_m;
  if (ring >= 2) {
    radius = std::max(radius, spec.min_spawn_spacing_m / (2.0 * std::sin(std::numbers::pi / ring)));
  }
  // Ring members in ring order, each with the angle of its slot in [0, 2 pi).
  std::vector<std::pair<double, uint16_t>> members;
  for (uint16_t id : spec.ids()) {
    if (id == spec.central_id) continue;
    double angle = 0.0;
    if (!slot_offsets.empty()) {
      const auto slot = slot_offsets.find(id);
      if (slot == slot_offsets.end()) {
        throw ConfigError("spawn layout: UAV " + std::to_string(id) + " has no formation slot");
      }
      angle = std::atan2(slot->second.y(), slot->second.x());
      if (angle < 0.0) angle += 2.0 * std::numbers::pi;
    }
    members.emplace_back(angle, id);
  }
  std::stable_sort(members.begin(), members.end());  // ids ascending within equal angles
  double start = std::numbers::pi / std::max(ring, 1);
  if (!slot_offsets.empty() && !members.empty()) start = members.front().first;
  start = spec.spawn_start_angle_rad.value_or(start);

  std::vector<SpawnPose> out;
  for (uint16_t id : spec.ids()) {
    if (id == spec.central_id) out.push_back({id, home, 0.0});
  }
  for (std::size_t k = 0; k < members.size(); ++k) {
    const double a = start + 2.0 * std::numbers::pi * static_cast<double>(k) / std::max(ring, 1);
    out.push_back({members[k].second,
                   home + Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), 0.0), 0.0});
  }
  std::sort(out.begin(), out.end(),
            [](const SpawnPose& l, const SpawnPose& r) { return l.uav_id < r.uav_id; });
  return out;
}

Scenario Scenario::load(const std::string& path, std::optional<int> agent_count) {
  Scenario s(ConfigNode::load_file(path));
  s.path_ = std::filesystem::absolute(path).string();
  const ConfigNode& r = s.root_;
  s.name_ = std::filesystem::path(path).stem().string();
  r.read("name", s.name_);
  std::string description;
  r.read("description", description);
  std::string world;
  std::string vehicle;
  r.require("world", world);
  r.require("vehicle", vehicle);
  s.world_file_ = s.resolve(world);
  s.vehicle_file_ = s.resolve(vehicle);
  if (!std::filesystem::exists(s.world_file_))
    r.fail("world", "names a missing file: " + s.world_file_);
  if (!std::filesystem::exists(s.vehicle_file_)) {
    r.fail("vehicle", "names a missing file: " + s.vehicle_file_);
  }
  if (auto sw = r.optional_child("swarm")) s.swarm_.load(*sw);
  // Only `home` is read here; simworld validates the whole world file.
  ConfigNode::load_file(s.world_file_).read("home", s.home_, Bounds<double>{-1.0e4, 1.0e4});
  if (agent_count) {
    if (*agent_count < 1 || *agent_count > kMaxSwarmSize) {
      throw ConfigError("--agents must be in [1, " + std::to_string(kMaxSwarmSize) + "], got " +
                        std::to_string(*agent_count));
    }
    s.swarm_.count = *agent_count;
    if (s.swarm_.central_id > s.swarm_.count) s.swarm_.central_id = 1;
  }
  for (const char* section : kSections) r.has(section);  // known, read by their processes
  r.reject_unknown_keys();
  return s;
}

ConfigNode Scenario::section(const std::string& name) const {
  auto c = root_.optional_child(name);
  return c ? *c : ConfigNode::from_string("{}", root_.file() + " (section " + name + ")");
}

std::string Scenario::resolve(const std::string& relative) const {
  std::filesystem::path p(relative);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(path_).parent_path() / p).lexically_normal().string();
}

}  // namespace swarm
