#include "swarm/planner/planner_params.hpp"

#include <string>

#include "swarm/bspline/uniform_bspline.hpp"

namespace swarm::planner {
namespace {

constexpr Bounds<double> kNonNegative{0.0, 1e9};
constexpr Bounds<double> kPositiveLength{1e-3, 1e3};  // [m]

template <class P>
void load_child(const ConfigNode& node, const std::string& key, P& params) {
  if (auto child = node.optional_child(key)) params.load(*child);
}

}  // namespace

void SplineParams::load(const ConfigNode& node) {
  node.read("degree", degree, Bounds<int>{3, bspline::kMaxDegree});
  node.read("knot_interval_s", knot_interval_s, Bounds<double>{0.02, 5.0});
  node.read("segment_count", segment_count, Bounds<int>{2, bspline::kMaxControlPoints - 5});
  node.read("samples_per_segment", samples_per_segment, Bounds<int>{1, 32});
  node.reject_unknown_keys();
}

void CollisionParams::load(const ConfigNode& node) {
  node.read("weight", weight, kNonNegative);
  node.read("clearance_m", clearance_m, kPositiveLength);
  node.reject_unknown_keys();
}

void EndpointParams::load(const ConfigNode& node) {
  node.read("position_weight", position_weight, kNonNegative);
  node.read("velocity_weight", velocity_weight, kNonNegative);
  node.read("max_goal_speed_fraction", max_goal_speed_fraction, Bounds<double>{0.05, 1.0});
  node.read("goal_push_steps", goal_push_steps, Bounds<int>{0, 100});
  node.reject_unknown_keys();
}

void LimitParams::load(const ConfigNode& node) {
  node.read("max_speed_mps", max_speed_mps, Bounds<double>{0.1, 50.0});
  node.read("max_acceleration_mps2", max_acceleration_mps2, Bounds<double>{0.1, 100.0});
  node.read("max_jerk_mps3", max_jerk_mps3, Bounds<double>{0.1, 1000.0});
  node.read("speed_weight", speed_weight, kNonNegative);
  node.read("acceleration_weight", acceleration_weight, kNonNegative);
  node.read("jerk_weight", jerk_weight, kNonNegative);
  node.read("exponent_cap", exponent_cap, Bounds<double>{0.1, 20.0});
  node.reject_unknown_keys();
}

void FormationTermParams::load(const ConfigNode& node) {
  node.read("weight", weight, kNonNegative);
  node.reject_unknown_keys();
}

void AvoidanceParams::load(const ConfigNode& node) {
  node.read("weight", weight, kNonNegative);
  node.read("distance_m", distance_m, kPositiveLength);
  node.reject_unknown_keys();
}

void SmoothnessParams::load(const ConfigNode& node) {
  node.read("jerk_weight", jerk_weight, kNonNegative);
  node.reject_unknown_keys();
}

void AltitudeParams::load(const ConfigNode& node) {
  node.read("weight", weight, kNonNegative);
  node.read("max_deviation_m", max_deviation_m, Bounds<double>{0.0, 100.0});
  node.read("min_altitude_m", min_altitude_m, Bounds<double>{0.0, 100.0});
  node.read("hold_weight", hold_weight, kNonNegative);
  node.reject_unknown_keys();
}

void TrackingParams::load(const ConfigNode& node) {
  node.read("weight", weight, kNonNegative);
  node.read("clear_ramp_m", clear_ramp_m, kPositiveLength);
  node.read("engage_gap_m", engage_gap_m, kPositiveLength);
  node.read("release_gap_m", release_gap_m, kPositiveLength);
  node.reject_unknown_keys();
}

void VisibilityParams::load(const ConfigNode& node) {
  node.read("weight", weight, kNonNegative);
  node.read("half_fov_rad", half_fov_rad, Bounds<double>{0.01, 3.1416});
  node.read("yaw_rate_radps", yaw_rate_radps, Bounds<double>{0.0, 100.0});
  node.read("free_speed_mps", free_speed_mps, Bounds<double>{0.0, 100.0});
  node.reject_unknown_keys();
}

void RecoveryParams::load(const ConfigNode& node) {
  node.read("after_failures", after_failures, Bounds<int>{0, 1000});
  node.read("margin_m", margin_m, Bounds<double>{0.0, 50.0});
  node.read("clearance_m", clearance_m, Bounds<double>{0.0, 10.0});
  node.read("max_expansions", max_expansions, Bounds<int>{1, 10000000});
  node.read("min_progress_m", min_progress_m, Bounds<double>{0.0, 100.0});
  node.read("keep_hop", keep_hop);
  node.reject_unknown_keys();
}

void OptimizerParams::load(const ConfigNode& node) {
  node.read("penalty_rounds", penalty_rounds, Bounds<int>{0, 10});
  node.read("penalty_growth", penalty_growth, Bounds<double>{1.0, 100.0});
  node.read("max_iterations", max_iterations, Bounds<int>{1, 10000});
  node.read("max_evaluations", max_evaluations, Bounds<int>{2, 100000});
  node.read("memory", memory, Bounds<int>{1, 64});
  node.read("gradient_tolerance", gradient_tolerance, Bounds<double>{0.0, 1e3});
  node.read("relative_decrease_tolerance", relative_decrease_tolerance, Bounds<double>{0.0, 1.0});
  node.read("stall_speed_mps", stall_speed_mps, Bounds<double>{0.0, 100.0});
  node.read("compare_guesses", compare_guesses);
  node.read("rescue_hop_m", rescue_hop_m, Bounds<double>{0.0, 50.0});
  node.reject_unknown_keys();
}

void CheckParams::load(const ConfigNode& node) {
  node.read("min_obstacle_distance_m", min_obstacle_distance_m, Bounds<double>{0.0, 100.0});
  node.read("min_peer_distance_m", min_peer_distance_m, Bounds<double>{0.0, 100.0});
  node.read("limit_factor", limit_factor, Bounds<double>{1.0, 10.0});
  node.read("min_altitude_m", min_altitude_m, Bounds<double>{0.0, 100.0});
  node.read("floor_obstacle_distance_m", floor_obstacle_distance_m, Bounds<double>{0.0, 100.0});
  node.read("floor_peer_distance_m", floor_peer_distance_m, Bounds<double>{0.0, 100.0});
  node.read("emergency_limit_factor", emergency_limit_factor, Bounds<double>{1.0, 10.0});
  node.read("samples_per_segment", samples_per_segment, Bounds<int>{1, 100});
  node.reject_unknown_keys();
}

void TriggerParams::load(const ConfigNode& node) {
  node.read("obstacle_distance_m", obstacle_distance_m, Bounds<double>{0.0, 100.0});
  node.read("peer_distance_m", peer_distance_m, Bounds<double>{0.0, 100.0});
  node.read("clearance_drop_m", clearance_drop_m, Bounds<double>{0.0, 10.0});
  node.read("near_horizon_s", near_horizon_s, Bounds<double>{0.0, 100.0});
  node.read("near_clearance_drop_m", near_clearance_drop_m, Bounds<double>{0.0, 10.0});
  node.reject_unknown_keys();
}

void PeerParams::load(const ConfigNode& node) {
  node.read("stale_age_s", stale_age_s, Bounds<double>{0.0, 60.0});
  node.read("drop_age_s", drop_age_s, Bounds<double>{0.0, 600.0});
  node.reject_unknown_keys();
}

void FallbackParams::load(const ConfigNode& node) {
  node.read("brake_deceleration_mps2", brake_deceleration_mps2, Bounds<double>{0.1, 50.0});
  node.reject_unknown_keys();
}

void PlannerParams::load(const ConfigNode& node) {
  load_child(node, "spline", spline);
  load_child(node, "collision", collision);
  load_child(node, "endpoint", endpoint);
  load_child(node, "limits", limits);
  load_child(node, "formation", formation);
  load_child(node, "avoidance", avoidance);
  load_child(node, "smoothness", smoothness);
  load_child(node, "altitude", altitude);
  load_child(node, "tracking", tracking);
  load_child(node, "visibility", visibility);
  load_child(node, "optimizer", optimizer);
  load_child(node, "guide", guide);
  load_child(node, "recovery", recovery);
  load_child(node, "check", check);
  load_child(node, "trigger", trigger);
  load_child(node, "peers", peers);
  load_child(node, "fallback", fallback);
  node.reject_unknown_keys();
}

void PlannerParams::validate() const {
  auto fail = [](const std::string& what) { throw ConfigError("planner parameters: " + what); };
  if (!(tracking.release_gap_m > tracking.engage_gap_m)) {
    fail("tracking.release_gap_m must exceed tracking.engage_gap_m");
  }
  if (spline.segment_count + spline.degree > bspline::kMaxControlPoints) {
    fail("spline.segment_count + spline.degree must be <= 64 (swarm/trajectory bound)");
  }
  if (check.min_obstacle_distance_m > collision.clearance_m) {
    fail(
        "check.min_obstacle_distance_m must be <= collision.clearance_m (tau): the cost "
        "would accept plans the check rejects");
  }
  if (check.min_peer_distance_m > avoidance.distance_m) {
    fail("check.min_peer_distance_m must be <= avoidance.distance_m (D_r)");
  }
  if (trigger.obstacle_distance_m > collision.clearance_m) {
    fail("trigger.obstacle_distance_m must be <= collision.clearance_m (tau)");
  }
  if (trigger.peer_distance_m > avoidance.distance_m) {
    fail("trigger.peer_distance_m must be <= avoidance.distance_m (D_r)");
  }
  if (trigger.obstacle_distance_m < check.min_obstacle_distance_m ||
      trigger.peer_distance_m < check.min_peer_distance_m) {
    fail("trigger distances must be >= the check distances (replan before the check fails)");
  }
  if (trigger.near_clearance_drop_m > trigger.clearance_drop_m) {
    fail("trigger.near_clearance_drop_m must be <= trigger.clearance_drop_m");
  }
  if (check.floor_obstacle_distance_m > check.min_obstacle_distance_m ||
      check.floor_peer_distance_m > check.min_peer_distance_m) {
    fail("check floors must be <= the check distances (min_obstacle/min_peer_distance_m)");
  }
  if (check.emergency_limit_factor < check.limit_factor) {
    fail("check.emergency_limit_factor must be >= check.limit_factor");
  }
  if (guide.clearance_m < check.min_obstacle_distance_m) {
    fail(
        "guide.clearance_m must be >= check.min_obstacle_distance_m (the guess must pass the "
        "check)");
  }
  if (recovery.clearance_m < check.min_obstacle_distance_m) {
    fail("recovery.clearance_m must be >= check.min_obstacle_distance_m");
  }
  if (recovery.margin_m < guide.margin_m) fail("recovery.margin_m must be >= guide.margin_m");
  if (check.min_altitude_m > altitude.min_altitude_m) {
    fail("check.min_altitude_m must be <= altitude.min_altitude_m (the cost's floor)");
  }
  if (peers.drop_age_s < peers.stale_age_s) fail("peers.drop_age_s must be >= peers.stale_age_s");
  if (optimizer.max_evaluations < optimizer.max_iterations) {
    fail("optimizer.max_evaluations must be >= optimizer.max_iterations");
  }
}

PlannerParams load_planner_params(const std::string& path) {
  PlannerParams params;
  params.load(ConfigNode::load_file(path));
  try {
    params.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
  return params;
}

}  // namespace swarm::planner
