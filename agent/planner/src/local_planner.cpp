#include "swarm/planner/local_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>

#include "swarm/bspline/fitting.hpp"
#include "swarm/planner/brake_fallback.hpp"

namespace swarm::planner {
namespace {

constexpr int kMaxFormationMembers = 64;  // bits of the member-set key
// A limit factor no trajectory reaches: the check then tests distances only.
constexpr double kUnboundedLimitFactor = 1e9;

const PlannerParams& validated(const PlannerParams& params) {
  params.validate();
  return params;
}

LbfgsParams solver_params(const OptimizerParams& p) {
  LbfgsParams out;
  out.memory = p.memory;
  out.max_iterations = p.max_iterations;
  out.max_evaluations = p.max_evaluations;
  out.gradient_tolerance = p.gradient_tolerance;
  out.relative_decrease_tolerance = p.relative_decrease_tolerance;
  return out;
}

// The caller's deadline (PlannerInputs::stop_requested) has passed.
bool stop_requested(const PlannerInputs& inputs) {
  return inputs.stop_requested && inputs.stop_requested();
}

}  // namespace

double reachable_goal_distance(const PlannerParams& params) {
  return params.endpoint.max_goal_speed_fraction * params.limits.max_speed_mps * params.horizon_s();
}

ReferenceSample reachable_goal(const ReferenceSample& reference_goal,
                               const Eigen::Vector3d& position, const PlannerParams& params) {
  ReferenceSample goal = reference_goal;
  const double reach = reachable_goal_distance(params);
  const Eigen::Vector3d offset = reference_goal.position - position;
  const double distance = offset.norm();
  if (distance > reach) goal.position = position + offset * (reach / distance);
  return goal;
}

Eigen::Vector3d goal_out_of_obstacles(const Eigen::Vector3d& goal, const DistanceField* field,
                                      double clearance_m, int steps) {
  Eigen::Vector3d g = goal;
  if (field == nullptr) return g;
  for (int i = 0; i < steps; ++i) {
    const DistanceQuery q = field->query(g);
    const double missing = clearance_m - q.distance;
    const double grad_norm = q.gradient.norm();
    // A flat gradient (deep inside, or outside the map) gives no direction.
    if (missing <= 0.0 || grad_norm < 1e-6) break;
    g += q.gradient / grad_norm * missing;
  }
  return g;
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOptimized:
      return "optimized";
    case PlanStatus::kFallbackBrake:
      return "fallback brake";
    case PlanStatus::kKeptHop:
      return "kept hop";
    case PlanStatus::kEmergency:
      return "emergency";
    case PlanStatus::kInvalidInput:
      return "invalid input";
  }
  return "unknown";
}

LocalPlanner::LocalPlanner(const PlannerParams& params, FormationSpec formation)
    : params_(params),
      emergency_params_(params),
      distances_only_params_(params),
      formation_(std::move(formation)),
      cost_(validated(params)),
      solver_(solver_params(params.optimizer)) {
  emergency_params_.check.limit_factor = params_.check.emergency_limit_factor;
  // Distances only: a brake's jerk may exceed any factor at its onset.
  distances_only_params_.check.limit_factor = kUnboundedLimitFactor;
  const auto& ids = formation_.member_ids;
  if (ids.empty()) return;
  if (static_cast<int>(ids.size()) > kMaxFormationMembers) {
    throw ConfigError("formation: at most 64 members");
  }
  if (formation_.slot_offsets.cols() != static_cast<Eigen::Index>(ids.size())) {
    throw ConfigError("formation: " + std::to_string(ids.size()) + " member ids but " +
                      std::to_string(formation_.slot_offsets.cols()) + " slot offsets");
  }
  if (std::set<std::uint16_t>(ids.begin(), ids.end()).size() != ids.size()) {
    throw ConfigError("formation: duplicate member ids");
  }
  const auto own = std::find(ids.begin(), ids.end(), formation_.own_id);
  if (own == ids.end()) {
    throw ConfigError("formation: own id " + std::to_string(formation_.own_id) +
                      " is not a member");
  }
  own_member_index_ = static_cast<int>(own - ids.begin());
  try {
    formation::LaplacianSimilarity check(formation_.slot_offsets);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("formation: ") + e.what());
  }
}

