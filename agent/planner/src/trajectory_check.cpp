#include "swarm/planner/trajectory_check.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace swarm::planner {

const char* to_string(CheckFailure failure) {
  switch (failure) {
    case CheckFailure::kNone:
      return "ok";
    case CheckFailure::kNonFinite:
      return "non-finite";
    case CheckFailure::kObstacle:
      return "obstacle";
    case CheckFailure::kPeer:
      return "peer";
    case CheckFailure::kAltitude:
      return "altitude";
    case CheckFailure::kLimits:
      return "limits";
  }
  return "unknown";
}

const char* to_string(ReplanTrigger trigger) {
  switch (trigger) {
    case ReplanTrigger::kNone:
      return "none";
    case ReplanTrigger::kObstacle:
      return "obstacle";
    case ReplanTrigger::kPeer:
      return "peer";
  }
  return "unknown";
}

namespace {

// How much closer than its starting distance a recovering plan may get [m]:
// room for the distance field's interpolation along a plan that moves away
// tangentially. Every replan may come this much closer, and a UAV inside
// the margin replans every tick, so it is kept to millimetres: 2 cm let
// plans creep to the floor within half a second.
constexpr double kRecoveryTolerance = 0.005;
// Below the floor a plan may not get closer at all, up to rounding [m].
constexpr double kStrictTolerance = 1e-3;

// The distance a plan starting `start_distance` away must keep: the margin;
// inside it the start less the tolerance, but not below the floor; below
// the floor, the start itself (leading out only).
double recovery_threshold(double margin, double floor, double start_distance) {
  if (start_distance - kRecoveryTolerance >= floor) {
    return std::min(margin, start_distance - kRecoveryTolerance);
  }
  return std::min({margin, floor, start_distance - kStrictTolerance});
}

// Sample times of [from_s, end]: `per_segment` per knot interval, end included.
template <class Fn>
void for_each_sample(const bspline::UniformBSpline& spline, double from_s, int per_segment,
                     Fn&& fn) {
  const double start = std::max(from_s, spline.start_time());
  const double end = spline.end_time();
  if (start > end) return;
  const double step = spline.knot_interval() / per_segment;
  const int count = static_cast<int>(std::ceil((end - start) / step));
  for (int k = 0; k <= count; ++k) {
    if (!fn(std::min(start + k * step, end))) return;
  }
}

using AlignedBox = Eigen::AlignedBox3d;

// Slack on the box test for rounding in the spline's weights and in the
// norms [m]: far below any trigger distance, far above double rounding at
// the world's coordinates.
constexpr double kBoxDistanceRounding = 1e-6;

AlignedBox control_point_box(const bspline::UniformBSpline& spline) {
  const Eigen::Matrix3Xd& cp = spline.control_points();
  return AlignedBox(cp.rowwise().minCoeff(), cp.rowwise().maxCoeff());
}

// Euclidean distance between two boxes (0 when they overlap).
double box_distance(const AlignedBox& a, const AlignedBox& b) {
  const Eigen::Vector3d gap =
      (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(Eigen::Vector3d::Zero());
  return gap.norm();
}

}  // namespace

CheckReport check_trajectory(const bspline::UniformBSpline& spline, double from_s,
                             const DistanceField* field, std::span<const PeerPrediction> peers,
                             const PlannerParams& params) {
  CheckReport report;
  if (spline.empty() || !spline.control_points().allFinite()) {
    report.failure = CheckFailure::kNonFinite;
    return report;
  }
  const CheckParams& check = params.check;
  const LimitParams& lim = params.limits;
  // Recovery rule: a UAV already inside a margin (pushed by a disturbance,
  // or a peer that came close) must be able to accept a plan that leads out.
  // The threshold is therefore the smaller of the margin and the current
  // distance less kRecoveryTolerance: such a plan may not get any closer.
  const double start = std::max(from_s, spline.start_time());
  const Eigen::Vector3d start_position = spline.evaluate(start);
  double obstacle_threshold = check.min_obstacle_distance_m;
  if (field) {
    obstacle_threshold =
        recovery_threshold(check.min_obstacle_distance_m, check.floor_obstacle_distance_m,
                           field->query(start_position).distance);
  }
  const double altitude_threshold =
      std::min(check.min_altitude_m, start_position.z() - kRecoveryTolerance);
  std::vector<double> peer_threshold(peers.size(), check.min_peer_distance_m);
  for (std::size_t i = 0; i < peers.size(); ++i) {
    peer_threshold[i] = recovery_threshold(check.min_peer_distance_m, check.floor_peer_distance_m,
                                           (start_position - peers[i].position(start)).norm());
  }
  auto fail = [&report](CheckFailure f, double t) {
    if (report.ok()) {
      report.failure = f;
      report.first_failure_time_s = t;
    }
  };
  // Every sample is visited (no early exit) so the report's extremes describe
  // the whole trajectory.
  for_each_sample(spline, from_s, check.samples_per_segment, [&](double t) {
    const Eigen::Vector3d p = spline.evaluate(t, 0);
    if (field) {
      const double d = field->query(p).distance;
      report.min_obstacle_distance_m = std::min(report.min_obstacle_distance_m, d);
      if (d < obstacle_threshold) fail(CheckFailure::kObstacle, t);
    }
    for (std::size_t i = 0; i < peers.size(); ++i) {
      const double d = (p - peers[i].position(t)).norm();
      report.min_peer_distance_m = std::min(report.min_peer_distance_m, d);
      if (d < peer_threshold[i]) fail(CheckFailure::kPeer, t);
    }
    report.min_altitude_m = std::min(report.min_altitude_m, p.z());
    if (p.z() < altitude_threshold) fail(CheckFailure::kAltitude, t);
    const double v = spline.evaluate(t, 1).norm();
    const double a = spline.evaluate(t, 2).norm();
    const double j = spline.evaluate(t, 3).norm();
    report.max_speed_mps = std::max(report.max_speed_mps, v);
    report.max_acceleration_mps2 = std::max(report.max_acceleration_mps2, a);
    report.max_jerk_mps3 = std::max(report.max_jerk_mps3, j);
    if (v > check.limit_factor * lim.max_speed_mps ||
        a > check.limit_factor * lim.max_acceleration_mps2 ||
        j > check.limit_factor * lim.max_jerk_mps3) {
      fail(CheckFailure::kLimits, t);
    }
    return true;
  });
  return report;
}

double obstacle_trigger_distance(double accepted_clearance_m, const PlannerParams& params,
                                 bool near) {
  const double drop = near ? params.trigger.near_clearance_drop_m : params.trigger.clearance_drop_m;
  return std::min(params.trigger.obstacle_distance_m,
                  std::max(accepted_clearance_m - drop, params.check.min_obstacle_distance_m));
}

ReplanTrigger check_replan_trigger(const bspline::UniformBSpline& current, double now_s,
                                   const DistanceField* field,
                                   std::span<const PeerTrajectory> peers,
                                   const PlannerParams& params, double accepted_clearance_m) {
  if (current.empty()) return ReplanTrigger::kNone;
  const double far_obstacle_distance = obstacle_trigger_distance(accepted_clearance_m, params);
  const double near_obstacle_distance =
      obstacle_trigger_distance(accepted_clearance_m, params, /*near=*/true);
  std::vector<PeerPrediction> predictions = predict_peers(peers, now_s, params.peers);
  // A B-spline stays inside the box of its control points (its basis is a
  // partition of unity with non-negative weights, and evaluation clamps to
  // the domain): a peer whose box is farther from the plan's box than the
  // trigger distance can never trigger, so it is left out of the sampling.
  const AlignedBox own = control_point_box(current);
  std::erase_if(predictions, [&](const PeerPrediction& peer) {
    const AlignedBox box = peer.use == PeerUse::kFresh ? control_point_box(*peer.spline)
                                                       : AlignedBox(peer.held_position);
    return box_distance(own, box) > params.trigger.peer_distance_m + kBoxDistanceRounding;
  });
  ReplanTrigger trigger = ReplanTrigger::kNone;
  // The check's density is enough: a trigger is a coarser question.
  for_each_sample(current, now_s, params.check.samples_per_segment, [&](double t) {
    const Eigen::Vector3d p = current.evaluate(t, 0);
    const double obstacle_distance =
        t - now_s <= params.trigger.near_horizon_s ? near_obstacle_distance : far_obstacle_distance;
    if (field && field->query(p).distance < obstacle_distance) {
      trigger = ReplanTrigger::kObstacle;
      return false;
    }
    for (const auto& peer : predictions) {
      if ((p - peer.position(t)).norm() < params.trigger.peer_distance_m) {
        trigger = ReplanTrigger::kPeer;
        return false;
      }
    }
    return true;
  });
  return trigger;
}

}  // namespace swarm::planner
