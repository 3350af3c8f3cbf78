#include "swarm/perception/perception_params.hpp"

#include <cmath>
#include <string>

#include "swarm/perception/distance_transform_1d.hpp"

namespace swarm::perception {
namespace {

// Upper bound on voxels in the window: ring indices are 32-bit and the map
// keeps about 18 bytes per voxel (occupancy 5, ESDF 13), so 2^26 voxels is
// already ~1.2 GB.
constexpr double kMaxWindowVoxels = 67108864.0;

std::string text(double v) { return std::to_string(v); }

}  // namespace

Eigen::Vector3i WindowParams::size_cells() const {
  return Eigen::Vector3i(static_cast<int>(std::lround(size_m.x() / resolution_m)),
                         static_cast<int>(std::lround(size_m.y() / resolution_m)),
                         static_cast<int>(std::lround(size_m.z() / resolution_m)));
}

void WindowParams::load(const ConfigNode& node) {
  node.read("resolution_m", resolution_m, Bounds<double>{0.01, 2.0});
  node.read("size_m", size_m, Bounds<double>{0.1, 1000.0});
  node.read("recenter_threshold_m", recenter_threshold_m, Bounds<double>{0.0, 500.0});
  node.reject_unknown_keys();
  validate();
}

void WindowParams::validate() const {
  const Eigen::Vector3i cells = size_cells();
  if (cells.minCoeff() < 2) {
    throw ConfigError(
        "perception window: size_m / resolution_m must give at least 2 cells per "
        "axis, got " +
        std::to_string(cells.x()) + " x " + std::to_string(cells.y()) + " x " +
        std::to_string(cells.z()));
  }
  if (cells.maxCoeff() > kMaxLineCells) {
    throw ConfigError("perception window: at most " + std::to_string(kMaxLineCells) +
                      " cells per axis (32-bit squared distances), got " +
                      std::to_string(cells.maxCoeff()));
  }
  const double voxels = double(cells.x()) * cells.y() * cells.z();
  if (voxels > kMaxWindowVoxels) {
    throw ConfigError("perception window: " + text(voxels) + " voxels exceed the limit of " +
                      text(kMaxWindowVoxels));
  }
  const double half_min = 0.5 * cells.minCoeff() * resolution_m;
  if (recenter_threshold_m >= half_min) {
    throw ConfigError("perception window: recenter_threshold_m (" + text(recenter_threshold_m) +
                      ") must be below half the smallest window extent (" + text(half_min) + ")");
  }
}

void IntegrationParams::load(const ConfigNode& node) {
  const Bounds<double> probability{0.001, 0.999};
  node.read("prob_hit", prob_hit, probability);
  node.read("prob_miss", prob_miss, probability);
  node.read("clamp_min", clamp_min, probability);
  node.read("clamp_max", clamp_max, probability);
  node.read("occupied_threshold", occupied_threshold, probability);
  node.read("min_range_m", min_range_m, Bounds<double>{0.0, 100.0});
  node.read("max_range_m", max_range_m, Bounds<double>{0.01, 100.0});
  node.read("pixel_stride", pixel_stride, Bounds<int>{1, 64});
  node.read("invalid_as_max_range", invalid_as_max_range);
  node.read("occlusion_padding_m", occlusion_padding_m, Bounds<double>{0.0, 5.0});
  node.reject_unknown_keys();
  validate();
}

void IntegrationParams::validate() const {
  if (!(prob_hit > 0.5)) throw ConfigError("perception integration: prob_hit must exceed 0.5");
  if (!(prob_miss < 0.5)) throw ConfigError("perception integration: prob_miss must be below 0.5");
  if (!(clamp_min <= prob_miss && prob_hit <= clamp_max)) {
    throw ConfigError(
        "perception integration: need clamp_min <= prob_miss and prob_hit <= "
        "clamp_max, got clamp_min " +
        text(clamp_min) + ", prob_miss " + text(prob_miss) + ", prob_hit " + text(prob_hit) +
        ", clamp_max " + text(clamp_max));
  }
  if (!(clamp_min < occupied_threshold && occupied_threshold < clamp_max)) {
    throw ConfigError("perception integration: occupied_threshold " + text(occupied_threshold) +
                      " must lie strictly between clamp_min and clamp_max");
  }
  if (!(min_range_m < max_range_m)) {
    throw ConfigError("perception integration: min_range_m " + text(min_range_m) +
                      " must be below max_range_m " + text(max_range_m));
  }
}

void EsdfParams::load(const ConfigNode& node) {
  node.read_enum("unknown_policy", unknown_policy,
                 {{"free", UnknownPolicy::kFree}, {"occupied", UnknownPolicy::kOccupied}});
  node.read("max_distance_m", max_distance_m, Bounds<double>{0.0, 1000.0});
  node.reject_unknown_keys();
}

void LocalMapParams::load(const ConfigNode& node) {
  if (auto n = node.optional_child("window")) window.load(*n);
  if (auto n = node.optional_child("integration")) integration.load(*n);
  if (auto n = node.optional_child("esdf")) esdf.load(*n);
  node.reject_unknown_keys();
  validate();
}

void LocalMapParams::validate() const {
  window.validate();
  integration.validate();
  esdf.validate();
}

}  // namespace swarm::perception
