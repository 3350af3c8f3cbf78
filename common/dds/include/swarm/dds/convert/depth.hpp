// sim/depth (idl/sim.idl) <-> swarm::DepthImage.
//
// Lifetime: to_msg does not copy the pixels: the sample's depth_mm sequence
// borrows image.depth_mm (_release = false), so the sample is valid while
// `image` lives and its pixels are not resized. from_msg copies the pixels.
#pragma once

#include <cstdint>

#include "sim.h"
#include "swarm/common/depth_image.hpp"

namespace swarm::dds {

// `seq` numbers the frames of one UAV (idl/sim.idl: starts at 1).
swarm_msgs_DepthImage to_msg(const DepthImage& image, uint16_t uav_id, uint32_t seq);
DepthImage from_msg(const swarm_msgs_DepthImage& msg);

}  // namespace swarm::dds
