// Brute-force exact signed distance over a window: the independent reference
// the incremental ESDF is checked against. O(n^2) in voxels, small grids only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "swarm/perception/esdf.hpp"

namespace swarm::perception::test {

// Signed distance at every storage index, from the occupancy in `esdf`,
// following the convention of esdf.hpp (saturated at its saturation distance).
inline std::vector<double> brute_force_sdf(const Esdf& esdf) {
  const WindowGeometry& g = esdf.geometry();
  const Eigen::Vector3i n = g.size();
  std::vector<Eigen::Vector3i> cells;
  std::vector<std::uint8_t> occupied;
  for (int x = 0; x < n.x(); ++x)
    for (int y = 0; y < n.y(); ++y)
      for (int z = 0; z < n.z(); ++z) {
        cells.emplace_back(x, y, z);
        occupied.push_back(esdf.occupied(g.index_local(x, y, z)) ? 1 : 0);
      }
  std::vector<double> out(g.voxel_count());
  for (std::size_t a = 0; a < cells.size(); ++a) {
    long best = std::numeric_limits<long>::max();
    for (std::size_t b = 0; b < cells.size(); ++b) {
      if (occupied[b] == occupied[a]) continue;
      best = std::min<long>(best, (cells[a] - cells[b]).squaredNorm());
    }
    const double saturation = esdf.saturation_distance();
    const double magnitude =
        best == std::numeric_limits<long>::max()
            ? saturation
            : std::min(saturation, std::sqrt(static_cast<double>(best)) * g.resolution());
    out[g.index_local(cells[a].x(), cells[a].y(), cells[a].z())] =
        occupied[a] ? -magnitude : magnitude;
  }
  return out;
}

}  // namespace swarm::perception::test
