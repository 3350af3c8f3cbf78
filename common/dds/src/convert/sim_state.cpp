#include "swarm/dds/convert/sim_state.hpp"

#include "swarm/dds/convert.hpp"

namespace swarm::dds {

swarm_msgs_SimState to_msg(const OwnState& s) {
  swarm_msgs_SimState m{};
  m.uav_id = s.uav_id;
  m.tick = s.tick;
  m.stamp = s.stamp;
  m.position = to_msg(s.position);
  m.velocity = to_msg(s.velocity);
  m.orientation = {s.orientation_wxyz[0], s.orientation_wxyz[1], s.orientation_wxyz[2],
                   s.orientation_wxyz[3]};
  m.angular_velocity = to_msg(s.angular_velocity);
  m.specific_force = to_msg(s.specific_force);
  m.flags = (s.landed ? swarm_msgs_SIM_FLAG_LANDED : 0) |
            (s.crashed ? swarm_msgs_SIM_FLAG_CRASHED : 0) |
            (s.failsafe ? swarm_msgs_SIM_FLAG_FAILSAFE : 0);
  m.depth_seq = s.depth_seq;
  return m;
}

OwnState from_msg(const swarm_msgs_SimState& m) {
  OwnState s;
  s.uav_id = m.uav_id;
  s.tick = m.tick;
  s.stamp = m.stamp;
  s.position = from_msg(m.position);
  s.velocity = from_msg(m.velocity);
  s.orientation_wxyz = {m.orientation.w, m.orientation.x, m.orientation.y, m.orientation.z};
  s.angular_velocity = from_msg(m.angular_velocity);
  s.landed = (m.flags & swarm_msgs_SIM_FLAG_LANDED) != 0;
  s.crashed = (m.flags & swarm_msgs_SIM_FLAG_CRASHED) != 0;
  s.failsafe = (m.flags & swarm_msgs_SIM_FLAG_FAILSAFE) != 0;
  s.depth_seq = m.depth_seq;
  s.specific_force = from_msg(m.specific_force);
  return s;
}

}  // namespace swarm::dds
