// The agent's local planner (paper Sec. III-C): one call per replan.
//
//   LocalPlanner planner(params, formation);
//   PlannerInputs in;  in.now_s = t;  in.current = &executing;  in.reference = &slot;
//   in.field = &esdf_field;  in.peers = peers;            // latest broadcasts
//   PlanResult r = planner.replan(in);                    // never throws
//   executing = r.trajectory;  publish(to_message(executing, id, ++seq));
//
// replan(): the new spline starts at now_s; its first `degree` control points
// reproduce the current state (C^(degree-1) continuity); the free points are
// optimized by L-BFGS from a warm start (the current trajectory carried over
// the horizon) and, if that result fails the check, from an A* guide around
// the obstacles (when the straight way to the goal is blocked) and from a
// cold start (the global reference). A plan is returned only if it passes
// check_trajectory; otherwise the result is the brake-to-hover fallback
// along the current trajectory (status kFallbackBrake) and the next call
// retries. The call reads no clock: a deadline goes in as stop_requested.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "swarm/bspline/uniform_bspline.hpp"
#include "swarm/formation/laplacian_similarity.hpp"
#include "swarm/planner/distance_field.hpp"
#include "swarm/planner/lbfgs.hpp"
#include "swarm/planner/peer_prediction.hpp"
#include "swarm/planner/planner_params.hpp"
#include "swarm/planner/planning_cost.hpp"
#include "swarm/planner/reference_source.hpp"
#include "swarm/planner/trajectory_check.hpp"

namespace swarm::planner {

// The desired formation: member ids and their slot offsets (any common
// frame: the metric is invariant to translation, rotation and scale).
// Empty member_ids: no formation term (a single UAV).
struct FormationSpec {
  std::uint16_t own_id = 0;
  std::vector<std::uint16_t> member_ids;  // includes own_id, at most 64
  Eigen::Matrix3Xd slot_offsets;          // 3 x members [m]
};

// Own state, used when there is no current trajectory (first plan).
struct OwnState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2 (higher orders: 0)
};

struct PlannerInputs {
  double now_s = 0.0;  // sim time; the new spline starts here
  // Trajectory being executed (null or empty: first plan, from `state`).
  const bspline::UniformBSpline* current = nullptr;
  OwnState state;
  const ReferenceSource* reference = nullptr;  // required: own global reference
  const DistanceField* field = nullptr;        // null: no obstacle information
  std::span<const PeerTrajectory> peers;       // latest broadcast of every other UAV
  // Yaw the depth camera looks along now [rad] (NaN: unknown, no visibility term).
  double camera_yaw_rad = std::numeric_limits<double>::quiet_NaN();
  // False while this UAV catches up with its slot after a rejoin: its
  // formation term is off (it flies to its slot reference), since the
  // others' positions would pull it across the formation.
  bool own_in_formation = true;
  // Checked between optimizer iterations (the caller's wall-clock deadline);
  // returning true ends the optimization with the best point so far.
  std::function<bool()> stop_requested;
};

enum class PlanStatus {
  kOptimized,      // an optimized plan passed the check
  kFallbackBrake,  // no acceptable plan: braking to hover along the current path
  kKeptHop,        // no acceptable plan: the unfinished rescue hop still passes the check
  kEmergency,      // braking would collide: a collision-free plan over the limits
  kInvalidInput,   // no reference or non-finite time/state: trajectory is empty
};
const char* to_string(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kInvalidInput;
  bspline::UniformBSpline trajectory;  // to execute and broadcast
  bool warm_started = false;           // the accepted plan came from the warm start
  int attempts = 0;                    // optimizations run (guesses x penalty rounds)
  bool guided = false;                 // an A* guide guess was tried (guide_path.hpp)
  bool rescued = false;         // the plan is the rescue hop along the guide (OptimizerParams)
  bool recovered = false;       // ... along the recovery search's guide (RecoveryParams)
  bool recovery_tried = false;  // the recovery search ran (RecoveryParams)
  bool recovery_guide = false;  // ... and found a guide
  std::vector<CheckFailure> attempt_failures;  // check outcome of each attempt, in order
  LbfgsResult optimizer;                       // of the last attempt
  CostBreakdown cost;                          // of the last optimized candidate
  CheckReport check;                           // of the last optimized candidate
  int formation_members = 0;                   // members in L_fs (self included; 0 = term off)
  int avoided_peers = 0;                       // peers in L_fa and the check
};

// The endpoint target of L_ep: the global reference at t_f (Eq. 3), pulled
// toward the current position when it is farther than
// reachable_goal_distance(). A UAV that fell behind (a detour, a brake)
// would otherwise be asked for a plan beyond its limits, fail the check,
// brake again and fall further behind; with the clamp it catches up at a
// bounded speed.
ReferenceSample reachable_goal(const ReferenceSample& reference_goal,
                               const Eigen::Vector3d& position, const PlannerParams& params);
// That distance [m]: max_goal_speed_fraction * max_speed * horizon.
double reachable_goal_distance(const PlannerParams& params);

// Moves `goal` out of obstacles: up to `steps` steps along the distance
// gradient, each by the missing clearance, until it is `clearance_m` clear.
// Returns the goal unchanged without a field or with steps = 0.
Eigen::Vector3d goal_out_of_obstacles(const Eigen::Vector3d& goal, const DistanceField* field,
                                      double clearance_m, int steps);

class LocalPlanner {
 public:
  // Throws ConfigError if params.validate() fails or the formation spec is
  // inconsistent (own id missing, duplicate ids, coincident slots).
  LocalPlanner(const PlannerParams& params, FormationSpec formation);

  PlanResult replan(const PlannerInputs& inputs);