int LocalPlanner::prepare_formation(std::span<const PeerPrediction> peers, double t0,
                                    ProblemSetup& setup) {
  if (own_member_index_ < 0 || params_.formation.weight <= 0.0) return 0;
  // Members present: self and every fresh (live, recent) peer of the formation.
  std::vector<int> members{own_member_index_};
  std::vector<const PeerPrediction*> member_peers{nullptr};
  for (const auto& peer : peers) {
    if (peer.use != PeerUse::kFresh || !peer.in_formation) continue;
    const auto it =
        std::find(formation_.member_ids.begin(), formation_.member_ids.end(), peer.uav_id);
    if (it == formation_.member_ids.end()) continue;
    members.push_back(static_cast<int>(it - formation_.member_ids.begin()));
    member_peers.push_back(&peer);
  }
  if (members.size() < 2) return 0;
  // Keep member order canonical (by formation index) so the key and the
  // column layout agree.
  std::vector<int> order(members.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return members[a] < members[b]; });
  std::uint64_t key = 0;
  Eigen::Matrix3Xd desired(3, members.size());
  for (std::size_t c = 0; c < order.size(); ++c) {
    key |= std::uint64_t{1} << members[order[c]];
    desired.col(c) = formation_.slot_offsets.col(members[order[c]]);
    if (order[c] == 0) setup.formation_own_column = static_cast<int>(c);
  }
  auto it = metrics_.find(key);
  if (it == metrics_.end())
    it = metrics_.emplace(key, formation::LaplacianSimilarity(desired)).first;
  setup.formation_metric = &it->second;
  const int knots = params_.spline.segment_count + 1;
  setup.formation_positions.assign(knots, Eigen::Matrix3Xd::Zero(3, members.size()));
  for (int j = 0; j < knots; ++j) {
    const double t = t0 + j * params_.spline.knot_interval_s;
    for (std::size_t c = 0; c < order.size(); ++c) {
      if (order[c] != 0) setup.formation_positions[j].col(c) = member_peers[order[c]]->position(t);
    }
  }
  return static_cast<int>(members.size());
}

Eigen::VectorXd LocalPlanner::initial_guess(const std::function<Eigen::Vector3d(double)>& path,
                                            double t0) const {
  const int degree = params_.spline.degree;
  bspline::SplineLayout layout{degree, t0, params_.spline.knot_interval_s,
                               params_.spline.segment_count + degree};
  // degree + 1 samples per segment determine the free points
  // (Schoenberg-Whitney); both ends of each segment included.
  auto spline = bspline::fit_spline(layout, path, degree + 2, cost_.problem().fixed_points);
  if (!spline) {
    Eigen::Matrix3Xd points(3, layout.control_point_count);
    points.colwise() = path(t0);
    return cost_.variables(points);
  }
  return cost_.variables(spline->control_points());
}

PlanResult LocalPlanner::replan(const PlannerInputs& inputs) {
  PlanResult result;
  if (!inputs.reference || !std::isfinite(inputs.now_s)) return result;
  const std::optional<StartState> start = start_state(inputs);
  if (!start) return result;
  const std::vector<PeerPrediction> peers = build_problem(inputs, *start, result);
  const Guesses guesses = initial_guesses(inputs, *start, result);
  std::optional<bspline::UniformBSpline> emergency;  // safe but over the limits
  if (std::optional<Accepted> chosen =
          choose_plan(guesses, *start, inputs, peers, result, emergency)) {
    result.status = PlanStatus::kOptimized;
    result.warm_started = chosen->warm_started;
    result.trajectory = std::move(chosen->trajectory);
    result.cost = chosen->cost;
    result.check = chosen->check;
    failed_replans_ = 0;
    hop_.reset();
    return result;
  }
  const auto accept_hop = [&](bspline::UniformBSpline hop, bool recovered) {
    result.status = PlanStatus::kOptimized;
    result.rescued = true;
    result.recovered = recovered;
    hop_ = hop;
    result.trajectory = std::move(hop);
    failed_replans_ = 0;
  };
  const bool rescue = params_.optimizer.rescue_hop_m > 0.0;
  if (!guesses.guide_polyline.empty() && rescue && !stop_requested(inputs)) {
    if (auto hop = rescue_along_guide(guesses.guide_polyline, inputs, peers, result)) {
      accept_hop(std::move(*hop), false);
      return result;
    }
  }
  ++failed_replans_;
  if (keeps_hop(inputs, peers, result)) return result;
  const int after = params_.recovery.after_failures;
  if (rescue && after > 0 && failed_replans_ >= after && inputs.field && !stop_requested(inputs)) {
    if (auto hop = recover(start->orders[0], inputs, peers, result)) {
      accept_hop(std::move(*hop), true);
      return result;
    }
  }
  hop_.reset();
  fall_back(*start, inputs, peers, std::move(emergency), result);
  return result;
}

