// Checks on dense samples of a trajectory: the gate an optimized plan must
// pass before it is executed, and the on-demand replan trigger.
#pragma once

#include <limits>
#include <span>

#include "swarm/bspline/uniform_bspline.hpp"
#include "swarm/planner/distance_field.hpp"
#include "swarm/planner/peer_prediction.hpp"
#include "swarm/planner/planner_params.hpp"

namespace swarm::planner {

enum class CheckFailure { kNone, kNonFinite, kObstacle, kPeer, kLimits, kAltitude };
const char* to_string(CheckFailure failure);

struct CheckReport {
  CheckFailure failure = CheckFailure::kNone;
  double first_failure_time_s = std::numeric_limits<double>::quiet_NaN();
  double min_obstacle_distance_m = std::numeric_limits<double>::infinity();
  double min_peer_distance_m = std::numeric_limits<double>::infinity();
  double max_speed_mps = 0.0;
  double max_acceleration_mps2 = 0.0;
  double max_jerk_mps3 = 0.0;
  double min_altitude_m = std::numeric_limits<double>::infinity();
  bool ok() const { return failure == CheckFailure::kNone; }
};

// Samples [from_s, spline end] at check.samples_per_segment per segment and
// reports the first violated condition (obstacle distance below
// check.min_obstacle_distance_m, peer distance below
// check.min_peer_distance_m, speed / acceleration / jerk above
// check.limit_factor times the limit, altitude below check.min_altitude_m).
// field may be null (no obstacles).
// Recovery rule: where the trajectory's start is already closer than a
// distance margin, that threshold becomes the start distance less 2 cm, so a
// plan leading out of the margin is accepted (a plan getting closer is not),
// but not below check.floor_obstacle_distance_m / floor_peer_distance_m;
// a start below the floor must lead out without getting any closer (the
// tolerance must not compound over replans).
CheckReport check_trajectory(const bspline::UniformBSpline& spline, double from_s,
                             const DistanceField* field, std::span<const PeerPrediction> peers,
                             const PlannerParams& params);

enum class ReplanTrigger { kNone, kObstacle, kPeer };
const char* to_string(ReplanTrigger trigger);

// Whether the trajectory being executed needs an immediate replan: some
// sample of [now_s, end] comes within obstacle_trigger_distance() of an
// obstacle (within now_s + trigger.near_horizon_s: its near form) or
// within trigger.peer_distance_m of a
// non-dropped peer's predicted position at the same time.
// `accepted_clearance_m` is the plan's obstacle clearance when it was
// accepted (check_trajectory's min_obstacle_distance_m; infinity when
// unknown, e.g. a brake fallback). Cheap: call it every control tick.
ReplanTrigger check_replan_trigger(
    const bspline::UniformBSpline& current, double now_s, const DistanceField* field,
    std::span<const PeerTrajectory> peers, const PlannerParams& params,
    double accepted_clearance_m = std::numeric_limits<double>::infinity());

// The obstacle distance below which a plan accepted with
// `accepted_clearance_m` triggers: trigger.obstacle_distance_m, lowered to
// accepted_clearance_m - trigger.clearance_drop_m for a plan accepted closer
// (near: - trigger.near_clearance_drop_m), never below
// check.min_obstacle_distance_m.
double obstacle_trigger_distance(double accepted_clearance_m, const PlannerParams& params,
                                 bool near = false);

}  // namespace swarm::planner
