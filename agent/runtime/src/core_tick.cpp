// One tick of AgentCore: when it may run, the peers it sees, the depth
// frame it maps, the commands that take effect, and the step itself.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "swarm/runtime/agent_core.hpp"

namespace swarm::agent {
namespace {

// The first few rejected depth frames and unoptimized replans are logged
// one by one, later ones only every kRepeatedWarningEvery-th.
constexpr uint64_t kFirstWarnings = 5;
constexpr uint64_t kRepeatedWarningEvery = 100;
// A lost peer's body as a spline: cubic, and constant, so any knot
// interval (s) will do.
constexpr int kBodyDegree = 3;
constexpr double kBodyKnotInterval = 1.0;
// s: a new plan's coverage is sampled at 0.1 s, 0.2 m at the paper's 2 m/s
// cruise: two voxels of the 0.1 m local map, finer than a trunk.
constexpr double kPlanCoverageStepS = 0.1;

void mark(TickStageListener* stages, TickStage stage) {
  if (stages) stages->enter(stage);
}

}  // namespace

bool AgentCore::tick_ready(double wall) {
  if (!pending_tick_) return false;
  const ClockTick& tick = *pending_tick_;
  // Lockstep: run tick k only on tick k's own state and depth, and on every
  // live peer's trajectory as of tick k-1, so that results do not depend on
  // which message happened to arrive first.
  if (!have_state_ || own_.tick < tick.tick) return false;
  if (!tick.lockstep) return true;
  // Out of the swarm simworld renders no frames for this UAV: only a
  // listed agent waits for the frame its state announces.
  if (!membership_.self_out() && newest_depth_seq_ < own_.depth_seq) return false;
  bool peers_ready = true;
  for (const auto& [peer, seq] : tick.live) {
    if (peer == id_ || seq == 0) continue;
    auto it = peer_trajectory_seq_.find(peer);
    if (it == peer_trajectory_seq_.end() || it->second < seq) peers_ready = false;
  }
  if (!peer_maps_ready(tick)) peers_ready = false;
  if (peers_ready) {
    peer_wait_began_wall_ = -1.0;
    return true;
  }
  if (peer_wait_began_wall_ < 0) peer_wait_began_wall_ = wall;
  if (wall - peer_wait_began_wall_ > params_.peer_sync_timeout_s) {
    spdlog::warn(
        "agent {}: tick {}: peers' trajectories or map updates missing after {} s; going on "
        "without them",
        id_, tick.tick, params_.peer_sync_timeout_s);
    peer_wait_began_wall_ = -1.0;
    return true;
  }
  return false;
}

std::vector<planner::PeerTrajectory> AgentCore::peers_for_tick(const ClockTick& tick) const {
  std::vector<planner::PeerTrajectory> out;
  out.reserve(peer_history_.size() + lost_bodies_.size());
  for (const auto& [id, history] : peer_history_) {
    if (history.empty() || lost_bodies_.count(id)) continue;
    const auto live = std::find_if(tick.live.begin(), tick.live.end(),
                                   [id = id](const auto& entry) { return entry.first == id; });
    // In lockstep, the plan the clock announces (the newest at or below
    // it); in real time, the newest.
    const bspline::UniformBSpline* plan = &history.rbegin()->second;
    if (tick.lockstep && live != tick.live.end()) {
      plan = plan_at_or_below(history, live->second);
      if (!plan) continue;
    }
    const bool is_live = membership_.has_mission() ? membership_.is_live(id)
                                                   : !tick.lockstep || live != tick.live.end();
    // A rejoined peer catching up is avoided, not in the formation term.
    const bool in_formation = !membership_.has_mission() || membership_.in_formation(id);
    out.push_back({id, *plan, is_live, in_formation});
  }
  // A lost peer's body as a peer that is not live and never ages, where it
  // is predicted to be now: the planner holds it there for this tick and
  // avoids it (peer_prediction.hpp).
  const double ground_z = mission_ ? mission_->waypoints.front().position.z() : 0.0;
  for (const auto& [id, body] : lost_bodies_) {
    const Eigen::Vector3d at = predict_lost_body(
        body.position, body.velocity, tick.sim_time - body.lost_at, ground_z, params_.membership);
    // Finite by construction (lost_bodies_ holds finite states); checked
    // because the spline constructor throws on anything else.
    if (!at.allFinite() || !std::isfinite(tick.sim_time)) continue;
    Eigen::Matrix3Xd points(3, kBodyDegree + 1);
    points.colwise() = at;
    out.push_back({id,
                   bspline::UniformBSpline(kBodyDegree, tick.sim_time, kBodyKnotInterval, points),
                   false});
  }
  return out;
}

void AgentCore::integrate_depth(const ClockTick& tick,
                                const std::vector<planner::PeerTrajectory>& peers) {
  if (!pending_depth_) return;
  perception::DepthImage img = std::move(*pending_depth_);
  pending_depth_.reset();
  if (!maps_depth_in(fsm_.state())) return;
  const int masked = mask_peers(img, peers, params_.peer_mask_radius_m);
  if (spdlog::should_log(spdlog::level::debug)) {
    // Diagnostics for lockstep reproducibility: what entered the map.
    uint64_t sum = 0;
    for (uint16_t d : img.depth_mm) sum = sum * 31 + d;
    spdlog::debug("agent {}: tick {} depth stamp {:.3f} hash {} masked {}", id_, tick.tick,
                  img.stamp_s, sum, masked);
  }
  const perception::FrameUpdate u = local_map_.integrate_frame(img);
  if (u.ok) {
    ++counters_.depth_frames;
    map_stamp_ = img.stamp_s;
    map_camera_position_ = img.camera_position;
    map_camera_orientation_ = img.camera_orientation;
    if (explored_.scan_due(img.stamp_s)) {
      explored_.mark_scanned(img.stamp_s);
      explored_inserter_.submit(img.camera_position, perception::backproject_to_world(
                                                         img, params_.explored_map.pixel_stride));
    }
  } else if (++counters_.depth_rejected <= kFirstWarnings) {
    spdlog::warn("agent {}: tick {}: depth frame rejected: {}", id_, tick.tick, u.error);
  }
}

void AgentCore::apply_due_commands(double now) {
  // In lockstep an agent that simworld does not list (dropped, or restarted
  // and not readmitted yet) keeps EXECUTE until it is listed again: it must
  // not take off with a body simworld's failsafe owns.
  const bool hold_execute = lockstep_ && membership_.self_out();
  auto held = [&](const CommandSample& c) {
    return hold_execute && c.command == MissionCommand::kExecute;
  };
  auto due = [&](const CommandSample& c) { return c.effective_time <= now && !held(c); };
  for (const CommandSample& c : pending_commands_) {
    if (!due(c)) continue;
    if (fsm_.on_command(c.mission_id, c.command)) {
      if (c.command == MissionCommand::kExecute) {
        flight_.set_execute_time(c.effective_time);
        executed_ = c;
      }
      transition_log(to_string(c.command));
    } else {
      spdlog::info("agent {}: {} for mission {} ignored in state {}", id_, to_string(c.command),
                   c.mission_id, to_string(fsm_.state()));
    }
  }
  pending_commands_.erase(std::remove_if(pending_commands_.begin(), pending_commands_.end(), due),
                          pending_commands_.end());
}

TickOutputs AgentCore::step(double wall, TickStageListener* stages) {
  const ClockTick tick = std::move(*pending_tick_);
  pending_tick_.reset();
  clock_.update(tick.sim_time);
  // The view first: a command waits while simworld does not list this agent.
  update_membership(tick, wall);
  apply_due_commands(tick.sim_time);

  FlightProgress progress;
  progress.have_state = have_state_;
  // Dropped by simworld (e.g. stopped for longer than its failure rule):
  // the simulator's failsafe owns the UAV now; do not fly on stale state.
  // (A dropped agent stands by in MISSION_RECEIVED, on_self_dropped; this
  // only acts if it was still airborne.)
  progress.inputs_lost = membership_.self_out();
  progress.landed = own_.landed;
  const ControllerState est = estimator_->estimate(own_, tick.dt);
  const std::vector<planner::PeerTrajectory> peers = peers_for_tick(tick);
  if (spdlog::should_log(spdlog::level::debug)) {
    for (const planner::PeerTrajectory& p : peers) {
      spdlog::debug("agent {}: tick {} peer {} start {:.17g} cp0 {:.17g} {:.17g}", id_, tick.tick,
                    p.uav_id, p.spline.start_time(), p.spline.control_points()(0, 0),
                    p.spline.control_points()(1, 0));
    }
    spdlog::debug("agent {}: tick {} state {:.17g} {:.17g} {:.17g}", id_, tick.tick,
                  own_.position.x(), own_.position.y(), own_.position.z());
  }
  mark(stages, TickStage::kPerception);
  // Peers' map updates before the own frame, so that the own observation of
  // this tick wins; the frame's integration brings the ESDF up to date.
  const std::size_t fused = fuse_peer_maps(tick);
  const uint64_t frames_before = counters_.depth_frames;
  integrate_depth(tick, peers);
  if (fused > 0 && counters_.depth_frames == frames_before) local_map_.update_esdf();
  note_map_provenance(tick.sim_time);
  std::optional<mapshare::MapUpdate> map_update = share_own_map(tick);
  mark(stages, TickStage::kFlight);
  FlightWorld world;
  world.field = &esdf_field_;
  world.peers = peers;
  world.own_in_formation = !membership_.has_mission() || membership_.in_formation(id_);
  FlightOutput out =
      flight_.step(fsm_.state(), tick.sim_time, tick.dt, est, progress.landed, progress, world);
  if (out.replan && stages) stages->attribute(TickStage::kPlanning, 1e-3 * out.replan->solve_ms);
  mark(stages, TickStage::kOutput);

  TickOutputs o;
  o.tick = tick.tick;
  o.rotor_speeds = std::move(out.rotor_speeds);
  o.map_update = std::move(map_update);
  // Broadcast before answering the tick, so that the answer's
  // trajectory_seq covers it.
  std::optional<PlanCoverage> coverage;
  if (out.new_plan) {
    coverage = plan_coverage(local_map_, *out.new_plan, tick.sim_time, kPlanCoverageStepS);
    own_plan_ = *out.new_plan;
    o.new_plan = PlanBroadcast{++trajectory_seq_, std::move(*out.new_plan)};
  }
  if (out.plan_status && *out.plan_status != planner::PlanStatus::kOptimized) {
    ++counters_.plan_fallbacks;
    const uint64_t n = counters_.plan_fallbacks;
    if (n <= kFirstWarnings || n % kRepeatedWarningEvery == 0) {
      spdlog::warn(
          "agent {}: t={:.2f} s replan #{} not optimized: {} (attempts: {}; last check: {} at "
          "t={:.2f} s, obstacle {:.2f} m, peer {:.2f} m, speed {:.2f} m/s, acc {:.2f} m/s2)",
          id_, tick.sim_time, n, planner::to_string(*out.plan_status), out.plan_attempts,
          planner::to_string(out.plan_check.failure), out.plan_check.first_failure_time_s,
          out.plan_check.min_obstacle_distance_m, out.plan_check.min_peer_distance_m,
          out.plan_check.max_speed_mps, out.plan_check.max_acceleration_mps2);
    }
  }
  if (out.replan) o.replan = ReplanRow{tick.sim_time, *out.replan, coverage};
  o.reference.time = tick.sim_time;
  o.reference.state = fsm_.state();
  o.reference.reference = out.motors_on ? out.reference.position : est.position;
  o.reference.estimate = est.position;
  o.reference.global = flight_.global_reference(tick.sim_time);
  if (fsm_.on_tick(progress)) {
    transition_log("tick");
    queue_heartbeat(wall);
  }
  if (fsm_.airborne_state()) airborne_time_s_ += tick.dt;
  o.trajectory_seq = trajectory_seq_;
  if (odometry_grid_.due(tick.sim_time)) {
    // The estimate the controller used, with the unit orientation the wire
    // carries.
    o.odometry = Odometry{id_,
                          own_.stamp,
                          est.position,
                          est.velocity,
                          est.orientation.normalized(),
                          est.angular_velocity_body};
  }
  // Out of the swarm (dropped, or a late joiner not yet readmitted), the
  // agent does not answer: simworld ignores a failed agent's answers, and
  // a tick that still lists its id is its dead predecessor's.
  o.answer = !(tick.lockstep && membership_.self_out());
  o.heartbeats = std::move(heartbeats_out_);
  heartbeats_out_.clear();
  answered_tick_ = tick.tick;
  return o;
}

}  // namespace swarm::agent
