# Local B-spline planner (agent/planner, swarm::planner::PlannerParams),
# paper Sec. III-C, Eq. (1)-(6). Every key is optional; the values below are
# the defaults. validate() checks the cross-field rules (see planner_params.hpp).
spline:
  degree: 3                  # cubic uniform B-spline (3..5)
  knot_interval_s: 0.4       # T: knot interval = the paper's segment time [s]
  segment_count: 8           # K: segments per horizon (horizon K*T = 3.2 s)
  samples_per_segment: 4     # midpoint quadrature samples per segment (L_c, L_s, L_fa, smoothness)
collision:                   # L_c = lambda_c * integral of (d - tau)^2 where d < tau (Eq. 2)
  weight: 80.0               # lambda_c [1/(m^2 s)]
  clearance_m: 0.6           # tau [m]: a trunk on the path costs a swerve of radius + tau
endpoint:                    # L_ep (Eq. 3) against the global reference at t_f
  position_weight: 4.0       # lambda_p [1/m^2]
  velocity_weight: 1.0       # lambda_v [s^2/m^2]
  max_goal_speed_fraction: 0.7  # target kept within 0.7 * max_speed * horizon of the UAV [-]
limits:                      # L_s soft limits (Eq. 4), barrier e^x - 1 - x on x = |p^(r)|^2/max^2 - 1
  max_speed_mps: 3.0         # [m/s]
  max_acceleration_mps2: 4.0 # [m/s^2]
  max_jerk_mps3: 12.0        # [m/s^3]
  speed_weight: 30.0         # [1/s]
  acceleration_weight: 30.0  # [1/s]
  jerk_weight: 3.0           # [1/s]
  exponent_cap: 4.0          # x past which the barrier continues quadratically [-]
formation:                   # L_fs = lambda_fs * sum_j f(knot j) (Eq. 5), f of common/formation
  weight: 20.0               # lambda_fs [-]
avoidance:                   # L_fa = lambda_fa * sum max(D_r^2 - |p - p_peer|^2, 0)^3 (Eq. 6)
  weight: 40.0               # lambda_fa [1/m^6]
  distance_m: 1.5            # D_r [m]
smoothness:                  # integral of |jerk|^2 (Fast-Planner family; not in Eq. 1)
  jerk_weight: 0.02          # lambda_j [s^5/m^2]
altitude:                    # lambda_alt * integral of the squared excess outside the band (not in Eq. 1):
  weight: 50.0               # lambda_alt [1/(m^2 s)]; the formation metric is 3D-rotation invariant
  max_deviation_m: 1.0       # band: reference altitude +- this [m]
  min_altitude_m: 1.0        # and never below this above the ground z = 0 [m]
  hold_weight: 0.0           # lambda_hold [1/(m^2 s)]: integral of (z - z_ref)^2 inside the band too
tracking:                    # L_tr = lambda_tr * integral of s |p - p_glob(t)|^2 over the horizon (not in Eq. 1)
  weight: 2.0                # lambda_tr [1/(m^2 s)]; 0 = off
  clear_ramp_m: 0.5          # s = 0 where p_glob(t) is within tau of an obstacle, 1 beyond tau + this [m]
  engage_gap_m: 1.0          # full pull while the UAV is this close to its reference at t0 [m]
  release_gap_m: 2.0         # no pull from this far [m]
visibility:                  # lambda_vis * integral of max(e - free_speed, 0)^2 (not in Eq. 1), e = speed outside
  weight: 20.0               #   the cone the camera can have swept: half_fov + yaw_rate * (t - t0) [s/m^2]
  half_fov_rad: 0.785398     # half the camera's horizontal FOV [rad] (simworld camera: 90 deg)
  yaw_rate_radps: 3.0        # yaw turn rate [rad/s] (agent flight_manager.yaw.max_rate_radps)
  free_speed_mps: 0.5        # speed outside the cone left free [m/s]
optimizer:                   # L-BFGS with strong-Wolfe line search
  penalty_rounds: 2          # on a failed check: raise the violated term's weight, continue
  penalty_growth: 4.0        # weight multiplier per round [-]
  max_iterations: 60         # per attempt (warm start, then cold start if rejected)
  max_evaluations: 200       # cost evaluations per attempt
  memory: 8                  # correction pairs
  gradient_tolerance: 1.0e-5 # |grad|_inf to stop [cost/m]
  relative_decrease_tolerance: 1.0e-7
  stall_speed_mps: 0.3       # warm plan slower than this at its first knot, goal far: compare all guesses [m/s]
  compare_guesses: true      # fly the cheapest passing guess, not the first that passes
  rescue_hop_m: 2.0          # every guess failed, guide exists: try this far along the guide, no formation term [m] (0: off)
guide:                       # A* initial guess around obstacles when the straight way is blocked
  enabled: true
  resolution_m: 0.2          # grid cell [m]
  clearance_m: 0.6           # free cells keep this distance [m] (>= check.min_obstacle_distance_m)
  margin_m: 3.0              # grid beyond start and goal [m]
  max_expansions: 20000      # A* node budget
  min_progress_m: 1.0        # goal blocked/unreachable: end at the nearest reachable cell if this much nearer [m]
recovery:                    # replans failing in a row: a wider A* search, then the rescue hop along it
  after_failures: 3          # failed replans in a row before the search [-] (0: off)
  margin_m: 8.0              # grid beyond start and goal [m] (>= guide.margin_m)
  clearance_m: 0.45          # free cells keep this distance [m] (>= check.min_obstacle_distance_m)
  max_expansions: 200000     # A* node budget
  min_progress_m: 0.5        # blocked goal: end at the nearest reachable cell if this much nearer [m]
  keep_hop: false            # a failed replan flies on an unfinished hop that still passes the check
check:                       # an optimized plan is used only if it passes these
  min_obstacle_distance_m: 0.4  # centre to obstacle surface [m] (UAV radius 0.3 + margin)
  min_peer_distance_m: 0.7      # centre to centre [m] (2 x radius 0.3 + margin)
  limit_factor: 1.25            # tolerated excess over the limits above [-]
  min_altitude_m: 0.5           # above the ground [m] (<= altitude.min_altitude_m)
  floor_obstacle_distance_m: 0.35  # recovery rule never accepts closer [m] (radius 0.3 + 5 cm)
  floor_peer_distance_m: 0.65      # [m] (two radii + 5 cm)
  emergency_limit_factor: 2.0      # braking would collide: fly a collision-free plan up to this excess [-]
  samples_per_segment: 10
trigger:                     # immediate replan when the executed trajectory comes this close
  obstacle_distance_m: 0.6   # [m], <= tau
  peer_distance_m: 1.0       # [m], <= D_r
  clearance_drop_m: 0.1      # beyond near_horizon_s: a plan accepted closer than obstacle_distance_m
                             # triggers once this much closer than accepted [m]
  near_horizon_s: 1.2        # within it the drop below is near_clearance_drop_m (about braking time at 3 m/s) [s]
  near_clearance_drop_m: 0.02  # [m] (<= clearance_drop_m)
peers:                       # stale-peer rule (peer_prediction.hpp)
  stale_age_s: 0.5           # older (or heartbeat lost): held at its current position [s]
  drop_age_s: 3.0            # older: ignored [s]
fallback:
  brake_deceleration_mps2: 2.5  # brake to hover along the current trajectory [m/s^2]
