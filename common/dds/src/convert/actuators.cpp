#include "swarm/dds/convert/actuators.hpp"

#include "borrowed_sequence.hpp"

namespace swarm::dds {

swarm_msgs_Actuators to_msg(const ActuatorCommand& command) {
  swarm_msgs_Actuators a{};
  a.uav_id = command.uav_id;
  a.tick = command.tick;
  a.trajectory_seq = command.trajectory_seq;
  borrow(a.rotor_speeds, command.rotor_speeds);
  return a;
}

ActuatorCommand from_msg(const swarm_msgs_Actuators& a) {
  ActuatorCommand c;
  c.uav_id = a.uav_id;
  c.tick = a.tick;
  c.trajectory_seq = a.trajectory_seq;
  c.rotor_speeds.assign(a.rotor_speeds._buffer, a.rotor_speeds._buffer + a.rotor_speeds._length);
  return c;
}

}  // namespace swarm::dds
