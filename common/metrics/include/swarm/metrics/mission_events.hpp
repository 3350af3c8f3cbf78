// Mission outcome from the truth log's events and states: collisions by
// kind, when the mission ended, how long each UAV flew.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

#include "swarm/truthlog/records.hpp"

namespace swarm::metrics {

struct MissionEvents {
  int collisions_obstacle = 0;  // collision_obstacle events (contact episodes)
  int collisions_uav = 0;       // collision_uav
  int collisions_ground = 0;    // collision_ground
  int failed_uavs = 0;          // UAVs with a `failed` event (agent declared lost)
  int crashed_uavs = 0;         // UAVs with a `crashed` event
  double sim_end_s = 0.0;       // time of the last state record
  // s: when the last UAV landed, if every UAV of the states log has a
  // `landed` event after its last take-off (a state with landed = 0);
  // nullopt while a UAV is still in the air, failed or crashed.
  std::optional<double> completion_time_s;

  int collisions() const { return collisions_obstacle + collisions_uav + collisions_ground; }
};

MissionEvents mission_events(const truthlog::TruthLog& truth);

}  // namespace swarm::metrics
