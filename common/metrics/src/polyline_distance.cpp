#include "swarm/metrics/polyline_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarm::metrics {
namespace {

// Cell coordinates are packed into 21 bits each: +-1e6 cells, 1000 km at
// 1 m cells, far beyond any mission area.
constexpr std::int64_t kKeyBits = 21;
constexpr std::int64_t kKeyOffset = std::int64_t{1} << (kKeyBits - 1);
constexpr double kMaxCellCoordinate = static_cast<double>(kKeyOffset - 1);

}  // namespace

PolylineDistance::PolylineDistance(std::vector<Eigen::Vector3d> vertices, double cell_m)
    : vertices_(std::move(vertices)), cell_m_(cell_m) {
  if (vertices_.empty()) throw std::invalid_argument("PolylineDistance: no vertices");
  if (!(std::isfinite(cell_m_) && cell_m_ > 0.0)) {
    throw std::invalid_argument("PolylineDistance: cell size must be positive and finite, got " +
                                std::to_string(cell_m_));
  }
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const Eigen::Vector3d cells = vertices_[i] / cell_m_;
    if (!vertices_[i].allFinite() || cells.cwiseAbs().maxCoeff() > kMaxCellCoordinate) {
      throw std::invalid_argument("PolylineDistance: vertex " + std::to_string(i) +
                                  " is not finite or beyond the grid's range");
    }
  }
  lo_ = hi_ = cell_of(vertices_[0]);
  for (std::size_t s = 0; s < segment_count(); ++s) {
    const Eigen::Vector3d& a = vertices_[s];
    const Eigen::Vector3d& b = vertices_[std::min(s + 1, vertices_.size() - 1)];
    const Cell from = cell_of(a.cwiseMin(b));
    const Cell to = cell_of(a.cwiseMax(b));
    lo_ = lo_.cwiseMin(from);
    hi_ = hi_.cwiseMax(to);
    for (int x = from.x(); x <= to.x(); ++x) {
      for (int y = from.y(); y <= to.y(); ++y) {
        for (int z = from.z(); z <= to.z(); ++z) {
          cells_[key(Cell(x, y, z))].push_back(static_cast<std::uint32_t>(s));
        }
      }
    }
  }
}

PolylineDistance::Cell PolylineDistance::cell_of(const Eigen::Vector3d& p) const {
  return Cell(static_cast<int>(std::floor(p.x() / cell_m_)),
              static_cast<int>(std::floor(p.y() / cell_m_)),
              static_cast<int>(std::floor(p.z() / cell_m_)));
}

std::int64_t PolylineDistance::key(const Cell& c) {
  const std::int64_t mask = (std::int64_t{1} << kKeyBits) - 1;
  return ((c.x() + kKeyOffset) & mask) | (((c.y() + kKeyOffset) & mask) << kKeyBits) |
         (((c.z() + kKeyOffset) & mask) << (2 * kKeyBits));
}

double PolylineDistance::segment_distance(std::size_t segment, const Eigen::Vector3d& p) const {
  const Eigen::Vector3d& a = vertices_[segment];
  const Eigen::Vector3d& b = vertices_[std::min(segment + 1, vertices_.size() - 1)];
  const Eigen::Vector3d ab = b - a;
  const double length_squared = ab.squaredNorm();
  const double t =
      length_squared > 0.0 ? std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double PolylineDistance::distance(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (!((p / cell_m_).cwiseAbs().maxCoeff() <= kMaxCellCoordinate)) {
    // Beyond the grid's range (or not finite): every segment.
    for (std::size_t s = 0; s < segment_count(); ++s) best = std::min(best, segment_distance(s, p));
    return best;
  }
  const Cell c = cell_of(p);
  // Rings beyond this radius hold no occupied cell.
  const int last_ring = (c - lo_).cwiseAbs().cwiseMax((hi_ - c).cwiseAbs()).maxCoeff();
  // Nor do rings nearer than the occupied box: a far query starts there,
  // and every shell is walked only where it meets the box (lo_ - c .. hi_ - c),
  // so its work is bounded by the box's size, not by the distance.
  const Cell below = lo_ - c;
  const Cell above = hi_ - c;
  const int first_ring = below.cwiseMax(-above).cwiseMax(0).maxCoeff();
  for (int r = first_ring; r <= last_ring; ++r) {
    // The shell of Chebyshev radius r around c: every dz where dx or dy is
    // at radius r, else dz = -r and r only.
    for (int dx = std::max(-r, below.x()); dx <= std::min(r, above.x()); ++dx) {
      for (int dy = std::max(-r, below.y()); dy <= std::min(r, above.y()); ++dy) {
        const bool xy_on_shell = std::abs(dx) == r || std::abs(dy) == r;
        const int z_from = xy_on_shell ? std::max(-r, below.z()) : -r;
        const int z_to = xy_on_shell ? std::min(r, above.z()) : r;
        for (int dz = z_from; dz <= z_to; dz += xy_on_shell ? 1 : std::max(1, 2 * r)) {
          const Cell cell = c + Cell(dx, dy, dz);
          if ((cell.array() < lo_.array()).any() || (cell.array() > hi_.array()).any()) continue;
          const auto it = cells_.find(key(cell));
          if (it == cells_.end()) continue;
          for (const std::uint32_t s : it->second) best = std::min(best, segment_distance(s, p));
        }
      }
    }
    // A segment not found yet lies only in cells of radius r + 1 or more,
    // at least r cells from any point of c (p among them).
    if (best <= r * cell_m_) break;
  }
  return best;
}

}  // namespace swarm::metrics
