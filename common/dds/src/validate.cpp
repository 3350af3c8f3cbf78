#include "swarm/dds/validate.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "swarm/bspline/segment_basis.hpp"
#include "swarm/dds/convert.hpp"
#include "swarm/mapshare/map_update.hpp"

namespace swarm::dds {
namespace {

// Collects the first problem found; each check is a no-op once one failed.
class Check {
 public:
  explicit Check(const SampleLimits& l) : l_(l) {}

  Check& finite(const char* field, double v) {
    if (!bad_ && !std::isfinite(v)) fail(field, "is not finite", v);
    return *this;
  }
  Check& range(const char* field, double v, double lo, double hi) {
    finite(field, v);
    if (!bad_ && (v < lo || v > hi)) {
      std::ostringstream s;
      s << "is outside [" << lo << ", " << hi << "]";
      fail(field, s.str(), v);
    }
    return *this;
  }
  Check& time(const char* field, double v) { return range(field, v, 0.0, l_.max_time_s); }
  Check& position(const char* field, const swarm_msgs_Vec3& p) {
    const double m = l_.max_abs_position_m;
    return range(field, p.x, -m, m).range(field, p.y, -m, m).range(field, p.z, -m, m);
  }
  Check& velocity(const char* field, const swarm_msgs_Vec3& v) {
    finite(field, v.x).finite(field, v.y).finite(field, v.z);
    if (!bad_) range(field, std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z), 0.0, l_.max_speed_mps);
    return *this;
  }
  Check& rate(const char* field, const swarm_msgs_Vec3& w) {
    const double m = l_.max_angular_rate_rps;
    return range(field, w.x, -m, m).range(field, w.y, -m, m).range(field, w.z, -m, m);
  }
  Check& quaternion(const char* field, const swarm_msgs_Quat& q) {
    finite(field, q.w).finite(field, q.x).finite(field, q.y).finite(field, q.z);
    if (!bad_) {
      const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
      if (std::abs(n2 - 1.0) > l_.quaternion_norm_tolerance)
        fail(field, "is not a unit quaternion", n2);
    }
    return *this;
  }
  Check& uav_id(const char* field, uint16_t id, bool zero_allowed = false) {
    if (!bad_ && !(id >= 1 && id <= l_.max_uav_id) && !(zero_allowed && id == 0)) {
      fail(field, "is not a known UAV id (1.." + std::to_string(l_.max_uav_id) + ")", id);
    }
    return *this;
  }
  Check& that(bool ok, const char* field, const std::string& what) {
    if (!bad_ && !ok) {
      bad_ = true;
      reason_ = std::string(field) + " " + what;
    }
    return *this;
  }
  // Takes the field by reference and reads its bytes: a sender may put any
  // integer there, and loading one outside the enumeration as the enum type
  // is undefined behaviour (UBSan's -fsanitize=enum reports it).
  template <class E>
  Check& enumeration(const char* field, const E& v, E last) {
    const long long raw = enumerator_value(v);
    return that(raw >= 0 && raw <= static_cast<long long>(last), field,
                "is not a known enumerator (" + std::to_string(raw) + ")");
  }

  std::optional<std::string> result() const {
    return bad_ ? std::optional<std::string>(reason_) : std::nullopt;
  }

 private:
  void fail(const char* field, const std::string& what, double v) {
    bad_ = true;
    std::ostringstream s;
    s << field << " " << what << " (value " << v << ")";
    reason_ = s.str();
  }

  const SampleLimits& l_;
  bool bad_ = false;
  std::string reason_;
};

}  // namespace

SampleLimits swarm_limits(int count) {
  SampleLimits l;
  l.max_uav_id = static_cast<uint16_t>(count);
  return l;
}

std::optional<std::string> validate_sample(const swarm_msgs_Odometry& s, const SampleLimits& l) {
  Check c(l);
  c.uav_id("uav_id", s.uav_id).time("stamp", s.stamp).position("position", s.position);
  c.velocity("velocity", s.velocity).quaternion("orientation", s.orientation);
  c.rate("angular_velocity", s.angular_velocity);
  return c.result();
}

