#include "swarm/simworld/obstacle_map.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::simworld {
namespace {

// Cells of about twice the largest query radius keep lists short while the
// grid of a 60 m x 25 m forest stays a few hundred cells.
constexpr double kCellSizePerQueryRadius = 2.0;
constexpr double kMinCellSize_m = 0.5;
// Caps memory for huge sparse worlds: the cell size grows instead.
constexpr long kMaxCells = 1 << 20;

struct Footprint {
  double min_x, min_y, max_x, max_y;
};

}  // namespace

double distance_to_cylinder(const Eigen::Vector3d& p, const world::Cylinder& c) {
  const double radial = std::hypot(p.x() - c.x, p.y() - c.y) - c.radius;
  const double below = c.base_z - p.z();
  const double above = p.z() - c.top_z();
  const double vertical = std::max(below, above);
  if (radial <= 0.0 && vertical <= 0.0) return std::max(radial, vertical);
  return std::hypot(std::max(radial, 0.0), std::max(vertical, 0.0));
}

double distance_to_box(const Eigen::Vector3d& p, const world::Box& b) {
  const Eigen::Vector3d outside = (b.min - p).cwiseMax(p - b.max);
  if (outside.maxCoeff() <= 0.0) return outside.maxCoeff();
  return outside.cwiseMax(0.0).norm();
}

ObstacleMap::ObstacleMap(const world::WorldSpec& world, double query_radius_m)
    : cylinders_(world.cylinders), boxes_(world.boxes) {
  std::vector<Footprint> footprints;
  for (const world::Cylinder& c : cylinders_) {
    footprints.push_back({c.x - c.radius, c.y - c.radius, c.x + c.radius, c.y + c.radius});
  }
  for (const world::Box& b : boxes_)
    footprints.push_back({b.min.x(), b.min.y(), b.max.x(), b.max.y()});
  if (footprints.empty()) {
    cell_begin_.assign(1, 0);
    return;
  }
  Footprint all = footprints.front();
  for (const Footprint& f : footprints) {
    all = {std::min(all.min_x, f.min_x), std::min(all.min_y, f.min_y), std::max(all.max_x, f.max_x),
           std::max(all.max_y, f.max_y)};
  }
  origin_ = {all.min_x - query_radius_m, all.min_y - query_radius_m};
  const double span_x = all.max_x - all.min_x + 2.0 * query_radius_m;
  const double span_y = all.max_y - all.min_y + 2.0 * query_radius_m;
  cell_size_m_ = std::max(kMinCellSize_m, kCellSizePerQueryRadius * query_radius_m);
  while (std::ceil(span_x / cell_size_m_) * std::ceil(span_y / cell_size_m_) > kMaxCells) {
    cell_size_m_ *= 2.0;
  }
  cells_x_ = std::max(1, static_cast<int>(std::ceil(span_x / cell_size_m_)));
  cells_y_ = std::max(1, static_cast<int>(std::ceil(span_y / cell_size_m_)));

  // Per-cell lists, then flattened into one array with offsets.
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(cells_x_) * cells_y_);
  for (int i = 0; i < static_cast<int>(footprints.size()); ++i) {
    const Footprint& f = footprints[static_cast<std::size_t>(i)];
    const int x0 = std::clamp(
        static_cast<int>(std::floor((f.min_x - query_radius_m - origin_.x()) / cell_size_m_)), 0,
        cells_x_ - 1);
    const int x1 = std::clamp(
        static_cast<int>(std::floor((f.max_x + query_radius_m - origin_.x()) / cell_size_m_)), 0,
        cells_x_ - 1);
    const int y0 = std::clamp(
        static_cast<int>(std::floor((f.min_y - query_radius_m - origin_.y()) / cell_size_m_)), 0,
        cells_y_ - 1);
    const int y1 = std::clamp(
        static_cast<int>(std::floor((f.max_y + query_radius_m - origin_.y()) / cell_size_m_)), 0,
        cells_y_ - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) lists[static_cast<std::size_t>(y) * cells_x_ + x].push_back(i);
    }
  }
  cell_begin_.reserve(lists.size() + 1);
  cell_begin_.push_back(0);
  for (const auto& list : lists) {
    cell_items_.insert(cell_items_.end(), list.begin(), list.end());
    cell_begin_.push_back(static_cast<int>(cell_items_.size()));
  }
}

std::span<const int> ObstacleMap::candidates(double x, double y) const {
  if (cell_items_.empty()) return {};
  const double fx = std::floor((x - origin_.x()) / cell_size_m_);
  const double fy = std::floor((y - origin_.y()) / cell_size_m_);
  // Outside the grid nothing is within the query radius.
  if (!(fx >= 0.0 && fy >= 0.0 && fx < cells_x_ && fy < cells_y_)) return {};
  const std::size_t cell = static_cast<std::size_t>(fy) * cells_x_ + static_cast<std::size_t>(fx);
  return std::span<const int>(cell_items_.data() + cell_begin_[cell],
                              static_cast<std::size_t>(cell_begin_[cell + 1] - cell_begin_[cell]));
}

double ObstacleMap::distance(int index, const Eigen::Vector3d& p) const {
  const int cylinders = static_cast<int>(cylinders_.size());
  if (index < cylinders)
    return distance_to_cylinder(p, cylinders_[static_cast<std::size_t>(index)]);
  return distance_to_box(p, boxes_[static_cast<std::size_t>(index - cylinders)]);
}

}  // namespace swarm::simworld