  // On-demand trigger for the current trajectory (see trajectory_check.hpp).
  ReplanTrigger needs_replan(const bspline::UniformBSpline& current, double now_s,
                             const DistanceField* field, std::span<const PeerTrajectory> peers,
                             double accepted_clearance_m) const {
    return check_replan_trigger(current, now_s, field, peers, params_, accepted_clearance_m);
  }

  const PlannerParams& params() const { return params_; }
  const FormationSpec& formation() const { return formation_; }
  // The cost of the last replan (for inspection and tests).
  PlanningCost& cost() { return cost_; }

 private:
  // The state at the new spline's start (orders 0..degree-1): from the
  // current trajectory, else from PlannerInputs::state.
  struct StartState {
    bool has_current = false;  // PlannerInputs::current holds a trajectory
    std::vector<Eigen::Vector3d> orders;
  };
  // The initial guesses, tried in this order: warm start (with a current
  // trajectory), A* guide (when the straight way is blocked), cold start.
  struct Guesses {
    std::vector<Eigen::VectorXd> variables;
    std::vector<Eigen::Vector3d> guide_polyline;  // empty: no guide
  };
  // A plan that passed the check and the variables it came from.
  struct Candidate {
    bspline::UniformBSpline trajectory;
    Eigen::VectorXd variables;
  };
  // The plan chosen among the guesses.
  struct Accepted {
    bspline::UniformBSpline trajectory;
    CostBreakdown cost;
    CheckReport check;
    bool warm_started = false;
    double unit_cost = 0.0;  // cost at the configured weights (penalty scale 1)
  };

  // The stages of replan(), in order. Null when a state is not finite.
  std::optional<StartState> start_state(const PlannerInputs& inputs) const;
  // Sets the cost's problem (fixed points, goal, peers, formation, samples of
  // the reference); returns the peer predictions it used.
  std::vector<PeerPrediction> build_problem(const PlannerInputs& inputs, const StartState& start,
                                            PlanResult& result);
  // Altitude band and tracking target at every quadrature sample.
  void add_reference_samples(const PlannerInputs& inputs, const Eigen::Vector3d& position);
  Guesses initial_guesses(const PlannerInputs& inputs, const StartState& start,
                          PlanResult& result) const;
  // Penalty rounds from one guess (OptimizerParams::penalty_rounds): optimize,
  // check, and after a failed check raise the weight of the violated term
  // and optimize again from where the last round ended. Returns the first
  // candidate that passes. With `emergency`, keeps the first candidate that
  // fails the limits only and passes them at the emergency factor. Counts
  // the attempts and their outcome in `result`.
  std::optional<Candidate> penalty_rounds(Eigen::VectorXd x, const PlannerInputs& inputs,
                                          std::span<const PeerPrediction> peers, PlanResult& result,
                                          std::optional<bspline::UniformBSpline>* emergency);
  // Runs the penalty rounds of every guess and picks the winner (null: no
  // guess passed).
  std::optional<Accepted> choose_plan(const Guesses& guesses, const StartState& start,
                                      const PlannerInputs& inputs,
                                      std::span<const PeerPrediction> peers, PlanResult& result,
                                      std::optional<bspline::UniformBSpline>& emergency);
  bool stalls(const bspline::UniformBSpline& plan, double start) const;
  double unit_cost(const Eigen::VectorXd& x);
  // The rescue attempt (OptimizerParams::rescue_hop_m) on the prepared
  // problem; restores its goal and terms.
  std::optional<bspline::UniformBSpline> rescue_along_guide(
      const std::vector<Eigen::Vector3d>& polyline, const PlannerInputs& inputs,
      std::span<const PeerPrediction> peers, PlanResult& result);
  // After recovery.after_failures failed replans: the wider A* search from
  // `position` to the goal, and the rescue hop along its guide.
  std::optional<bspline::UniformBSpline> recover(const Eigen::Vector3d& position,
                                                 const PlannerInputs& inputs,
                                                 std::span<const PeerPrediction> peers,
                                                 PlanResult& result);
  // No plan passed and the current trajectory is the last rescue hop, not
  // finished, and still passes the check (RecoveryParams::keep_hop).
  bool keeps_hop(const PlannerInputs& inputs, std::span<const PeerPrediction> peers,
                 PlanResult& result) const;
  // No plan passed: brake to hover along the current path, or fly the
  // emergency plan when braking would hit an obstacle or a peer.
  void fall_back(const StartState& start, const PlannerInputs& inputs,
                 std::span<const PeerPrediction> peers,
                 std::optional<bspline::UniformBSpline> emergency, PlanResult& result) const;

  // Fills the formation part of `setup` for the members present.
  int prepare_formation(std::span<const PeerPrediction> peers, double t0, ProblemSetup& setup);
  Eigen::VectorXd initial_guess(const std::function<Eigen::Vector3d(double)>& path,
                                double t0) const;
  // Penalty round: multiplies the weight of the term whose check failed by
  // penalty_growth; false when the failure has no such term.
  bool raise_penalty(CheckFailure failure);

  PlannerParams params_;
  PlannerParams emergency_params_;       // params_ with check.limit_factor = emergency_limit_factor
  PlannerParams distances_only_params_;  // params_ whose check tests distances only
  FormationSpec formation_;
  int own_member_index_ = -1;
  PlanningCost cost_;
  LbfgsSolver solver_;
  // Metrics per set of present members (bit i = member_ids[i]), built on
  // first use: a lost peer changes the set, and the metric allocates.
  std::map<std::uint64_t, formation::LaplacianSimilarity> metrics_;
  int failed_replans_ = 0;  // replans in a row without an optimized plan (RecoveryParams)
  std::optional<bspline::UniformBSpline> hop_;  // the last accepted rescue hop, while flown
};

}  // namespace swarm::planner
