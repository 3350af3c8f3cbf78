// Conversions between the generated wire types and Eigen.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common.h"

namespace swarm::dds {

inline swarm_msgs_Vec3 to_msg(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline swarm_msgs_Quat to_msg(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline Eigen::Vector3d from_msg(const swarm_msgs_Vec3& v) { return {v.x, v.y, v.z}; }
inline Eigen::Quaterniond from_msg(const swarm_msgs_Quat& q) { return {q.w, q.x, q.y, q.z}; }

}  // namespace swarm::dds
