#include "swarm/dds/convert/depth.hpp"

#include "borrowed_sequence.hpp"
#include "swarm/dds/convert.hpp"

namespace swarm::dds {

swarm_msgs_DepthImage to_msg(const DepthImage& image, uint16_t uav_id, uint32_t seq) {
  swarm_msgs_DepthImage m{};
  m.uav_id = uav_id;
  m.seq = seq;
  m.stamp = image.stamp_s;
  m.width = static_cast<uint16_t>(image.width);
  m.height = static_cast<uint16_t>(image.height);
  m.fx = image.fx;
  m.fy = image.fy;
  m.cx = image.cx;
  m.cy = image.cy;
  m.camera_position = to_msg(image.camera_position);
  m.camera_orientation = to_msg(image.camera_orientation);
  borrow(m.depth_mm, image.depth_mm);
  return m;
}

DepthImage from_msg(const swarm_msgs_DepthImage& d) {
  DepthImage img;
  img.stamp_s = d.stamp;
  img.width = d.width;
  img.height = d.height;
  img.fx = d.fx;
  img.fy = d.fy;
  img.cx = d.cx;
  img.cy = d.cy;
  img.camera_position = from_msg(d.camera_position);
  img.camera_orientation = from_msg(d.camera_orientation);
  img.depth_mm.assign(d.depth_mm._buffer, d.depth_mm._buffer + d.depth_mm._length);
  return img;
}

}  // namespace swarm::dds
