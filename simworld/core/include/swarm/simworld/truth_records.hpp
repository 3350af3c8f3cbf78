// Conversion of simulator data to ground-truth log records
// (common/truthlog/README.md).
#pragma once

#include "swarm/simworld/sim_types.hpp"
#include "swarm/truthlog/records.hpp"

namespace swarm::simworld {

truthlog::StateRecord to_state_record(uint16_t uav_id, const UavState& state);
truthlog::EventRecord to_event_record(const SimEvent& event);

}  // namespace swarm::simworld
