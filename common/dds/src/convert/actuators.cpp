#include "swarm/dds/convert/actuators.hpp"

namespace swarm::dds {

swarm_msgs_Actuators to_msg(const ActuatorCommand& command) {
  swarm_msgs_Actuators a{};
  a.uav_id = command.uav_id;
  a.tick = command.tick;
  a.trajectory_seq = command.trajectory_seq;
  // The generated sequence type has a non-const buffer; with _release false
  // the writer only reads it.
  a.rotor_speeds._buffer = const_cast<double*>(command.rotor_speeds.data());
  a.rotor_speeds._length = static_cast<uint32_t>(command.rotor_speeds.size());
  a.rotor_speeds._maximum = a.rotor_speeds._length;
  a.rotor_speeds._release = false;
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
