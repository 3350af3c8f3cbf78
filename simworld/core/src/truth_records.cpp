#include "swarm/simworld/truth_records.hpp"

namespace swarm::simworld {

truthlog::StateRecord to_state_record(uint16_t uav_id, const UavState& s) {
  truthlog::StateRecord r;
  r.time = s.time;
  r.uav_id = uav_id;
  r.position = s.position;
  r.velocity = s.velocity;
  r.orientation = s.orientation;
  r.angular_velocity_body = s.angular_velocity_body;
  r.landed = s.landed;
  r.crashed = s.crashed;
  r.failsafe = s.failsafe;
  return r;
}

truthlog::EventRecord to_event_record(const SimEvent& e) {
  truthlog::EventRecord r;
  r.time = e.time;
  r.kind = event_name(e.kind);
  r.uav_id = e.uav_id;
  r.other_uav_id = e.kind == SimEvent::Kind::kCollisionUav ? e.other_uav_id : -1;
  r.obstacle_index = e.obstacle_index;
  r.position = e.position;
  r.detail = e.detail;
  return r;
}

}  // namespace swarm::simworld