std::optional<bspline::UniformBSpline> LocalPlanner::recover(const Eigen::Vector3d& position,
                                                             const PlannerInputs& inputs,
                                                             std::span<const PeerPrediction> peers,
                                                             PlanResult& result) {
  const RecoveryParams& rec = params_.recovery;
  GuideParams wide = params_.guide;
  wide.margin_m = rec.margin_m;
  wide.clearance_m = rec.clearance_m;
  wide.max_expansions = rec.max_expansions;
  wide.min_progress_m = rec.min_progress_m;
  const std::optional<std::vector<Eigen::Vector3d>> guide =
      find_guide_path(*inputs.field, position, cost_.problem().goal.position, wide);
  result.recovery_tried = true;
  result.recovery_guide = guide.has_value();
  if (!guide) return std::nullopt;
  return rescue_along_guide(*guide, inputs, peers, result);
}

std::optional<LocalPlanner::StartState> LocalPlanner::start_state(
    const PlannerInputs& inputs) const {
  const int degree = params_.spline.degree;
  const double t0 = inputs.now_s;
  StartState start;
  start.has_current = inputs.current && !inputs.current->empty();
  std::vector<Eigen::Vector3d>& state = start.orders;
  state.assign(degree, Eigen::Vector3d::Zero());
  if (start.has_current && t0 <= inputs.current->end_time()) {
    for (int r = 0; r < degree; ++r) state[r] = inputs.current->evaluate(t0, r);
  } else if (start.has_current) {
    state[0] = inputs.current->evaluate(t0, 0);  // past its end: holding at rest
  } else {
    state[0] = inputs.state.position;
    state[1] = inputs.state.velocity;
    if (degree > 2) state[2] = inputs.state.acceleration;
  }
  for (const auto& s : state) {
    if (!s.allFinite()) return std::nullopt;
  }
  return start;
}

std::vector<PeerPrediction> LocalPlanner::build_problem(const PlannerInputs& inputs,
                                                        const StartState& start,
                                                        PlanResult& result) {
  const double t0 = inputs.now_s;
  const std::vector<Eigen::Vector3d>& state = start.orders;
  ProblemSetup setup;
  setup.start_time_s = t0;
  setup.fixed_points = bspline::control_points_from_state(params_.spline.degree,
                                                          params_.spline.knot_interval_s, state);
  const double t_final = t0 + params_.horizon_s();
  setup.goal = reachable_goal(inputs.reference->sample(t_final), state[0], params_);
  setup.goal.position =
      goal_out_of_obstacles(setup.goal.position, inputs.field, params_.collision.clearance_m,
                            params_.endpoint.goal_push_steps);
  setup.field = inputs.field;
  std::vector<PeerPrediction> peers = predict_peers(inputs.peers, t0, params_.peers);
  result.avoided_peers = static_cast<int>(peers.size());
  result.formation_members = inputs.own_in_formation ? prepare_formation(peers, t0, setup) : 0;
  cost_.set_problem(std::move(setup));
  ProblemSetup& problem = cost_.mutable_problem();
  problem.peer_positions.assign(peers.size(), Eigen::Matrix3Xd(3, cost_.sample_count()));
  for (std::size_t i = 0; i < peers.size(); ++i) {
    for (int k = 0; k < cost_.sample_count(); ++k) {
      problem.peer_positions[i].col(k) = peers[i].position(cost_.sample_time(k));
    }
  }
  add_reference_samples(inputs, state[0]);
  if (std::isfinite(inputs.camera_yaw_rad)) {
    problem.camera_heading =
        Eigen::Vector2d(std::cos(inputs.camera_yaw_rad), std::sin(inputs.camera_yaw_rad));
  }
  return peers;
}

