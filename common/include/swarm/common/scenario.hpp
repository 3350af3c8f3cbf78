// A scenario file bundles everything one mission needs: which world and
// vehicle files, how many UAVs, and one section per process (simworld, agent,
// groundstation). Every process reads the same file and takes its section, so
// the parts of one run can never disagree about the swarm.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"

namespace swarm {

struct SwarmSpec {
  // Number of UAVs; ids are 1..count. DESIGN.md's reference scenario has 5.
  int count = 5;
  // The central UAV of the formation (the paper: UAV 1).
  uint16_t central_id = 1;
  // m, radius of the spawn ring around home on which UAVs other than the
  // central one stand; 2.83 m puts 4 UAVs on the corners of the paper's 4 m
  // square around the central UAV.
  double spawn_radius_m = 2.83;
  // m, least distance between neighbours on the ring; the ring grows for
  // large swarms so that neighbours keep this spacing.
  double min_spawn_spacing_m = 2.0;
  // rad, angle of the first ring position from +x; unset: pi / (count - 1),
  // which puts the ring on the corners of the polygon formation (agent_core
  // formation_shape), e.g. 45 deg for the paper's square.
  std::optional<double> spawn_start_angle_rad;

  void load(const ConfigNode& node);
  std::vector<uint16_t> ids() const;
};

struct SpawnPose {
  uint16_t uav_id;
  Eigen::Vector3d position;  // m, world (z: ground level, the sim adds gear height)
  double yaw;                // rad
};

// The documented spawn rule: central UAV at home, the others evenly on a ring
// around it (SwarmSpec), all facing +x. With `slot_offsets` (UAV id -> its
// formation slot offset, every id but the central's) the ring takes the
// members in the angular order of their slots (ties by id) and starts at the
// first slot's angle unless spawn_start_angle_rad is set: each UAV then
// stands below the side of the formation it flies in, and the straight
// take-off moves to the slots do not cross (a ring in id order sent the two
// layers of a 3D formation across each other: UAV-UAV contact at take-off
// in the 15-UAV scenario). Throws ConfigError if an id has no slot.
std::vector<SpawnPose> ring_spawn_layout(
    const SwarmSpec& spec, const Eigen::Vector3d& home,
    const std::map<uint16_t, Eigen::Vector3d>& slot_offsets = {});

class Scenario {
 public:
  // Loads the scenario file; `agent_count` overrides swarm.count (launcher
  // --agents). Throws ConfigError naming the file and key.
  static Scenario load(const std::string& path, std::optional<int> agent_count = std::nullopt);

  const std::string& path() const { return path_; }
  const std::string& name() const { return name_; }
  // Absolute paths of the referenced files (relative ones are resolved
  // against the scenario file's folder).
  const std::string& world_file() const { return world_file_; }
  const std::string& vehicle_file() const { return vehicle_file_; }
  const SwarmSpec& swarm() const { return swarm_; }
  // The world's home position (key `home` of the world file), where the
  // central UAV starts and the mission begins and ends.
  const Eigen::Vector3d& home() const { return home_; }
  // A process section; an empty mapping when the file has none.
  ConfigNode section(const std::string& name) const;
  std::string resolve(const std::string& relative) const;

 private:
  explicit Scenario(ConfigNode root) : root_(std::move(root)) {}
  ConfigNode root_;
  std::string path_;
  std::string name_;
  std::string world_file_;
  std::string vehicle_file_;
  SwarmSpec swarm_;
  Eigen::Vector3d home_ = Eigen::Vector3d::Zero();
};

}  // namespace swarm
