// Plain-data form of the swarm/trajectory message (idl/swarm.idl,
// swarm_msgs::Trajectory): what the DDS node copies to and from the
// generated C type. Kept free of DDS so the planner and its tests use it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/bspline/uniform_bspline.hpp"

namespace swarm::bspline {

struct TrajectoryMessage {
  std::uint16_t uav_id = 0;
  std::uint32_t seq = 0;                        // increments with every replan
  double start_time_s = 0.0;                    // s, start of the spline's domain (sim time)
  double knot_interval_s = 0.0;                 // s, > 0
  std::uint8_t degree = 3;                      // 3 = cubic
  std::vector<Eigen::Vector3d> control_points;  // m, world; degree < n <= 64
};

TrajectoryMessage to_message(const UniformBSpline& spline, std::uint16_t uav_id, std::uint32_t seq);

// The spline a received message describes, or nullopt (with the reason in
// `error` when given) if the message is malformed: degree outside 1..5,
// n <= degree or n > 64, knot interval not > 0, or a non-finite value.
std::optional<UniformBSpline> from_message(const TrajectoryMessage& message,
                                           std::string* error = nullptr);

}  // namespace swarm::bspline
