// Typed parameters of the agent's local map: the rolling window, depth
// integration (log-odds occupancy) and the ESDF. Defaults follow the paper's
// setting (a 10 x 10 x 4 m local submap around the UAV) and OctoMap's
// sensor model defaults (Hornung et al., Autonomous Robots 2013).
#pragma once

#include <Eigen/Core>

#include "swarm/common/config.hpp"

namespace swarm::perception {

// Geometry of the rolling window that follows the UAV.
struct WindowParams {
  double resolution_m = 0.1;                            // voxel edge length [m]
  Eigen::Vector3d size_m = Eigen::Vector3d(10, 10, 4);  // window extent x, y, z [m]
  // The window recentres on the UAV once the UAV is farther than this from the
  // window centre along any axis [m]. Recentring in steps (hysteresis) keeps
  // the expensive domain change of the ESDF off most frames.
  double recenter_threshold_m = 1.0;

  // Window extent in cells (size rounded to whole cells).
  Eigen::Vector3i size_cells() const;

  void load(const ConfigNode& node);
  void validate() const;
};

// Log-odds sensor model and ray geometry of depth integration.
struct IntegrationParams {
  double prob_hit = 0.7;            // P(occupied | endpoint in voxel) [-]
  double prob_miss = 0.4;           // P(occupied | ray passed through voxel) [-]
  double clamp_min = 0.12;          // lower clamping probability [-]
  double clamp_max = 0.97;          // upper clamping probability [-]
  double occupied_threshold = 0.5;  // a voxel is occupied above this probability [-]
  double min_range_m = 0.1;         // depths below this are ignored [m]
  // Depth (along the optical axis) beyond which endpoints are not obstacles;
  // space is marked free up to this depth [m].
  double max_range_m = 5.0;
  int pixel_stride = 1;  // use every n-th pixel in u and v for obstacle endpoints [-]
  // When true, invalid pixels (depth 0) count as "nothing within max range"
  // and clear space up to max_range_m; when false they carry no information.
  bool invalid_as_max_range = false;
  // Never-observed voxels up to this distance behind a measured surface point
  // (along its ray) are marked occupied with one hit, until rays observe them
  // free [m]; 0 = off. A depth camera sees only the near side of an obstacle:
  // without this the ESDF puts a trunk seen from one side up to its diameter
  // too far away for a UAV coming round it (or turning back towards it).
  // Observations in the same frame win.
  double occlusion_padding_m = 0.5;

  void load(const ConfigNode& node);
  void validate() const;
};

// How voxels never observed (or that just entered the window) enter the ESDF.
enum class UnknownPolicy { kFree, kOccupied };

struct EsdfParams {
  UnknownPolicy unknown_policy = UnknownPolicy::kFree;
  // Distances saturate here [m]; below it the field is exact. Bounds how far
  // an occupancy change propagates, hence the update cost. The planner's
  // obstacle cost acts well within it (paper Eq. 2 threshold tau). 0 = no
  // saturation (exact up to the window diagonal).
  double max_distance_m = 2.0;

  void load(const ConfigNode& node);
  void validate() const {}
};

struct LocalMapParams {
  WindowParams window;
  IntegrationParams integration;
  EsdfParams esdf;

  // Reads the optional sub-mappings `window`, `integration` and `esdf`.
  void load(const ConfigNode& node);
  void validate() const;
};

}  // namespace swarm::perception
