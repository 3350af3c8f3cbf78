// Exact distance from points to a fixed 3-D polyline (a UAV's initial global
// path): the cross-track deviation, with no time index.
//
// The segments are binned into a uniform grid of cubic cells; a query visits
// the cells in rings of growing Chebyshev radius around its own cell and
// stops once the nearest segment found is closer than any unvisited cell can
// be, so the result equals the minimum over every segment (tests compare it
// with that brute force).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace swarm::metrics {

class PolylineDistance {
 public:
  // A UAV's path sampled at 100 Hz has segments of a few centimetres: 1 m
  // cells hold a few dozen each and a query a metre off the path visits a
  // few rings.
  static constexpr double kDefaultCellM = 1.0;

  // `vertices` in order; one vertex is a point. Throws std::invalid_argument
  // when it is empty, holds a non-finite coordinate, or cell_m is not a
  // positive finite length.
  explicit PolylineDistance(std::vector<Eigen::Vector3d> vertices, double cell_m = kDefaultCellM);

  // Distance [m] from p (finite) to the nearest point of the polyline.
  double distance(const Eigen::Vector3d& p) const;

 private:
  using Cell = Eigen::Vector3i;
  Cell cell_of(const Eigen::Vector3d& p) const;
  static std::int64_t key(const Cell& c);
  // Segment i joins vertices i and i + 1; a single vertex is one segment.
  std::size_t segment_count() const { return vertices_.size() == 1 ? 1 : vertices_.size() - 1; }
  double segment_distance(std::size_t segment, const Eigen::Vector3d& p) const;

  std::vector<Eigen::Vector3d> vertices_;
  double cell_m_;
  // Cell key -> segments (index i: vertices i .. i + 1, or the single vertex)
  // whose bounding box overlaps the cell.
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells_;
  Cell lo_ = Cell::Zero();  // bounding box of the occupied cells
  Cell hi_ = Cell::Zero();
};

}  // namespace swarm::metrics
