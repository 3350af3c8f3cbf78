#include "swarm/dds/convert/clock.hpp"

#include "borrowed_sequence.hpp"

namespace swarm::dds {

swarm_msgs_Clock to_msg(const ClockTick& tick, std::vector<swarm_msgs_TrajectoryMark>& storage) {
  storage.clear();
  for (const auto& [uav_id, seq] : tick.live) storage.push_back({uav_id, seq});
  swarm_msgs_Clock c{};
  c.tick = tick.tick;
  c.sim_time = tick.sim_time;
  c.dt = tick.dt;
  c.lockstep = tick.lockstep;
  borrow(c.live, storage);
  return c;
}

ClockTick from_msg(const swarm_msgs_Clock& c) {
  ClockTick t{c.tick, c.sim_time, c.dt, static_cast<bool>(c.lockstep), {}};
  for (uint32_t i = 0; i < c.live._length; ++i)
    t.live.emplace_back(c.live._buffer[i].uav_id, c.live._buffer[i].seq);
  return t;
}

}  // namespace swarm::dds
