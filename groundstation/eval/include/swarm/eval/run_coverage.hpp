// The two coverage rasters of one run (DESIGN.md coverage efficiency):
// - flown: each UAV's footprint swept along its true path while the route
//   runs (route_start..route_end of the reference logs);
// - reference: each UAV's footprint swept along the straight legs home ->
//   POI 1 -> ... -> home (at cruise altitude), the UAV on its formation slot
//   with the formation frame turned along the leg (x forward, y left), slots
//   assigned as the ground station does: slot 0 the central UAV, the others
//   in id order.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <vector>

#include "swarm/eval/run_data.hpp"
#include "swarm/metrics/coverage_raster.hpp"

namespace swarm::eval {

struct RunCoverage {
  metrics::CoverageRaster flown;
  metrics::CoverageRaster reference;
  metrics::CoverageResult result;
  // The straight legs of each UAV as point pairs (x, y): leg k runs from
  // [2k] to [2k + 1].
  std::map<uint16_t, std::vector<Eigen::Vector2d>> reference_legs;
};

// The central UAV's straight route: home (cruise altitude), the stops, home.
std::vector<Eigen::Vector3d> straight_route(const RunData& run);

// Throws std::invalid_argument when the area is too large for the raster.
RunCoverage compute_coverage(const RunData& run, double footprint_radius_m, double resolution_m);

}  // namespace swarm::eval