std::optional<std::string> validate_sample(const swarm_msgs_Trajectory& s, const SampleLimits& l) {
  Check c(l);
  c.uav_id("uav_id", s.uav_id).time("start_time", s.start_time);
  c.range("knot_interval", s.knot_interval, 1e-3, 10.0);
  // The receivers' spline (bspline::from_message) takes these degrees; a
  // wider bound here let through samples every receiver then dropped.
  c.that(s.degree >= bspline::kMinDegree && s.degree <= bspline::kMaxDegree, "degree",
         "must be in [" + std::to_string(bspline::kMinDegree) + ", " +
             std::to_string(bspline::kMaxDegree) + "]");
  c.that(s.control_points._length <= swarm_msgs_MAX_CONTROL_POINTS, "control_points",
         "exceeds the bound");
  c.that(s.control_points._length > s.degree, "control_points", "must outnumber the degree");
  for (uint32_t i = 0; i < s.control_points._length; ++i) {
    c.position("control_points[i]", s.control_points._buffer[i]);
  }
  return c.result();
}

std::optional<std::string> validate_sample(const swarm_msgs_Heartbeat& s, const SampleLimits& l) {
  Check c(l);
  c.uav_id("uav_id", s.uav_id).time("stamp", s.stamp);
  c.enumeration("state", s.state, swarm_msgs_AGENT_REJECTED);
  c.that(strnlen(s.detail, sizeof s.detail) < sizeof s.detail, "detail", "is not terminated");
  c.range("flight_time_left", s.flight_time_left, -l.max_time_s, l.max_time_s);
  // -1 (Heartbeat::kNoExecute): no EXECUTE taken yet.
  c.range("execute_time", s.execute_time, -1.0, l.max_time_s);
  return c.result();
}

std::optional<std::string> validate_sample(const swarm_msgs_Mission& s, const SampleLimits& l) {
  Check c(l);
  c.that(s.mission_id > 0, "mission_id", "must be > 0");
  c.time("start_time", s.start_time);
  c.that(s.waypoints._length >= 1 && s.waypoints._length <= swarm_msgs_MAX_WAYPOINTS, "waypoints",
         "must hold 1.." + std::to_string(swarm_msgs_MAX_WAYPOINTS) + " entries");
  for (uint32_t i = 0; i < s.waypoints._length; ++i) {
    const swarm_msgs_Waypoint& w = s.waypoints._buffer[i];
    c.position("waypoints[i].position", w.position);
    c.time("waypoints[i].planned_arrival", w.planned_arrival);
    c.time("waypoints[i].window_open", w.window_open)
        .time("waypoints[i].window_close", w.window_close);
    c.that(w.window_open <= w.window_close, "waypoints[i]", "window closes before it opens");
    c.range("waypoints[i].service_time", w.service_time, 0.0, l.max_time_s);
  }
  c.enumeration("formation.shape", s.formation.shape, swarm_msgs_SHAPE_CUSTOM);
  c.range("formation.scale", s.formation.scale, 0.0, l.max_abs_position_m);
  c.that(s.formation.slots._length >= 1 && s.formation.slots._length <= swarm_msgs_MAX_UAVS,
         "formation.slots", "must hold 1.." + std::to_string(swarm_msgs_MAX_UAVS) + " entries");
  bool central_in_slots = false;
  for (uint32_t i = 0; i < s.formation.slots._length; ++i) {
    const swarm_msgs_FormationSlot& slot = s.formation.slots._buffer[i];
    c.uav_id("formation.slots[i].uav_id", slot.uav_id)
        .position("formation.slots[i].offset", slot.offset);
    for (uint32_t j = 0; j < i; ++j) {
      c.that(s.formation.slots._buffer[j].uav_id != slot.uav_id, "formation.slots",
             "assigns a UAV twice (UAV " + std::to_string(slot.uav_id) + ")");
    }
    central_in_slots = central_in_slots || slot.uav_id == s.central_uav_id;
  }
  c.uav_id("central_uav_id", s.central_uav_id);
  c.that(central_in_slots, "central_uav_id", "is not one of the formation's slots");
  c.range("cruise_speed", s.cruise_speed, 1e-3, l.max_speed_mps);
  c.range("flight_time_budget", s.flight_time_budget, 0.0, l.max_time_s);
  c.range("takeoff_duration", s.takeoff_duration, 0.0, l.max_time_s);
  c.range("cruise_altitude", s.cruise_altitude, 0.0, l.max_abs_position_m);
  c.that(s.standby_ids._length <= swarm_msgs_MAX_UAVS, "standby_ids", "exceeds the bound");
  for (uint32_t i = 0; i < s.standby_ids._length; ++i) {
    const uint16_t id = s.standby_ids._buffer[i];
    c.uav_id("standby_ids[i]", id);
    for (uint32_t k = 0; k < s.formation.slots._length; ++k) {
      c.that(s.formation.slots._buffer[k].uav_id != id, "standby_ids",
             "lists a UAV that has a formation slot (UAV " + std::to_string(id) + ")");
    }
  }
  return c.result();
}

