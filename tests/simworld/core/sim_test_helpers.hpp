// Shared fixtures of the simworld tests.
#pragma once

#include <vector>

#include "swarm/simworld/simulation.hpp"

namespace swarm::simworld::test {

inline world::WorldSpec empty_world() {
  world::WorldSpec w;
  w.name = "test_empty";
  w.bounds_min = {-500.0, -500.0, 0.0};
  w.bounds_max = {500.0, 500.0, 500.0};
  return w;
}

// A UAV hovering (at the analytic hover speed) at `position`.
inline UavState hovering_at(const VehicleParams& v, const Eigen::Vector3d& position) {
  UavState s;
  s.position = position;
  s.rotor_speeds.assign(static_cast<std::size_t>(v.rotor_count()), v.hover_rotor_speed_rad_s());
  return s;
}

inline std::vector<double> hover_command(const VehicleParams& v) {
  return std::vector<double>(static_cast<std::size_t>(v.rotor_count()),
                             v.hover_rotor_speed_rad_s());
}

inline int count_kind(const std::vector<SimEvent>& events, SimEvent::Kind kind) {
  int n = 0;
  for (const SimEvent& e : events) n += e.kind == kind ? 1 : 0;
  return n;
}

}  // namespace swarm::simworld::test