void LocalPlanner::add_reference_samples(const PlannerInputs& inputs,
                                         const Eigen::Vector3d& position) {
  ProblemSetup& problem = cost_.mutable_problem();
  const AltitudeParams& alt = params_.altitude;
  const TrackingParams& tr = params_.tracking;
  const bool tracking = tr.weight > 0.0;
  problem.altitude_low.resize(cost_.sample_count());
  problem.altitude_high.resize(cost_.sample_count());
  problem.altitude_target.resize(cost_.sample_count());
  double engaged = 0.0;  // the tracking pull's fade with the UAV's distance from its reference now
  if (tracking) {
    problem.track_target.resize(3, cost_.sample_count());
    problem.track_scale.resize(cost_.sample_count());
    const double gap = (position - inputs.reference->sample(inputs.now_s).position).norm();
    engaged = std::clamp((tr.release_gap_m - gap) / (tr.release_gap_m - tr.engage_gap_m), 0.0, 1.0);
  }
  for (int k = 0; k < cost_.sample_count(); ++k) {
    const Eigen::Vector3d target = inputs.reference->sample(cost_.sample_time(k)).position;
    const double z = target.z();
    problem.altitude_high[k] = std::max(z + alt.max_deviation_m, alt.min_altitude_m);
    problem.altitude_low[k] = std::max(z - alt.max_deviation_m, alt.min_altitude_m);
    problem.altitude_target[k] = std::max(z, alt.min_altitude_m);
    if (!tracking) continue;
    const double tau = params_.collision.clearance_m;
    problem.track_target.col(k) = target;
    // Off where the reference passes within tau of an obstacle.
    const double clearance = inputs.field ? inputs.field->query(target).distance
                                          : std::numeric_limits<double>::infinity();
    problem.track_scale[k] = engaged * std::clamp((clearance - tau) / tr.clear_ramp_m, 0.0, 1.0);
  }
}

LocalPlanner::Guesses LocalPlanner::initial_guesses(const PlannerInputs& inputs,
                                                    const StartState& start,
                                                    PlanResult& result) const {
  // Warm start: the current trajectory carried over the horizon, continued
  // past its end by the reference's displacement. Cold start: the reference,
  // shifted to the current position with an offset fading over the horizon.
  const double t0 = inputs.now_s;
  const Eigen::Vector3d& position = start.orders[0];
  const ReferenceSource& reference = *inputs.reference;
  const Eigen::Vector3d reference_offset = position - reference.sample(t0).position;
  const double horizon = params_.horizon_s();
  auto cold_path = [&](double t) -> Eigen::Vector3d {
    const double fade = std::max(0.0, 1.0 - (t - t0) / horizon);
    return reference.sample(t).position + fade * reference_offset;
  };
  Guesses guesses;
  if (start.has_current) {
    const bspline::UniformBSpline& current = *inputs.current;
    const double current_end = current.end_time();
    const Eigen::Vector3d end_position = current.evaluate(current_end);
    const Eigen::Vector3d end_reference = reference.sample(current_end).position;
    guesses.variables.push_back(initial_guess(
        [&](double t) -> Eigen::Vector3d {
          if (t <= current_end) return current.evaluate(t);
          return end_position + reference.sample(t).position - end_reference;
        },
        t0));
  }
  // Guided: around the obstacles between here and the goal (guide_path.hpp)
  // when the straight way is blocked; direct: straight to the goal when it
  // is clear (the reference-shaped guesses can bend into a trunk beside it).
  const Eigen::Vector3d goal_position = cost_.problem().goal.position;
  if (params_.guide.enabled) {
    const bool straight_clear =
        !inputs.field || segment_clear(*inputs.field, position, goal_position,
                                       params_.guide.clearance_m, params_.guide.resolution_m);
    if (straight_clear) {
      guesses.variables.push_back(initial_guess(
          [&](double t) {
            return Eigen::Vector3d(position + (goal_position - position) * ((t - t0) / horizon));
          },
          t0));
    } else if (auto guide =
                   find_guide_path(*inputs.field, position, goal_position, params_.guide)) {
      result.guided = true;
      guesses.guide_polyline = std::move(*guide);
      const std::vector<Eigen::Vector3d>& polyline = guesses.guide_polyline;
      guesses.variables.push_back(
          initial_guess([&](double t) { return point_along(polyline, (t - t0) / horizon); }, t0));
    }
  }
  guesses.variables.push_back(initial_guess(cold_path, t0));
  return guesses;
}

