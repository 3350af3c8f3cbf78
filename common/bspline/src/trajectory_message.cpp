#include "swarm/bspline/trajectory_message.hpp"

#include <cmath>

namespace swarm::bspline {

TrajectoryMessage to_message(const UniformBSpline& spline, std::uint16_t uav_id,
                             std::uint32_t seq) {
  TrajectoryMessage message;
  message.uav_id = uav_id;
  message.seq = seq;
  message.start_time_s = spline.start_time();
  message.knot_interval_s = spline.knot_interval();
  message.degree = static_cast<std::uint8_t>(spline.degree());
  message.control_points.reserve(spline.control_point_count());
  for (int i = 0; i < spline.control_point_count(); ++i) {
    message.control_points.push_back(spline.control_points().col(i));
  }
  return message;
}

std::optional<UniformBSpline> from_message(const TrajectoryMessage& message, std::string* error) {
  auto reject = [error](const std::string& why) -> std::optional<UniformBSpline> {
    if (error) *error = why;
    return std::nullopt;
  };
  const int degree = message.degree;
  const int n = static_cast<int>(message.control_points.size());
  if (degree < kMinDegree || degree > kMaxDegree) {
    return reject("degree " + std::to_string(degree) + " outside [1, 5]");
  }
  if (n <= degree || n > kMaxControlPoints) {
    return reject(std::to_string(n) + " control points for degree " + std::to_string(degree) +
                  " (need " + std::to_string(degree + 1) + "..64)");
  }
  if (!(message.knot_interval_s > 0.0) || !std::isfinite(message.knot_interval_s)) {
    return reject("knot interval must be finite and > 0");
  }
  if (!std::isfinite(message.start_time_s)) return reject("start time is not finite");
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < n; ++i) {
    if (!message.control_points[i].allFinite()) {
      return reject("control point " + std::to_string(i) + " is not finite");
    }
    points.col(i) = message.control_points[i];
  }
  return UniformBSpline(degree, message.start_time_s, message.knot_interval_s, std::move(points));
}

}  // namespace swarm::bspline