std::optional<std::string> validate_sample(const swarm_msgs_Command& s, const SampleLimits& l) {
  Check c(l);
  c.that(s.mission_id > 0, "mission_id", "must be > 0");
  c.enumeration("kind", s.kind, swarm_msgs_CMD_LAND);
  c.time("issue_time", s.issue_time).time("effective_time", s.effective_time);
  return c.result();
}

std::optional<std::string> validate_sample(const swarm_msgs_Clock& s, const SampleLimits& l) {
  Check c(l);
  c.that(s.tick >= 1, "tick", "must be >= 1");
  c.time("sim_time", s.sim_time).range("dt", s.dt, 1e-5, 1.0);
  c.that(s.live._length <= swarm_msgs_MAX_UAVS, "live", "exceeds the bound");
  for (uint32_t i = 0; i < s.live._length; ++i)
    c.uav_id("live[i].uav_id", s.live._buffer[i].uav_id);
  // One entry per UAV: a reader looks each id up once.
  bool unique = true;
  for (uint32_t i = 0; i < s.live._length && unique; ++i) {
    for (uint32_t j = i + 1; j < s.live._length && unique; ++j)
      unique = s.live._buffer[i].uav_id != s.live._buffer[j].uav_id;
  }
  c.that(unique, "live", "lists a uav id twice");
  return c.result();
}

std::optional<std::string> validate_sample(const swarm_msgs_SimState& s, const SampleLimits& l) {
  Check c(l);
  c.uav_id("uav_id", s.uav_id).time("stamp", s.stamp).position("position", s.position);
  c.velocity("velocity", s.velocity).quaternion("orientation", s.orientation);
  c.rate("angular_velocity", s.angular_velocity);
  // Specific force bound: 100 g covers any crash transient.
  constexpr double kMaxSpecificForce = 100.0 * 9.81;
  c.range("specific_force.x", s.specific_force.x, -kMaxSpecificForce, kMaxSpecificForce);
  c.range("specific_force.y", s.specific_force.y, -kMaxSpecificForce, kMaxSpecificForce);
  c.range("specific_force.z", s.specific_force.z, -kMaxSpecificForce, kMaxSpecificForce);
  return c.result();
}

std::optional<std::string> validate_sample(const swarm_msgs_DepthImage& s, const SampleLimits& l) {
  Check c(l);
  c.uav_id("uav_id", s.uav_id).time("stamp", s.stamp);
  c.that(s.width > 0 && s.height > 0, "width/height", "must be positive");
  c.that(static_cast<uint64_t>(s.width) * s.height == s.depth_mm._length, "depth_mm",
         "length does not equal width * height");
  c.range("fx", s.fx, 1.0, 1e5).range("fy", s.fy, 1.0, 1e5);
  c.range("cx", s.cx, 0.0, s.width).range("cy", s.cy, 0.0, s.height);
  c.position("camera_position", s.camera_position)
      .quaternion("camera_orientation", s.camera_orientation);
  return c.result();
}

std::optional<std::string> validate_sample(const swarm_msgs_Actuators& s, const SampleLimits& l) {
  Check c(l);
  c.uav_id("uav_id", s.uav_id);
  c.that(s.rotor_speeds._length >= 1 && s.rotor_speeds._length <= swarm_msgs_MAX_ROTORS,
         "rotor_speeds", "must hold 1.." + std::to_string(swarm_msgs_MAX_ROTORS) + " entries");
  for (uint32_t i = 0; i < s.rotor_speeds._length; ++i) {
    c.range("rotor_speeds[i]", s.rotor_speeds._buffer[i], 0.0, l.max_rotor_speed_rps);
  }
  return c.result();
}

std::optional<std::string> validate_sample(const swarm_msgs_SimEvent& s, const SampleLimits& l) {
  Check c(l);
  c.time("stamp", s.stamp).enumeration("kind", s.kind, swarm_msgs_EVENT_SIM_END);
  c.uav_id("uav_id", s.uav_id, true).uav_id("other_uav_id", s.other_uav_id, true);
  c.position("position", s.position);
  return c.result();
}

