// The explored-area map: what one UAV has seen over the whole mission, as an
// OctoMap OcTree (Hornung et al., Autonomous Robots 2013) at a coarser
// resolution than the local ESDF window. Each agent writes it as a .bt file at
// mission end; the ground station merges the swarm's files into one map of
// the area (merge.hpp): the paper's "collective perception".
//
// Fed from the same depth frames as the local map, as world-frame surface
// points (swarm::perception::backproject_to_world) and the sensor origin.
#pragma once

#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"

namespace swarm::exploredmap {

struct ExploredMapParams {
  double resolution_m = 0.4;        // leaf size [m]; 4x the local map's 0.1 m
  double max_range_m = 8.0;         // rays are cut here: free up to it, no hit [m]
  double prob_hit = 0.7;            // OctoMap default sensor model [-]
  double prob_miss = 0.4;           // [-]
  double clamp_min = 0.1192;        // OctoMap default clamping thresholds [-]
  double clamp_max = 0.971;         // [-]
  double occupied_threshold = 0.5;  // [-]
  // Every n-th pixel row/column the agent passes in (backproject_to_world
  // stride): at 0.4 m leaves a 160x120 frame is dense enough at stride 4.
  int pixel_stride = 4;
  // Simulated time between two inserted scans [s]. The map is built for the
  // whole mission at 0.4 m leaves: at the paper's 1-2 m/s consecutive 15 Hz
  // frames see the same leaves, so 5 Hz keeps the coverage at a third of
  // the cost (OctoMap's ray insertion was a sixth of an agent's CPU at 15 Hz).
  // 0 inserts every frame.
  double scan_period_s = 0.2;

  void load(const ConfigNode& node);
  void validate() const;
};

class ExploredMap {
 public:
  explicit ExploredMap(const ExploredMapParams& params);

  // Whether a scan stamped `stamp_s` (simulated time) is due: the first one
  // always, later ones once scan_period_s after the last inserted one.
  bool scan_due(double stamp_s) const;

  // Starts the next scan period at `stamp_s` (simulated time, s): call it
  // for each scan that is inserted, or queued for insertion
  // (BackgroundInserter), because it was due.
  void mark_scanned(double stamp_s) { last_scan_stamp_s_ = stamp_s; }

  // Integrates one scan: free space along each ray from `sensor_origin` to its
  // endpoint (world frame, metres), a hit at the endpoint if within max range.
  void insert_scan(const Eigen::Vector3d& sensor_origin,
                   const std::vector<Eigen::Vector3d>& endpoints);

  // true/false for an observed occupied/free leaf, nullopt if never observed.
  std::optional<bool> occupied(const Eigen::Vector3d& p) const;

  // Writes the maximum-likelihood map as an OctoMap .bt file; false (and a
  // message in `error`) on I/O failure. The live map keeps its probabilities.
  bool write_binary(const std::string& path, std::string* error = nullptr) const;

  const octomap::OcTree& tree() const { return *tree_; }
  const ExploredMapParams& params() const { return params_; }

 private:
  ExploredMapParams params_;
  std::unique_ptr<octomap::OcTree> tree_;
  std::optional<double> last_scan_stamp_s_;
};

// Applies the probability parameters of `params` to an OcTree.
void apply_sensor_model(const ExploredMapParams& params, octomap::OcTree& tree);

// Reads a .bt file; throws std::runtime_error naming the file if it cannot.
std::unique_ptr<octomap::OcTree> read_explored_map(const std::string& path);

// Writes `tree` (its maximum-likelihood form) as a .bt file; false, and a
// message naming the file in `error`, on I/O failure.
bool write_explored_map(const octomap::OcTree& tree, const std::string& path,
                        std::string* error = nullptr);

}  // namespace swarm::exploredmap
