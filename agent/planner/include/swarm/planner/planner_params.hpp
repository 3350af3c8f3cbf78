// Parameters of the local B-spline planner (paper Sec. III-C, Eq. 1-6), read
// from config/planner/local_planner.yaml. Every key is optional; the defaults
// below are the documented values. Units are in the comments.
#pragma once

#include "swarm/common/config.hpp"
#include "swarm/planner/guide_path.hpp"

namespace swarm::planner {

struct SplineParams {
  int degree = 3;                // cubic (paper); 3..5 supported (jerk must exist)
  double knot_interval_s = 0.4;  // T: knot interval = the paper's segment time [s]
  int segment_count = 8;         // K: segments in the horizon (horizon = K T = 3.2 s)
  // Midpoint quadrature samples per segment for the integrals of L_c, L_s,
  // the smoothness term and the samples of L_fa.
  int samples_per_segment = 4;
  void load(const ConfigNode& node);
};

struct CollisionParams {
  double weight = 80.0;      // lambda_c [1/(m^2 s)]
  double clearance_m = 0.6;  // tau: distances below it are penalized [m]
  void load(const ConfigNode& node);
};

struct EndpointParams {
  double position_weight = 4.0;  // lambda_p [1/m^2]
  double velocity_weight = 1.0;  // lambda_v [s^2/m^2]
  // The target is kept within this fraction of max_speed * horizon of the
  // current position (see reachable_goal in local_planner.hpp) [-].
  double max_goal_speed_fraction = 0.7;
  // When the reference's endpoint lies closer than tau to an obstacle (the
  // global reference is planned without obstacles and may cross a tree),
  // it is moved along the distance gradient until it is tau clear, so that
  // the optimizer is not pulled into the obstacle; at most this many steps
  // (0: off).
  int goal_push_steps = 8;
  void load(const ConfigNode& node);
};

// Soft limits (Eq. 4). The barrier is evaluated on the relative excess of the
// squared magnitude, x = |p^(r)|^2 / max^2 - 1, as b(x) = e^x - 1 - x for
// 0 < x <= exponent_cap and its second-order Taylor continuation beyond (see
// cost_terms.hpp for why).
struct LimitParams {
  double max_speed_mps = 3.0;          // [m/s]
  double max_acceleration_mps2 = 4.0;  // [m/s^2]
  double max_jerk_mps3 = 12.0;         // [m/s^3]
  double speed_weight = 30.0;          // [1/s]
  double acceleration_weight = 30.0;   // [1/s]
  double jerk_weight = 3.0;            // [1/s]
  double exponent_cap = 4.0;           // x beyond which the barrier turns quadratic [-]
  void load(const ConfigNode& node);
};

struct FormationTermParams {
  double weight = 20.0;  // lambda_fs [-] (f is dimensionless)
  void load(const ConfigNode& node);
};

struct AvoidanceParams {
  double weight = 40.0;     // lambda_fa [1/m^6]
  double distance_m = 1.5;  // D_r: clearance to the peers' trajectories [m]
  void load(const ConfigNode& node);
};

struct SmoothnessParams {
  // lambda_j [s^5/m^2] on the integral of |jerk|^2 (Fast-Planner family,
  // Zhou et al. 2019; not in the paper's Eq. 1): without it the endpoint term
  // alone leaves the interior of the horizon free and the optimum wiggles.
  double jerk_weight = 0.02;
  void load(const ConfigNode& node);
};

// Altitude corridor (not in the paper's Eq. 1): the formation metric is
// invariant to 3D rotations and L_c sees no ground, so without it a UAV may
// tilt the formation plane or dodge a tree downward into the ground. The
// plan is asked to stay within max_deviation_m of its reference altitude and
// never below min_altitude_m, with lambda_alt * integral of the squared
// excess. Inside the band a weaker pull, lambda_hold * integral of
// (z - z_ref)^2, brings it back to the reference altitude: the band alone
// leaves the swarm free to fly tilted anywhere in it, and a central UAV low
// in the band can miss a POI's 1 m arrival sphere in z. Off by default: on
// the paper seeds tried it was no better than the band alone (formation
// deviation and clearance; docs/flight-quality.md).
struct AltitudeParams {
  double weight = 50.0;          // lambda_alt [1/(m^2 s)]
  double max_deviation_m = 1.0;  // band half-width around the reference's z [m]
  double min_altitude_m = 1.0;   // floor of the band above the ground (z = 0) [m]
  double hold_weight = 0.0;      // lambda_hold [1/(m^2 s)], pull to the reference's z (floored)
  void load(const ConfigNode& node);
};

// Reference tracking (not in the paper's Eq. 1): L_ep pulls only the plan's
// end toward the global reference, so between t0 and t_f nothing but
// smoothness holds the plan to it: after a trunk the plan returns late and
// wide, and a plan behind its reference in time is not pulled to catch up
// before t_f. The pull along the horizon,
//   L_tr = lambda_tr sum_k h |p_k - p_glob(t_k)|^2,
// lets the collision term move the plan off the reference only where an
// obstacle is near. The global reference is planned without the obstacles
// and runs through trunks: where its point at t_k lies within
// collision.clearance_m of an obstacle the pull is off (the plan must find
// its own way around), and it grows linearly to full strength over
// clear_ramp_m beyond; otherwise a strong pull holds plans against the
// trunk it should pass and the check rejects them. The pull keeps a UAV on
// its track; it does not bring back one that fell far behind or aside
// (its reference then lies metres ahead, and pulling there asks for more
// than the limits allow, so every plan fails the check): at a distance
// from the reference at t0 beyond engage_gap_m it fades, and beyond
// release_gap_m it is off, leaving L_ep to lead the way back. 0 turns it off.
struct TrackingParams {
  double weight = 2.0;         // lambda_tr [1/(m^2 s)] (0: off)
  double clear_ramp_m = 0.5;   // reference clearance beyond tau over which the pull grows [m]
  double engage_gap_m = 1.0;   // full pull while the UAV is this close to its reference [m]
  double release_gap_m = 2.0;  // no pull from this far (> engage_gap_m) [m]
  void load(const ConfigNode& node);
};

// Visibility (not in Eq. 1): the depth camera looks along the UAV's yaw,
// and the yaw turns toward the direction of flight at a bounded rate
// (flight.yaml yaw.max_rate_radps). Flying fast where the camera has not
// looked yet is flying blind (the local map treats unseen space as free,
// so a reversing plan can run sideways into a trunk never observed). At sample
// time t the camera can have turned at most yaw_rate * (t - t0) from its
// heading at t0, so the horizontal velocity should stay within
// half_fov + yaw_rate * (t - t0) of that heading; the speed outside that
// cone, e = |v| cos(alpha) - heading . v, is penalized beyond free_speed:
//   L_vis = lambda_vis sum_k h max(e_k - free_speed, 0)^2.
struct VisibilityParams {
  double weight = 20.0;            // lambda_vis [s/m^2]
  double half_fov_rad = 0.785398;  // half the camera's horizontal FOV [rad] (simworld: 90 deg)
  double yaw_rate_radps =
      3.0;  // the yaw's turn rate [rad/s] (agent flight_manager.yaw.max_rate_radps)
  double free_speed_mps = 0.5;  // speed outside the cone not penalized [m/s]
  void load(const ConfigNode& node);
};

struct OptimizerParams {
  // Penalty rounds: when an attempt's result fails the check on obstacles,
  // limits or peers, the weight of that term is multiplied by
  // penalty_growth and the optimization continues from the result, at most
  // penalty_rounds times per attempt (a soft cost settles where the pulls
  // balance, which can sit a few cm inside the check's margin).
  int penalty_rounds = 2;
  double penalty_growth = 4.0;                // [-]
  int max_iterations = 60;                    // L-BFGS iterations per attempt
  int max_evaluations = 200;                  // cost evaluations per attempt
  int memory = 8;                             // L-BFGS correction pairs
  double gradient_tolerance = 1e-5;           // stop when |grad|_inf below this [cost/m]
  double relative_decrease_tolerance = 1e-7;  // stop when an iteration gains less [-]
  // A warm-started plan slower than this at the end of its first knot interval, with
  // the goal farther than this speed covers in a horizon, is compared with
  // the other guesses; the cheapest passing plan is used [m/s].
  double stall_speed_mps = 0.3;
  // Compare every guess (warm, guided, cold) by its cost and fly the
  // cheapest passing plan, instead of the first that passes [-].
  bool compare_guesses = true;
  // Rescue: when every guess fails and an A* guide exists, one more attempt
  // flies this far along the guide and stops there, without the formation
  // term [m] (0: off). A UAV behind trunks, its slot far ahead, otherwise
  // asks every plan to reach a goal several metres away in the slot's
  // straight direction while the formation term drags it the same way, and
  // every such plan can fail the obstacle check: the short hop to rest
  // along the guide gets it round the trunks first.
  double rescue_hop_m = 2.0;
  void load(const ConfigNode& node);
};

struct CheckParams {
  double min_obstacle_distance_m = 0.4;  // accepted plan keeps this centre distance [m]
  double min_peer_distance_m = 0.7;      // centre distance to peers' trajectories [m]
  double limit_factor = 1.25;            // accepted excess over max speed/acc/jerk [-]
  double min_altitude_m = 0.5;           // accepted plan stays this high above the ground [m]
  // Absolute floors of the recovery rule (trajectory_check.hpp): a plan that
  // starts inside a margin may not get closer than its start, and never
  // closer than these. Without a floor the 2 cm tolerance compounds over
  // replans at every tick (each plan starting where the last one dipped) and
  // walks a UAV into a trunk at up to 2 cm per tick.
  double floor_obstacle_distance_m = 0.35;  // UAV radius 0.3 + 5 cm [m]
  double floor_peer_distance_m = 0.65;      // two radii 0.6 + 5 cm [m]
  // When no plan passes and braking along the current trajectory would hit
  // something, a candidate that keeps every distance but exceeds the limits
  // by up to this factor is flown instead (collision-free beats feasible).
  double emergency_limit_factor = 2.0;  // [-]
  int samples_per_segment = 10;         // dense check samples per segment
  void load(const ConfigNode& node);
};

struct TriggerParams {
  // Immediate replans when the current trajectory comes this close. The
  // issue names tau and D_r; the optimum of the soft costs may rest slightly
  // inside them, so triggering at tau / D_r themselves would replan on every
  // tick. These defaults sit inside (<= tau, <= D_r; validate() checks).
  double obstacle_distance_m = 0.6;  // [m]
  double peer_distance_m = 1.0;      // [m]
  // Beyond near_horizon_s from now, a plan the optimizer accepted closer
  // than obstacle_distance_m (the soft collision cost's optimum in a dense
  // forest) triggers only once its clearance there falls clearance_drop_m
  // below its clearance at acceptance, i.e. once the map has changed, or
  // below check.min_obstacle_distance_m: replanning on the closeness it was
  // accepted with asks the same question again, and the periodic replan
  // revisits that part anyway. One ESDF voxel (0.1 m) of slack absorbs the
  // map's refinement as voxels are seen. Within near_horizon_s (about the
  // time to brake from the speed limit, 3 m/s at 2.5 m/s^2) the same rule
  // holds with near_clearance_drop_m: a close pass is replanned as soon as
  // the map or the flight takes a little of its clearance, but not on every
  // tick for the clearance it was accepted with (a recovery hop accepted at
  // 0.45 m would be replaced, and braked, on the tick after it was found).
  double clearance_drop_m = 0.1;        // [m]
  double near_horizon_s = 1.2;          // [s]
  double near_clearance_drop_m = 0.02;  // [m] (<= clearance_drop_m)
  void load(const ConfigNode& node);
};

struct PeerParams {
  // Age = now - the peer trajectory's start time (its replan time).
  double stale_age_s = 0.5;  // older: no longer trusted to move, held in place [s]
  double drop_age_s = 3.0;   // older: ignored altogether [s]
  void load(const ConfigNode& node);
};

// Recovery (not in the paper): after `after_failures` replans in a row
// without an optimized plan, a wider A* search (larger grid and budget, the
// clearance lowered toward the check's distance) looks for a way round the
// blockage, and the rescue hop (optimizer.rescue_hop_m) flies along it. A
// UAV that braked into a pocket is otherwise asked the same question every
// tick: the regular guide's grid and clearance can see no way out, and every
// guess falls into the same local minimum against the trunk.
struct RecoveryParams {
  int after_failures = 3;       // consecutive failed replans before the search [-] (0: off)
  double margin_m = 8.0;        // grid beyond start and goal [m] (>= guide.margin_m)
  double clearance_m = 0.45;    // free cells keep this distance [m] (>= check distance)
  int max_expansions = 200000;  // A* node budget (a 30 m x 30 m grid has 22 500 cells)
  double min_progress_m = 0.5;  // a blocked goal: end nearer by at least this much [m]
  // A failed replan flies on an unfinished rescue hop that still passes the
  // check instead of braking it or searching again: the hop ends at rest,
  // so it is as safe as the brake, and braking it gives the way out of a
  // pocket up after one replan period. Off by default: the hops are slow
  // (2 m to rest), and flying them on made the dense forest lag more than
  // it freed (docs/flight-quality.md, "Flying on a rescue hop").
  bool keep_hop = false;
  void load(const ConfigNode& node);
};

struct FallbackParams {
  double brake_deceleration_mps2 = 2.5;  // along the current trajectory [m/s^2]
  void load(const ConfigNode& node);
};

struct PlannerParams {
  SplineParams spline;
  CollisionParams collision;
  EndpointParams endpoint;
  LimitParams limits;
  FormationTermParams formation;
  AvoidanceParams avoidance;
  SmoothnessParams smoothness;
  AltitudeParams altitude;
  TrackingParams tracking;
  VisibilityParams visibility;
  OptimizerParams optimizer;
  GuideParams guide;  // A* initial guess around obstacles (guide_path.hpp)
  RecoveryParams recovery;
  CheckParams check;
  TriggerParams trigger;
  PeerParams peers;
  FallbackParams fallback;

  double horizon_s() const { return spline.knot_interval_s * spline.segment_count; }

  void load(const ConfigNode& node);
  // Cross-field checks; throws ConfigError naming the keys.
  void validate() const;
};

// Loads and validates a planner YAML file; throws ConfigError.
PlannerParams load_planner_params(const std::string& path);

}  // namespace swarm::planner
