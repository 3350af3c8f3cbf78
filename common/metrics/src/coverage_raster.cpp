#include "swarm/metrics/coverage_raster.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace swarm::metrics {
namespace {

// Squared distance from p to the segment a-b.
double squared_distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                   const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len_sq = ab.squaredNorm();
  const double t = len_sq > 0.0 ? std::clamp((p - a).dot(ab) / len_sq, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

}  // namespace

CoverageRaster::CoverageRaster(const Eigen::Vector2d& min_corner, const Eigen::Vector2d& max_corner,
                               double resolution_m)
    : min_corner_(min_corner), resolution_m_(resolution_m) {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) {
    throw std::invalid_argument("coverage raster: resolution must be > 0");
  }
  const Eigen::Vector2d size = max_corner - min_corner;
  if (!(size.x() > 0.0) || !(size.y() > 0.0)) {
    throw std::invalid_argument("coverage raster: the box is empty");
  }
  const double cells_x = std::ceil(size.x() / resolution_m);
  const double cells_y = std::ceil(size.y() / resolution_m);
  if (cells_x * cells_y > static_cast<double>(kMaxCells)) {
    throw std::invalid_argument(
        "coverage raster: more than 25 million cells; coarsen the resolution");
  }
  width_ = static_cast<int>(cells_x);
  height_ = static_cast<int>(cells_y);
  cells_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0);
}

Eigen::Vector2d CoverageRaster::cell_centre(int ix, int iy) const {
  return min_corner_ + resolution_m_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

void CoverageRaster::stamp_capsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                   double radius_m) {
  if (!(radius_m > 0.0)) return;
  const Eigen::Vector2d lo = a.cwiseMin(b).array() - radius_m;
  const Eigen::Vector2d hi = a.cwiseMax(b).array() + radius_m;
  // Cells whose centres can lie in [lo, hi].
  const int x0 =
      std::max(0, static_cast<int>(std::floor((lo.x() - min_corner_.x()) / resolution_m_ - 0.5)));
  const int y0 =
      std::max(0, static_cast<int>(std::floor((lo.y() - min_corner_.y()) / resolution_m_ - 0.5)));
  const int x1 = std::min(
      width_ - 1, static_cast<int>(std::ceil((hi.x() - min_corner_.x()) / resolution_m_ - 0.5)));
  const int y1 = std::min(
      height_ - 1, static_cast<int>(std::ceil((hi.y() - min_corner_.y()) / resolution_m_ - 0.5)));
  const double r_sq = radius_m * radius_m;
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      if (squared_distance_to_segment(cell_centre(ix, iy), a, b) <= r_sq) cells_[index(ix, iy)] = 1;
    }
  }
}

void CoverageRaster::stamp_disc(const Eigen::Vector2d& centre, double radius_m) {
  stamp_capsule(centre, centre, radius_m);
}

void CoverageRaster::stamp_path(const std::vector<Eigen::Vector2d>& path, double radius_m) {
  if (path.empty()) return;
  const double merge_distance = 0.5 * resolution_m_;
  Eigen::Vector2d start = path.front();
  stamp_disc(start, radius_m);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const bool last = i + 1 == path.size();
    if ((path[i] - start).norm() < merge_distance && !last) continue;
    stamp_capsule(start, path[i], radius_m);
    start = path[i];
  }
}

std::size_t CoverageRaster::covered_cells() const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), std::uint8_t{1}));
}

double CoverageRaster::covered_area_m2() const {
  return static_cast<double>(covered_cells()) * resolution_m_ * resolution_m_;
}

std::size_t CoverageRaster::overlap_cells(const CoverageRaster& other) const {
  if (other.width_ != width_ || other.height_ != height_ || other.resolution_m_ != resolution_m_ ||
      other.min_corner_ != min_corner_) {
    throw std::invalid_argument("coverage raster: overlap of rasters on different grids");
  }
  std::size_t n = 0;
  for (std::size_t i = 0; i < cells_.size(); ++i)
    n += (cells_[i] != 0 && other.cells_[i] != 0) ? 1 : 0;
  return n;
}

CoverageResult compare_coverage(const CoverageRaster& flown, const CoverageRaster& reference) {
  CoverageResult r;
  const double cell_area = reference.resolution_m() * reference.resolution_m();
  r.flown_area_m2 = flown.covered_area_m2();
  r.reference_area_m2 = reference.covered_area_m2();
  r.overlap_area_m2 = static_cast<double>(flown.overlap_cells(reference)) * cell_area;
  if (r.reference_area_m2 > 0.0) {
    r.efficiency = r.overlap_area_m2 / r.reference_area_m2;
    r.area_ratio = r.flown_area_m2 / r.reference_area_m2;
  }
  return r;
}

}  // namespace swarm::metrics
