#include "swarm/dds/convert/odometry.hpp"

#include "swarm/dds/convert.hpp"

namespace swarm::dds {

swarm_msgs_Odometry to_msg(const Odometry& odometry) {
  swarm_msgs_Odometry o{};
  o.uav_id = odometry.uav_id;
  o.stamp = odometry.stamp;
  o.position = to_msg(odometry.position);
  o.velocity = to_msg(odometry.velocity);
  o.orientation = to_msg(odometry.orientation);
  o.angular_velocity = to_msg(odometry.angular_velocity);
  return o;
}

Odometry from_msg(const swarm_msgs_Odometry& o) {
  Odometry odometry;
  odometry.uav_id = o.uav_id;
  odometry.stamp = o.stamp;
  odometry.position = from_msg(o.position);
  odometry.velocity = from_msg(o.velocity);
  odometry.orientation = from_msg(o.orientation);
  odometry.angular_velocity = from_msg(o.angular_velocity);
  return odometry;
}

}  // namespace swarm::dds
