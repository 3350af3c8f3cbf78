// Checks and geometry on the depth frame the perception core consumes
// (swarm/common/depth_image.hpp: camera frame and depth conventions).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "swarm/common/depth_image.hpp"

namespace swarm::perception {

using swarm::DepthImage;
using swarm::kMetresPerDepthUnit;

// Why a frame cannot be used, or nullopt when it can.
std::optional<std::string> check_depth_image(const DepthImage& image);

// Rotation from the optical frame (z forward, x right, y down) to a body frame
// with x forward, y left, z up: a forward-looking camera mounted on a UAV has
// camera_orientation = uav_orientation * optical_to_body_forward().
Eigen::Quaterniond optical_to_body_forward();

// World-frame surface points of the valid pixels of every `stride`-th row and
// column (for the explored-area map; no range limit applied here).
std::vector<Eigen::Vector3d> backproject_to_world(const DepthImage& image, int stride);

}  // namespace swarm::perception