std::optional<LocalPlanner::Candidate> LocalPlanner::penalty_rounds(
    Eigen::VectorXd x, const PlannerInputs& inputs, std::span<const PeerPrediction> peers,
    PlanResult& result, std::optional<bspline::UniformBSpline>* emergency) {
  const double t0 = inputs.now_s;
  const auto on_iteration = [&inputs](int, double) { return !stop_requested(inputs); };
  cost_.set_penalty_scale({});
  for (int round = 0; round <= params_.optimizer.penalty_rounds; ++round) {
    result.optimizer = solver_.minimize(cost_, x, on_iteration);
    ++result.attempts;
    if (!x.allFinite()) break;
    Eigen::VectorXd gradient(cost_.variable_count());
    cost_.evaluate_terms(x, gradient, result.cost);
    bspline::UniformBSpline candidate(params_.spline.degree, t0, params_.spline.knot_interval_s,
                                      cost_.control_points(x));
    result.check = check_trajectory(candidate, t0, inputs.field, peers, params_);
    result.attempt_failures.push_back(result.check.failure);
    if (result.check.ok()) return Candidate{std::move(candidate), std::move(x)};
    if (emergency && !*emergency && result.check.failure == CheckFailure::kLimits &&
        check_trajectory(candidate, t0, inputs.field, peers, emergency_params_).ok()) {
      *emergency = candidate;
    }
    if (stop_requested(inputs)) break;
    // Raise the weight of the violated term and continue from x.
    if (!raise_penalty(result.check.failure)) break;
  }
  return std::nullopt;
}

std::optional<LocalPlanner::Accepted> LocalPlanner::choose_plan(
    const Guesses& guesses, const StartState& start, const PlannerInputs& inputs,
    std::span<const PeerPrediction> peers, PlanResult& result,
    std::optional<bspline::UniformBSpline>& emergency) {
  // The first passing plan wins unless it is a stalled warm start; from then
  // on every passing plan is compared by its cost at the configured weights
  // and the cheapest wins.
  std::optional<Accepted> best;
  bool comparing = params_.optimizer.compare_guesses;
  for (std::size_t g = 0; g < guesses.variables.size(); ++g) {
    std::optional<Candidate> passed =
        penalty_rounds(guesses.variables[g], inputs, peers, result, &emergency);
    if (passed) {
      const bool warm = start.has_current && g == 0;
      if (!comparing && !(warm && stalls(passed->trajectory, inputs.now_s))) {
        return Accepted{std::move(passed->trajectory), result.cost, result.check, warm, 0.0};
      }
      comparing = true;
      const double unit = unit_cost(passed->variables);
      if (!best || unit < best->unit_cost) {
        best = Accepted{std::move(passed->trajectory), result.cost, result.check, warm, unit};
      }
    }
    if (stop_requested(inputs)) break;
  }
  return best;
}

bool LocalPlanner::stalls(const bspline::UniformBSpline& plan, double start) const {
  // Slower than stall_speed at the end of the first knot interval while the
  // goal is farther than that speed covers in a horizon: such a plan
  // ("wait, then go"), replanned from its own slow start, is a fixed point
  // of warm starting.
  const double stall_speed = params_.optimizer.stall_speed_mps;
  const Eigen::Vector3d p0 = plan.evaluate(start, 0);
  return plan.evaluate(start + params_.spline.knot_interval_s, 1).norm() < stall_speed &&
         (cost_.problem().goal.position - p0).norm() > stall_speed * params_.horizon_s();
}

