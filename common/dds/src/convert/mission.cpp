#include "swarm/dds/convert/mission.hpp"

#include <iterator>

#include "borrowed_sequence.hpp"
#include "swarm/dds/convert.hpp"

namespace swarm::dds {

swarm_msgs_Mission to_msg(const MissionPlan& plan, MissionStorage& storage) {
  storage.waypoints.clear();
  for (const MissionWaypoint& w : plan.waypoints) {
    swarm_msgs_Waypoint m{};
    m.poi_id = w.poi_id;
    m.position = to_msg(w.position);
    m.planned_arrival = w.planned_arrival;
    m.window_open = w.window_open;
    m.window_close = w.window_close;
    m.service_time = w.service_time;
    storage.waypoints.push_back(m);
  }
  storage.slots.clear();
  for (const MissionSlot& s : plan.slots) storage.slots.push_back({s.uav_id, to_msg(s.offset)});
  storage.standby_ids = plan.standby_ids;
  swarm_msgs_Mission m{};
  m.mission_id = plan.mission_id;
  m.start_time = plan.start_time;
  borrow(m.waypoints, storage.waypoints);
  m.formation.shape = static_cast<swarm_msgs_FormationShape>(plan.shape);
  m.formation.scale = plan.scale;
  borrow(m.formation.slots, storage.slots);
  m.central_uav_id = plan.central_uav_id;
  m.cruise_speed = plan.cruise_speed;
  m.flight_time_budget = plan.flight_time_budget;
  m.takeoff_duration = plan.takeoff_duration;
  m.cruise_altitude = plan.cruise_altitude;
  borrow(m.standby_ids, storage.standby_ids);
  return m;
}

MissionPlan from_msg(const swarm_msgs_Mission& m) {
  MissionPlan p;
  p.mission_id = m.mission_id;
  p.start_time = m.start_time;
  for (uint32_t i = 0; i < m.waypoints._length; ++i) {
    const swarm_msgs_Waypoint& w = m.waypoints._buffer[i];
    p.waypoints.push_back({w.poi_id, from_msg(w.position), w.planned_arrival, w.window_open,
                           w.window_close, w.service_time});
  }
  p.shape = static_cast<int>(enumerator_value(m.formation.shape));
  p.scale = m.formation.scale;
  for (uint32_t i = 0; i < m.formation.slots._length; ++i) {
    const swarm_msgs_FormationSlot& s = m.formation.slots._buffer[i];
    p.slots.push_back({s.uav_id, from_msg(s.offset)});
  }
  p.central_uav_id = m.central_uav_id;
  p.cruise_speed = m.cruise_speed;
  p.flight_time_budget = m.flight_time_budget;
  p.takeoff_duration = m.takeoff_duration;
  p.cruise_altitude = m.cruise_altitude;
  for (uint32_t i = 0; i < m.standby_ids._length; ++i)
    p.standby_ids.push_back(m.standby_ids._buffer[i]);
  return p;
}

// MissionPlan keeps the shape as its index in the IDL enum.
static_assert(swarm_msgs_SHAPE_POLYGON == 0 && swarm_msgs_SHAPE_CUSTOM == 5 &&
                  std::size(kFormationShapeNames) == swarm_msgs_SHAPE_CUSTOM + 1,
              "kFormationShapeNames follows idl/gs.idl FormationShape");

}  // namespace swarm::dds
