// Removes the other UAVs from a depth frame before it reaches the map.
//
// The swarm's own members show up in every depth image. They are not
// obstacles of the world: the planner keeps clear of them through their
// broadcast trajectories (the reciprocal-avoidance term, paper Eq. 6), and
// mapping them would leave ghost obstacles behind after they moved on. So
// every pixel whose surface point lies within `radius_m` of a peer's
// position at capture time is made invalid (0), as swarm planners such as
// EGO-Swarm do with their peers' odometry.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "swarm/perception/depth_image.hpp"

namespace swarm::perception {

// Returns the number of pixels invalidated.
int mask_spheres(DepthImage& image, const std::vector<Eigen::Vector3d>& centres, double radius_m);

}  // namespace swarm::perception
