// Conversions between the generated wire types and Eigen.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstring>
#include <type_traits>

#include "common.h"

namespace swarm::dds {

inline swarm_msgs_Vec3 to_msg(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline swarm_msgs_Quat to_msg(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline Eigen::Vector3d from_msg(const swarm_msgs_Vec3& v) { return {v.x, v.y, v.z}; }
inline Eigen::Quaterniond from_msg(const swarm_msgs_Quat& q) { return {q.w, q.x, q.y, q.z}; }

// The integer a received sample's enum field holds. A sender may put any
// value there; loading one outside the enumeration as the enum type is
// undefined behaviour, so the field's bytes are read as its underlying type.
template <class E>
long long enumerator_value(const E& field) {
  static_assert(std::is_enum_v<E>);
  std::underlying_type_t<E> raw;
  static_assert(sizeof raw == sizeof field);
  std::memcpy(&raw, &field, sizeof raw);
  return static_cast<long long>(raw);
}

}  // namespace swarm::dds
