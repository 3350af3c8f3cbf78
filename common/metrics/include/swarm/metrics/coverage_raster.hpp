// Coverage raster of DESIGN.md's coverage efficiency: the ground plane (x, y)
// cut into square cells; a cell is covered when its centre lies inside a
// sensor footprint. The flown coverage stamps a footprint disc swept along
// each UAV's flown path; the reference coverage the same disc swept along the
// straight legs between the waypoints (each UAV on its formation slot).
//
//   efficiency = |flown ∩ reference| / |reference|
//
// i.e. the fraction of the area the straight-line plan would have covered
// that the swarm really covered. The plain ratio |flown| / |reference| is
// reported too (it exceeds 1 when detours cover extra ground).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace swarm::metrics {

class CoverageRaster {
 public:
  // Cells of `resolution_m` covering [min_corner, max_corner]; cell (0, 0)
  // has its lower-left corner at min_corner. Throws std::invalid_argument
  // for a non-positive resolution, an empty box or more than kMaxCells cells.
  CoverageRaster(const Eigen::Vector2d& min_corner, const Eigen::Vector2d& max_corner,
                 double resolution_m);

  // Marks every cell whose centre is within radius_m of `centre`.
  void stamp_disc(const Eigen::Vector2d& centre, double radius_m);
  // Marks every cell whose centre is within radius_m of the segment a-b (the
  // disc swept from a to b).
  void stamp_capsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius_m);
  // Stamps the capsules of a polyline; consecutive points closer than half a
  // cell are merged (the capsule of the merged segment covers them).
  void stamp_path(const std::vector<Eigen::Vector2d>& path, double radius_m);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  const Eigen::Vector2d& min_corner() const { return min_corner_; }
  bool covered(int ix, int iy) const { return cells_[index(ix, iy)] != 0; }
  Eigen::Vector2d cell_centre(int ix, int iy) const;
  std::size_t covered_cells() const;
  double covered_area_m2() const;
  // Cells covered in both rasters; throws std::invalid_argument if the grids
  // differ.
  std::size_t overlap_cells(const CoverageRaster& other) const;

  // 25 million cells: 25 MB, e.g. 500 m x 500 m at 0.1 m.
  static constexpr std::size_t kMaxCells = 25'000'000;

 private:
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(ix);
  }

  Eigen::Vector2d min_corner_;
  double resolution_m_;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> cells_;
};

struct CoverageResult {
  double flown_area_m2 = 0.0;
  double reference_area_m2 = 0.0;
  double overlap_area_m2 = 0.0;
  double efficiency = 0.0;  // overlap / reference, in [0, 1]; 0 if reference empty
  double area_ratio = 0.0;  // flown / reference; 0 if reference empty
};

// Compares two rasters on the same grid.
CoverageResult compare_coverage(const CoverageRaster& flown, const CoverageRaster& reference);

}  // namespace swarm::metrics
