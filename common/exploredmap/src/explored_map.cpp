#include "swarm/exploredmap/explored_map.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace swarm::exploredmap {
namespace {

std::string text(double v) { return std::to_string(v); }

}  // namespace

void ExploredMapParams::load(const ConfigNode& node) {
  const Bounds<double> probability{0.001, 0.999};
  node.read("resolution_m", resolution_m, Bounds<double>{0.01, 10.0});
  node.read("max_range_m", max_range_m, Bounds<double>{0.1, 100.0});
  node.read("prob_hit", prob_hit, probability);
  node.read("prob_miss", prob_miss, probability);
  node.read("clamp_min", clamp_min, probability);
  node.read("clamp_max", clamp_max, probability);
  node.read("occupied_threshold", occupied_threshold, probability);
  node.read("pixel_stride", pixel_stride, Bounds<int>{1, 64});
  node.read("scan_period_s", scan_period_s, Bounds<double>{0.0, 10.0});
  node.reject_unknown_keys();
  validate();
}

void ExploredMapParams::validate() const {
  if (!(std::isfinite(scan_period_s) && scan_period_s >= 0.0)) {
    throw ConfigError("explored map: scan_period_s must be a finite number >= 0, got " +
                      text(scan_period_s));
  }
  if (!(prob_miss < 0.5 && 0.5 < prob_hit)) {
    throw ConfigError("explored map: need prob_miss < 0.5 < prob_hit, got " + text(prob_miss) +
                      " and " + text(prob_hit));
  }
  if (!(clamp_min <= prob_miss && prob_hit <= clamp_max)) {
    throw ConfigError("explored map: need clamp_min <= prob_miss and prob_hit <= clamp_max");
  }
  if (!(clamp_min < occupied_threshold && occupied_threshold < clamp_max)) {
    throw ConfigError("explored map: occupied_threshold " + text(occupied_threshold) +
                      " must lie strictly between clamp_min and clamp_max");
  }
}

void apply_sensor_model(const ExploredMapParams& params, octomap::OcTree& tree) {
  tree.setProbHit(params.prob_hit);
  tree.setProbMiss(params.prob_miss);
  tree.setClampingThresMin(params.clamp_min);
  tree.setClampingThresMax(params.clamp_max);
  tree.setOccupancyThres(params.occupied_threshold);
}

ExploredMap::ExploredMap(const ExploredMapParams& params)
    : params_(params), tree_(std::make_unique<octomap::OcTree>(params.resolution_m)) {
  params_.validate();
  apply_sensor_model(params_, *tree_);
}

bool ExploredMap::scan_due(double stamp_s) const {
  // Frame stamps are multiples of the camera period in floating point; the
  // tolerance keeps a period that is a multiple of it from skipping a frame.
  constexpr double kStampTolerance_s = 1e-6;
  return !last_scan_stamp_s_ ||
         stamp_s - *last_scan_stamp_s_ >= params_.scan_period_s - kStampTolerance_s;
}

void ExploredMap::insert_scan(const Eigen::Vector3d& sensor_origin,
                              const std::vector<Eigen::Vector3d>& endpoints) {
  octomap::Pointcloud cloud;
  cloud.reserve(endpoints.size());
  for (const Eigen::Vector3d& p : endpoints) {
    if (!p.allFinite()) continue;
    cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                    static_cast<float>(p.z()));
  }
  const octomap::point3d origin(static_cast<float>(sensor_origin.x()),
                                static_cast<float>(sensor_origin.y()),
                                static_cast<float>(sensor_origin.z()));
  // Discretised insertion updates each leaf once per scan, as the local map does.
  constexpr bool kLazyEval = false;
  constexpr bool kDiscretize = true;
  tree_->insertPointCloud(cloud, origin, params_.max_range_m, kLazyEval, kDiscretize);
}

std::optional<bool> ExploredMap::occupied(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* node = tree_->search(p.x(), p.y(), p.z());
  if (node == nullptr) return std::nullopt;
  return tree_->isNodeOccupied(node);
}

bool ExploredMap::write_binary(const std::string& path, std::string* error) const {
  return write_explored_map(*tree_, path, error);
}

bool write_explored_map(const octomap::OcTree& tree, const std::string& path, std::string* error) {
  std::ofstream out(path, std::ios_base::out | std::ios_base::binary);
  if (!out || !tree.writeBinaryConst(out) || !out.good()) {
    if (error != nullptr) *error = path + ": cannot write the explored map";
    return false;
  }
  return true;
}

std::unique_ptr<octomap::OcTree> read_explored_map(const std::string& path) {
  std::ifstream in(path, std::ios_base::in | std::ios_base::binary);
  if (!in) throw std::runtime_error(path + ": cannot open explored map");
  auto tree = std::make_unique<octomap::OcTree>(0.1);  // resolution comes from the file
  if (!tree->readBinary(in)) throw std::runtime_error(path + ": not a valid OctoMap .bt file");
  return tree;
}

}  // namespace swarm::exploredmap