std::optional<std::string> validate_sample(const swarm_msgs_MapUpdate& s, const SampleLimits& l) {
  Check c(l);
  c.uav_id("uav_id", s.uav_id).that(s.seq >= 1, "seq", "must start at 1").time("stamp", s.stamp);
  c.position("camera_position", s.camera_position)
      .quaternion("camera_orientation", s.camera_orientation);
  // Voxel edges from 1 mm to 10 m cover any depth-camera map.
  constexpr double kMinResolution = 1e-3;
  constexpr double kMaxResolution = 10.0;
  c.range("resolution", s.resolution, kMinResolution, kMaxResolution);
  // The box's corners are positions: inside the position bound.
  const swarm_msgs_Index3& o = s.origin;
  if (std::isfinite(s.resolution) && s.resolution >= kMinResolution) {
    const double lo = -l.max_abs_position_m / s.resolution;
    const double hi = l.max_abs_position_m / s.resolution;
    c.range("origin.x", o.x, lo, hi - s.size_x).range("origin.y", o.y, lo, hi - s.size_y);
    c.range("origin.z", o.z, lo, hi - s.size_z);
  }
  c.that(s.size_x >= 1 && s.size_y >= 1 && s.size_z >= 1, "size_x/size_y/size_z",
         "must be at least 1");
  const uint64_t voxels = static_cast<uint64_t>(s.size_x) * s.size_y * s.size_z;
  c.that(voxels <= mapshare::kMaxBoxVoxels, "size_x/size_y/size_z",
         "span more voxels than the limit (" + std::to_string(voxels) + ", limit " +
             std::to_string(mapshare::kMaxBoxVoxels) + ")");
  const uint64_t bytes = static_cast<uint64_t>(s.occupied_runs._length) + s.free_runs._length;
  c.that(bytes <= swarm_msgs_MAX_MAP_UPDATE_BYTES, "occupied_runs/free_runs",
         "hold more bytes than the limit (" + std::to_string(bytes) + ", limit " +
             std::to_string(swarm_msgs_MAX_MAP_UPDATE_BYTES) + ")");
  c.that(static_cast<uint64_t>(s.occupied_voxels) + s.free_voxels <= voxels,
         "occupied_voxels/free_voxels", "exceed the box's voxels");
  // One varint pair (at least 2 bytes) lists at most a whole run; an empty
  // stream lists none.
  c.that((s.occupied_voxels == 0) == (s.occupied_runs._length == 0), "occupied_voxels",
         "disagrees with an empty or non-empty occupied_runs");
  c.that((s.free_voxels == 0) == (s.free_runs._length == 0), "free_voxels",
         "disagrees with an empty or non-empty free_runs");
  return c.result();
}

std::string reject_kind(std::string_view reason) {
  const std::size_t open = reason.find(" (");
  return std::string(reason.substr(0, open));
}

bool RejectCounter::record(std::string_view topic, const std::string& reason) {
  ++total_;
  last_reason_ = reason;
  auto t = per_topic_.find(topic);
  if (t == per_topic_.end()) t = per_topic_.emplace(std::string(topic), 0).first;
  ++t->second;
  std::pair<std::string, std::string> key(std::string(topic), reject_kind(reason));
  auto k = per_kind_.find(key);
  if (k != per_kind_.end()) {
    ++k->second;
    return false;
  }
  if (per_kind_.size() >= kMaxKinds) key.second = kOtherKinds;
  auto [it, inserted] = per_kind_.emplace(std::move(key), 0);
  ++it->second;
  return inserted;
}

uint64_t RejectCounter::count(const std::string& topic) const {
  auto it = per_topic_.find(topic);
  return it == per_topic_.end() ? 0 : it->second;
}

std::vector<RejectKindCount> RejectCounter::kinds() const {
  std::vector<RejectKindCount> out;
  out.reserve(per_kind_.size());
  for (const auto& [key, n] : per_kind_) out.push_back({key.first, key.second, n});
  return out;
}

void RejectLog::set_process(std::string process) {
  std::lock_guard lock(mutex_);
  process_ = std::move(process);
}

void RejectLog::record(std::string_view topic, const std::string& reason) {
  std::lock_guard lock(mutex_);
  if (counter_.record(topic, reason)) {
    spdlog::warn("{}{}rejected sample on {}: {} (the first of its kind; the others are counted)",
                 process_, process_.empty() ? "" : ": ", topic, reason);
  }
}

uint64_t RejectLog::total() const {
  std::lock_guard lock(mutex_);
  return counter_.total();
}

std::vector<RejectKindCount> RejectLog::kinds() const {
  std::lock_guard lock(mutex_);
  return counter_.kinds();
}

void RejectLog::log_summary() const {
  std::lock_guard lock(mutex_);
  const char* sep = process_.empty() ? "" : ": ";
  spdlog::info("{}{}rejected samples: {} in total", process_, sep, counter_.total());
  for (const RejectKindCount& k : counter_.kinds()) {
    spdlog::info("{}{}rejected samples on {}, {}: {}", process_, sep, k.topic, k.kind, k.count);
  }
}

}  // namespace swarm::dds
