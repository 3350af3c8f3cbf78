// DDS samples decoded from fuzz input (fuzz_support.hpp ByteReader). Every
// field is the sender's choice, as on the wire; sequence lengths stay within
// the IDL bounds and strings are terminated, as Cyclone's deserializer
// guarantees before a sample reaches a reader.
#pragma once

#include <vector>

#include "common.h"
#include "fuzz_support.hpp"
#include "gs.h"
#include "sim.h"
#include "swarm.h"

namespace swarm::fuzz {

// Owns the buffers the samples' sequences point into.
struct SampleStorage {
  std::vector<swarm_msgs_Vec3> points;
  std::vector<swarm_msgs_Waypoint> waypoints;
  std::vector<swarm_msgs_FormationSlot> slots;
  std::vector<swarm_msgs_TrajectoryMark> marks;
  std::vector<uint16_t> depth;
  std::vector<double> rotors;
};

template <class Seq, class T>
void lend(Seq& seq, std::vector<T>& v) {
  seq._maximum = static_cast<uint32_t>(v.size());
  seq._length = static_cast<uint32_t>(v.size());
  seq._buffer = v.empty() ? nullptr : v.data();
  seq._release = false;
}

inline swarm_msgs_Vec3 vec3(ByteReader& in) { return {in.number(), in.number(), in.number()}; }
inline swarm_msgs_Quat quat(ByteReader& in) {
  return {in.number(), in.number(), in.number(), in.number()};
}
template <class E>
E enumeration(ByteReader& in) {
  return static_cast<E>(in.integral<int8_t>());  // also values outside the enum
}

inline swarm_msgs_Odometry odometry(ByteReader& in) {
  swarm_msgs_Odometry s{};
  s.uav_id = in.integral<uint16_t>();
  s.stamp = in.number();
  s.position = vec3(in);
  s.velocity = vec3(in);
  s.orientation = quat(in);
  s.angular_velocity = vec3(in);
  return s;
}

inline swarm_msgs_Trajectory trajectory(ByteReader& in, SampleStorage& st) {
  swarm_msgs_Trajectory s{};
  s.uav_id = in.integral<uint16_t>();
  s.seq = in.integral<uint32_t>();
  s.start_time = in.number();
  s.knot_interval = in.number();
  s.degree = in.integral<uint8_t>();
  st.points.resize(in.up_to(64));
  for (auto& p : st.points) p = vec3(in);
  lend(s.control_points, st.points);
  return s;
}

inline swarm_msgs_Heartbeat heartbeat(ByteReader& in) {
  swarm_msgs_Heartbeat s{};
  s.uav_id = in.integral<uint16_t>();
  s.seq = in.integral<uint32_t>();
  s.stamp = in.number();
  s.state = enumeration<swarm_msgs_AgentState>(in);
  s.is_central = in.boolean();
  s.mission_id = in.integral<uint32_t>();
  s.flight_time_left = in.number();
  s.last_tick = in.integral<uint64_t>();
  s.execute_time = in.number();
  s.execute_seq = in.integral<uint32_t>();
  return s;
}

inline swarm_msgs_Mission mission(ByteReader& in, SampleStorage& st) {
  swarm_msgs_Mission s{};
  s.mission_id = in.integral<uint32_t>();
  s.start_time = in.number();
  st.waypoints.resize(in.up_to(256));
  for (auto& w : st.waypoints) {
    w.poi_id = in.integral<uint32_t>();
    w.position = vec3(in);
    w.planned_arrival = in.number();
    w.window_open = in.number();
    w.window_close = in.number();
    w.service_time = in.number();
  }
  lend(s.waypoints, st.waypoints);
  s.formation.shape = enumeration<swarm_msgs_FormationShape>(in);
  s.formation.scale = in.number();
  st.slots.resize(in.up_to(64));
  for (auto& slot : st.slots) slot = {in.integral<uint16_t>(), vec3(in)};
  lend(s.formation.slots, st.slots);
  s.central_uav_id = in.integral<uint16_t>();
  s.cruise_speed = in.number();
  s.flight_time_budget = in.number();
  s.takeoff_duration = in.number();
  s.cruise_altitude = in.number();
  return s;
}

inline swarm_msgs_Command command(ByteReader& in) {
  swarm_msgs_Command s{};
  s.mission_id = in.integral<uint32_t>();
  s.kind = enumeration<swarm_msgs_CommandKind>(in);
  s.issue_time = in.number();
  s.effective_time = in.number();
  s.seq = in.integral<uint32_t>();
  return s;
}

inline swarm_msgs_Clock clock(ByteReader& in, SampleStorage& st) {
  swarm_msgs_Clock s{};
  s.tick = in.integral<uint64_t>();
  s.sim_time = in.number();
  s.dt = in.number();
  s.lockstep = in.boolean();
  st.marks.resize(in.up_to(64));
  for (auto& m : st.marks) m = {in.integral<uint16_t>(), in.integral<uint32_t>()};
  lend(s.live, st.marks);
  return s;
}

inline swarm_msgs_SimState sim_state(ByteReader& in) {
  swarm_msgs_SimState s{};
  s.uav_id = in.integral<uint16_t>();
  s.tick = in.integral<uint64_t>();
  s.stamp = in.number();
  s.position = vec3(in);
  s.velocity = vec3(in);
  s.orientation = quat(in);
  s.angular_velocity = vec3(in);
  s.specific_force = vec3(in);
  s.flags = in.integral<uint8_t>();
  s.depth_seq = in.integral<uint32_t>();
  return s;
}

// The image's pixel count is the sender's too: up to 4096 pixels from the
// input (a full 640 x 480 frame would only slow the fuzzer down), the
// declared width and height independent of it.
inline swarm_msgs_DepthImage depth_image(ByteReader& in, SampleStorage& st) {
  constexpr uint32_t kMaxPixels = 4096;
  swarm_msgs_DepthImage s{};
  s.uav_id = in.integral<uint16_t>();
  s.seq = in.integral<uint32_t>();
  s.stamp = in.number();
  s.width = in.integral<uint16_t>();
  s.height = in.integral<uint16_t>();
  s.fx = in.number();
  s.fy = in.number();
  s.cx = in.number();
  s.cy = in.number();
  s.camera_position = vec3(in);
  s.camera_orientation = quat(in);
  st.depth.resize(in.up_to(kMaxPixels));
  for (auto& d : st.depth) d = in.integral<uint16_t>();
  lend(s.depth_mm, st.depth);
  return s;
}

inline swarm_msgs_Actuators actuators(ByteReader& in, SampleStorage& st) {
  swarm_msgs_Actuators s{};
  s.uav_id = in.integral<uint16_t>();
  s.tick = in.integral<uint64_t>();
  s.trajectory_seq = in.integral<uint32_t>();
  st.rotors.resize(in.up_to(8));
  for (auto& r : st.rotors) r = in.number();
  lend(s.rotor_speeds, st.rotors);
  return s;
}

inline swarm_msgs_SimEvent sim_event(ByteReader& in) {
  swarm_msgs_SimEvent s{};
  s.tick = in.integral<uint64_t>();
  s.stamp = in.number();
  s.kind = enumeration<swarm_msgs_SimEventKind>(in);
  s.uav_id = in.integral<uint16_t>();
  s.other_uav_id = in.integral<uint16_t>();
  s.obstacle_index = in.integral<int32_t>();
  s.position = vec3(in);
  const uint32_t n = in.up_to(sizeof(s.detail) - 1);
  for (uint32_t i = 0; i < n; ++i) s.detail[i] = in.integral<char>();
  s.detail[n] = '\0';
  return s;
}

}  // namespace swarm::fuzz