double LocalPlanner::unit_cost(const Eigen::VectorXd& x) {
  const PlanningCost::PenaltyScale scale = cost_.penalty_scale();
  cost_.set_penalty_scale({});
  Eigen::VectorXd gradient(cost_.variable_count());
  CostBreakdown unit;
  cost_.evaluate_terms(x, gradient, unit);
  cost_.set_penalty_scale(scale);
  return unit.total();
}

bool LocalPlanner::keeps_hop(const PlannerInputs& inputs, std::span<const PeerPrediction> peers,
                             PlanResult& result) const {
  if (!params_.recovery.keep_hop || !hop_ || !inputs.current) return false;
  const bspline::UniformBSpline& current = *inputs.current;
  const double t0 = inputs.now_s;
  // Only the hop this planner accepted, flown as it was, and not finished
  // (a finished hop holds at rest: the recovery search must run again).
  if (current.start_time() != hop_->start_time() ||
      current.knot_interval() != hop_->knot_interval() ||
      current.control_points().cols() != hop_->control_points().cols() ||
      current.control_points() != hop_->control_points() || t0 >= current.end_time()) {
    return false;
  }
  const CheckReport check = check_trajectory(current, t0, inputs.field, peers, params_);
  if (!check.ok()) return false;
  result.status = PlanStatus::kKeptHop;
  result.check = check;
  return true;  // an empty result.trajectory: the current one is flown on
}

void LocalPlanner::fall_back(const StartState& start, const PlannerInputs& inputs,
                             std::span<const PeerPrediction> peers,
                             std::optional<bspline::UniformBSpline> emergency,
                             PlanResult& result) const {
  const double t0 = inputs.now_s;
  result.status = PlanStatus::kFallbackBrake;
  result.trajectory =
      brake_trajectory(start.has_current ? inputs.current : nullptr, t0, start.orders[0],
                       start.orders[1], cost_.problem().fixed_points, params_);
  if (emergency) {
    // Braking along a path that runs into an obstacle (seen late) or a peer
    // is worse than flying a collision-free plan somewhat over the limits.
    const CheckReport brake =
        check_trajectory(result.trajectory, t0, inputs.field, peers, distances_only_params_);
    if (brake.failure == CheckFailure::kObstacle || brake.failure == CheckFailure::kPeer) {
      result.status = PlanStatus::kEmergency;
      result.trajectory = std::move(*emergency);
    }
  }
}

bool LocalPlanner::raise_penalty(CheckFailure failure) {
  PlanningCost::PenaltyScale scale = cost_.penalty_scale();
  const double growth = params_.optimizer.penalty_growth;
  switch (failure) {
    case CheckFailure::kObstacle:
      scale.collision *= growth;
      break;
    case CheckFailure::kLimits:
      scale.limits *= growth;
      break;
    case CheckFailure::kPeer:
      scale.avoidance *= growth;
      break;
    default:
      return false;
  }
  cost_.set_penalty_scale(scale);
  return true;
}

std::optional<bspline::UniformBSpline> LocalPlanner::rescue_along_guide(
    const std::vector<Eigen::Vector3d>& polyline, const PlannerInputs& inputs,
    std::span<const PeerPrediction> peers, PlanResult& result) {
  const double length = polyline_length(polyline);
  if (length <= 0.0) return std::nullopt;
  const double t0 = inputs.now_s;
  const double share = std::min(1.0, params_.optimizer.rescue_hop_m / length);
  const double horizon = params_.horizon_s();
  // A short hop to rest on the guide: the goal and the guess follow the
  // guide; the formation term stays out (it pulls straight at the slot).
  ProblemSetup& problem = cost_.mutable_problem();
  const ReferenceSample goal = problem.goal;
  problem.goal.position = point_along(polyline, share);
  problem.goal.velocity.setZero();
  const unsigned terms = cost_.terms();
  cost_.set_terms(terms & ~kFormationTerm);
  const Eigen::VectorXd x = initial_guess(
      [&](double t) { return point_along(polyline, share * std::min(1.0, (t - t0) / horizon)); },
      t0);
  std::optional<Candidate> passed = penalty_rounds(x, inputs, peers, result, nullptr);
  cost_.set_terms(terms);
  cost_.mutable_problem().goal = goal;
  if (!passed) return std::nullopt;
  return std::move(passed->trajectory);
}

}  // namespace swarm::planner
