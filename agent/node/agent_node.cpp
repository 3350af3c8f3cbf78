#include "agent_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "swarm/dds/convert.hpp"
#include "swarm/perception/peer_mask.hpp"

namespace swarm::agent {
namespace {

using dds::from_msg;
using dds::to_msg;

// Longest single wait, so that timers (heartbeat, input timeout) run even
// when nothing arrives.
constexpr std::chrono::milliseconds kMaxWaitSlice{50};
// Periods are counted on the grid k * period; a tick time within this
// fraction of a period below a grid point counts as on it (tick times are
// sums of dt and carry rounding).
constexpr double kOdometryGridSlack = 1e-6;

swarm_msgs_AgentState to_msg(MissionState s) {
  return static_cast<swarm_msgs_AgentState>(static_cast<int>(s));
}

std::optional<MissionCommand> command_from_msg(swarm_msgs_CommandKind k) {
  switch (k) {
    case swarm_msgs_CMD_EXECUTE:
      return MissionCommand::kExecute;
    case swarm_msgs_CMD_ABORT:
      return MissionCommand::kAbort;
    case swarm_msgs_CMD_RETURN_HOME:
      return MissionCommand::kReturnHome;
    case swarm_msgs_CMD_LAND:
      return MissionCommand::kLand;
  }
  return std::nullopt;
}

MissionPlan plan_from_msg(const swarm_msgs_Mission& m) {
  MissionPlan p;
  p.mission_id = m.mission_id;
  p.start_time = m.start_time;
  for (uint32_t i = 0; i < m.waypoints._length; ++i) {
    const swarm_msgs_Waypoint& w = m.waypoints._buffer[i];
    p.waypoints.push_back({w.poi_id, from_msg(w.position), w.planned_arrival, w.window_open,
                           w.window_close, w.service_time});
  }
  p.shape = static_cast<int>(m.formation.shape);
  p.scale = m.formation.scale;
  for (uint32_t i = 0; i < m.formation.slots._length; ++i) {
    const swarm_msgs_FormationSlot& s = m.formation.slots._buffer[i];
    p.slots.push_back({s.uav_id, from_msg(s.offset)});
  }
  p.central_uav_id = m.central_uav_id;
  p.cruise_speed = m.cruise_speed;
  p.flight_time_budget = m.flight_time_budget;
  p.takeoff_duration = m.takeoff_duration;
  p.cruise_altitude = m.cruise_altitude;
  return p;
}

}  // namespace

// The agent state enumerators must line up with the IDL's.
static_assert(static_cast<int>(MissionState::kAborted) == swarm_msgs_AGENT_ABORTED);
static_assert(static_cast<int>(MissionState::kReady) == swarm_msgs_AGENT_READY);

AgentNode::AgentNode(uint16_t uav_id, const Scenario& scenario, AgentParams params, bool lockstep,
                     uint32_t domain_id, ShutdownSignal& shutdown, AgentOutputFiles files)
    : id_(uav_id),
      params_(params),
      lockstep_(lockstep),
      shutdown_(shutdown),
      vehicle_(vehicle::VehicleParams::load_file(scenario.vehicle_file())),
      flight_(uav_id, vehicle_, params_.flight, params_.flight_manager, params_.planner),
      estimator_(make_state_estimator(params_.estimation, params_.flight.estimator)),
      membership_(uav_id, params_.membership),
      participant_(domain_id),
      clock_topic_(participant_),
      state_topic_(participant_),
      depth_topic_(participant_),
      actuators_topic_(participant_),
      events_topic_(participant_),
      odometry_topic_(participant_),
      trajectory_topic_(participant_),
      heartbeat_topic_(participant_),
      mission_topic_(participant_),
      command_topic_(participant_),
      clock_reader_(participant_, clock_topic_, dds::swarm_limits(scenario.swarm().count)),
      state_reader_(
          participant_, state_topic_, dds::ForUav{uav_id},
          lockstep ? dds::QosProfile::kSimStateLockstep : dds::QosProfile::kSimStateRealtime,
          dds::swarm_limits(scenario.swarm().count)),
      depth_reader_(participant_, depth_topic_, dds::ForUav{uav_id},
                    lockstep ? dds::QosProfile::kDepthLockstep : dds::QosProfile::kDepth,
                    dds::swarm_limits(scenario.swarm().count)),
      events_reader_(participant_, events_topic_, dds::swarm_limits(scenario.swarm().count)),
      trajectory_reader_(participant_, trajectory_topic_,
                         dds::swarm_limits(scenario.swarm().count)),
      mission_reader_(participant_, mission_topic_, dds::swarm_limits(scenario.swarm().count)),
      command_reader_(participant_, command_topic_, dds::swarm_limits(scenario.swarm().count)),
      heartbeat_reader_(participant_, heartbeat_topic_, dds::swarm_limits(scenario.swarm().count)),
      actuators_writer_(participant_, actuators_topic_, dds::ForUav{id_}),
      odometry_writer_(participant_, odometry_topic_, dds::ForUav{id_}),
      trajectory_writer_(participant_, trajectory_topic_, dds::ForUav{id_}),
      heartbeat_writer_(participant_, heartbeat_topic_, dds::ForUav{id_}),
      wake_(participant_),
      waitset_(participant_),
      wall_origin_(std::chrono::steady_clock::now()),
      rotor_speeds_(static_cast<std::size_t>(vehicle_.rotor_count()), 0.0),
      local_map_(params_.local_map),
      esdf_field_(local_map_.esdf()),
      explored_(params_.explored_map),
      explored_inserter_(explored_),
      explored_map_file_(std::move(files.explored_map)) {
  if (!explored_inserter_.idle_priority()) {
    spdlog::info("agent {}: the explored-map worker runs at normal priority (SCHED_IDLE refused)",
                 id_);
  }
  if (id_ < 1 || id_ > scenario.swarm().count) {
    throw ConfigError("--id " + std::to_string(id_) + " is not a UAV of scenario " +
                      scenario.path() + " (ids 1.." + std::to_string(scenario.swarm().count) + ")");
  }
  if (!files.reference_log.empty()) {
    reference_log_.open(files.reference_log);
    if (!reference_log_)
      throw ConfigError("cannot write the reference log '" + files.reference_log + "'");
    // Format: docs/logs.md. One row per answered tick.
    reference_log_ << "time,uav_id,state,ref_x,ref_y,ref_z,est_x,est_y,est_z,global_valid,global_x,"
                      "global_y,global_z\n";
  }
  if (!files.planner_log.empty()) {
    planner_log_.open(files.planner_log);
    if (!planner_log_)
      throw ConfigError("cannot write the planner log '" + files.planner_log + "'");
    // Format: docs/logs.md. One row per replan.
    planner_log_ << "time,solve_ms,status,iterations,trigger\n";
  }
  waitset_.attach(clock_reader_);
  waitset_.attach(state_reader_);
  waitset_.attach(depth_reader_);
  waitset_.attach(events_reader_);
  waitset_.attach(trajectory_reader_);
  waitset_.attach(mission_reader_);
  waitset_.attach(command_reader_);
  waitset_.attach(heartbeat_reader_);
  heartbeat_status_.attach(heartbeat_reader_.handle());
  waitset_.attach(wake_);
  shutdown_.on_signal([this] { wake_.trigger(); });
  spdlog::info("agent {}: vehicle {} ({} rotors), {} clock", id_, vehicle_.name,
               vehicle_.rotor_count(), lockstep_ ? "lockstep" : "real-time");
}

double AgentNode::wall_now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_origin_).count();
}

void AgentNode::take_inputs() {
  state_reader_.take([&](const swarm_msgs_SimState& s, const dds_sample_info_t&) {
    if (s.uav_id != id_ || (have_state_ && s.tick < own_.tick)) return;
    own_.tick = s.tick;
    own_.stamp = s.stamp;
    own_.position = from_msg(s.position);
    own_.velocity = from_msg(s.velocity);
    own_.orientation_wxyz = {s.orientation.w, s.orientation.x, s.orientation.y, s.orientation.z};
    own_.angular_velocity = from_msg(s.angular_velocity);
    own_.landed = (s.flags & swarm_msgs_SIM_FLAG_LANDED) != 0;
    own_.depth_seq = s.depth_seq;
    own_.specific_force = from_msg(s.specific_force);
    if (!have_state_) note_first_state(s.tick);
    have_state_ = true;
    last_input_wall_ = wall_now();
  });
  if (fsm_.state() == MissionState::kBoot && have_state_) {
    FlightProgress p;
    p.have_state = true;
    if (fsm_.on_tick(p)) transition_log("state");
  }
  depth_reader_.take([&](const swarm_msgs_DepthImage& d, const dds_sample_info_t&) {
    if (d.uav_id != id_) return;
    perception::DepthImage img;
    img.stamp_s = d.stamp;
    img.width = d.width;
    img.height = d.height;
    img.fx = d.fx;
    img.fy = d.fy;
    img.cx = d.cx;
    img.cy = d.cy;
    img.camera_position = from_msg(d.camera_position);
    img.camera_orientation = from_msg(d.camera_orientation);
    img.depth_mm.assign(d.depth_mm._buffer, d.depth_mm._buffer + d.depth_mm._length);
    pending_depth_ = std::move(img);
    newest_depth_seq_ = std::max(newest_depth_seq_, d.seq);
  });
  trajectory_reader_.take([&](const swarm_msgs_Trajectory& t, const dds_sample_info_t&) {
    if (t.uav_id == id_) return;
    bspline::TrajectoryMessage msg;
    msg.uav_id = t.uav_id;
    msg.seq = t.seq;
    msg.start_time_s = t.start_time;
    msg.knot_interval_s = t.knot_interval;
    msg.degree = t.degree;
    for (uint32_t i = 0; i < t.control_points._length; ++i) {
      msg.control_points.push_back(from_msg(t.control_points._buffer[i]));
    }
    std::string error;
    auto spline = bspline::from_message(msg, &error);
    if (!spline) {
      spdlog::warn("agent {}: trajectory {} of UAV {} rejected: {}", id_, t.seq, t.uav_id, error);
      return;
    }
    auto& history = peer_history_[t.uav_id];
    history[t.seq] = std::move(*spline);
    // Keep the newest few: a lockstep tick needs at most the previous one.
    constexpr std::size_t kPeerHistory = 4;
    while (history.size() > kPeerHistory) history.erase(history.begin());
    uint32_t& seq = peer_trajectory_seq_[t.uav_id];
    seq = std::max(seq, t.seq);
  });
  events_reader_.take([&](const swarm_msgs_SimEvent& e, const dds_sample_info_t&) {
    if (e.kind == swarm_msgs_EVENT_SIM_END) sim_ended_ = true;
    if (e.kind == swarm_msgs_EVENT_FAILED && e.uav_id == id_) {
      spdlog::warn("agent {}: simworld declared this agent failed ({})", id_, e.detail);
    }
  });
  mission_reader_.take([&](const swarm_msgs_Mission& m, const dds_sample_info_t&) {
    MissionPlan plan = plan_from_msg(m);
    if (!plan.slot_of(id_)) {
      spdlog::info("agent {}: mission {} does not include this UAV; ignored", id_, m.mission_id);
      return;
    }
    // Kept until the state machine can take it (it may arrive in BOOT, as
    // a transient-local sample, before the first state).
    offered_mission_ = std::move(plan);
  });
  handle_mission_preparation();
  command_reader_.take([&](const swarm_msgs_Command& c, const dds_sample_info_t&) {
    const auto cmd = command_from_msg(c.kind);
    if (!cmd || c.seq <= last_command_seq_) return;
    last_command_seq_ = c.seq;
    pending_commands_.push_back({c.mission_id, *cmd, c.effective_time, c.seq});
  });
  clock_reader_.take([&](const swarm_msgs_Clock& c, const dds_sample_info_t&) {
    // Any clock sample, also the current tick republished while simworld
    // waits for a slow or failed agent, shows that simworld is there.
    last_input_wall_ = wall_now();
    if (c.tick <= answered_tick_ || (pending_tick_ && c.tick <= pending_tick_->tick)) return;
    Tick t{c.tick, c.sim_time, c.dt, static_cast<bool>(c.lockstep), {}};
    for (uint32_t i = 0; i < c.live._length; ++i)
      t.live.emplace_back(c.live._buffer[i].uav_id, c.live._buffer[i].seq);
    pending_tick_ = std::move(t);
  });
  take_heartbeats();
}

bool AgentNode::tick_ready(const Tick& tick) {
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
  if (peers_ready) {
    peer_wait_began_wall_ = -1.0;
    return true;
  }
  if (peer_wait_began_wall_ < 0) peer_wait_began_wall_ = wall_now();
  if (wall_now() - peer_wait_began_wall_ > params_.peer_sync_timeout_s) {
    spdlog::warn("agent {}: tick {}: peers' trajectories missing after {} s; planning without them",
                 id_, tick.tick, params_.peer_sync_timeout_s);
    peer_wait_began_wall_ = -1.0;
    return true;
  }
  return false;
}

std::vector<planner::PeerTrajectory> AgentNode::peers_for_tick(const Tick& tick) const {
  std::vector<planner::PeerTrajectory> out;
  out.reserve(peer_history_.size() + lost_bodies_.size());
  for (const auto& [id, history] : peer_history_) {
    if (history.empty() || lost_bodies_.count(id)) continue;
    const auto live = std::find_if(tick.live.begin(), tick.live.end(),
                                   [id = id](const auto& entry) { return entry.first == id; });
    // In lockstep, the plan the clock announces (the newest at or below
    // it); in real time, the newest.
    auto it = history.end();
    if (tick.lockstep && live != tick.live.end()) {
      it = history.upper_bound(live->second);
      if (it == history.begin()) continue;
    }
    --it;
    const bool is_live = membership_.has_mission() ? membership_.is_live(id)
                                                   : !tick.lockstep || live != tick.live.end();
    // A rejoined peer catching up is avoided, not in the formation term.
    const bool in_formation = !membership_.has_mission() || membership_.in_formation(id);
    out.push_back({id, it->second, is_live, in_formation});
  }
  // A lost peer's body as a peer that is not live and never ages, where it
  // is predicted to be now: the planner holds it there for this tick and
  // avoids it (peer_prediction.hpp).
  constexpr int kBodyDegree = 3;
  constexpr double kBodyKnotInterval = 1.0;  // s, any: the spline is constant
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

void AgentNode::integrate_depth(const Tick& tick,
                                const std::vector<planner::PeerTrajectory>& peers) {
  if (!pending_depth_) return;
  perception::DepthImage img = std::move(*pending_depth_);
  pending_depth_.reset();
  // Before the route the peers have no broadcast plans to mask them with,
  // and the area around home is kept free of obstacles; map from EXECUTING on.
  const MissionState st = fsm_.state();
  if (st == MissionState::kBoot || st == MissionState::kReady ||
      st == MissionState::kMissionReceived || st == MissionState::kTakeoff ||
      st == MissionState::kLanded) {
    return;
  }
  std::vector<Eigen::Vector3d> centres;
  for (const planner::PeerTrajectory& p : peers)
    centres.push_back(p.spline.evaluate(img.stamp_s, 0));
  const int masked = perception::mask_spheres(img, centres, params_.peer_mask_radius_m);
  if (spdlog::should_log(spdlog::level::debug)) {
    // Diagnostics for lockstep reproducibility: what entered the map.
    uint64_t sum = 0;
    for (uint16_t d : img.depth_mm) sum = sum * 31 + d;
    spdlog::debug("agent {}: tick {} depth stamp {:.3f} hash {} masked {}", id_, tick.tick,
                  img.stamp_s, sum, masked);
  }
  const perception::FrameUpdate u = local_map_.integrate_frame(img);
  if (u.ok) {
    ++depth_frames_;
    if (explored_.scan_due(img.stamp_s)) {
      explored_.mark_scanned(img.stamp_s);
      explored_inserter_.submit(img.camera_position, perception::backproject_to_world(
                                                         img, params_.explored_map.pixel_stride));
    }
  } else if (++depth_rejected_ <= 5) {
    spdlog::warn("agent {}: tick {}: depth frame rejected: {}", id_, tick.tick, u.error);
  }
}

void AgentNode::publish_trajectory(const bspline::UniformBSpline& spline) {
  const bspline::TrajectoryMessage msg = bspline::to_message(spline, id_, ++trajectory_seq_);
  std::vector<swarm_msgs_Vec3> cps;
  for (const Eigen::Vector3d& p : msg.control_points) cps.push_back(to_msg(p));
  swarm_msgs_Trajectory t{};
  t.uav_id = id_;
  t.seq = msg.seq;
  t.start_time = msg.start_time_s;
  t.knot_interval = msg.knot_interval_s;
  t.degree = msg.degree;
  t.control_points = {static_cast<uint32_t>(cps.size()), static_cast<uint32_t>(cps.size()),
                      cps.data(), false};
  if (const dds_return_t rc = trajectory_writer_.write(t); rc < 0) {
    spdlog::error("agent {}: writing swarm/trajectory failed: {}", id_, dds::retcode_text(rc));
  }
  own_plan_ = spline;
}

void AgentNode::handle_mission_preparation() {
  if (preparing_.valid()) {
    if (preparing_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    auto result = preparing_.get();
    if (auto* prepared = std::get_if<PreparedMission>(&result)) {
      const uint32_t id = prepared->plan.mission_id;
      if (fsm_.on_mission(id)) {
        spdlog::info(
            "agent {}: mission {} ready: {} waypoints, route ends at t={:.1f} s (mission time)",
            id_, id, prepared->plan.waypoints.size(), prepared->central.trajectory.end_time());
        mission_ = prepared->plan;
        install_membership(*mission_);
        flight_.set_mission(std::move(*prepared));
        transition_log("mission");
        publish_heartbeat();
      }
    } else {
      rejected_mission_id_ = preparing_id_;
      spdlog::error("agent {}: mission {} cannot be flown: {}", id_, preparing_id_,
                    std::get<std::string>(result));
    }
    return;
  }
  if (!offered_mission_ || !have_state_) return;
  const bool can_take =
      fsm_.state() == MissionState::kReady || fsm_.state() == MissionState::kMissionReceived;
  const uint32_t id = offered_mission_->mission_id;
  if (!can_take || id == fsm_.mission_id() || id == rejected_mission_id_) {
    offered_mission_.reset();
    return;
  }
  preparing_id_ = id;
  spdlog::info("agent {}: planning mission {} ({} waypoints)", id_, id,
               offered_mission_->waypoints.size());
  // A late joiner (note_first_state) takes off late from where its body
  // lies, so the normal take-off need not fit.
  preparing_ = std::async(std::launch::async, prepare_mission, *offered_mission_, id_,
                          own_.position, params_.flight, params_.flight_manager, !late_joiner_);
  offered_mission_.reset();
}

void AgentNode::apply_due_commands(double now) {
  // In lockstep an agent that simworld does not list (dropped, or restarted
  // and not readmitted yet) keeps EXECUTE until it is listed again: it must
  // not take off with a body simworld's failsafe owns.
  const bool hold_execute = lockstep_ && membership_.self_out();
  auto held = [&](const PendingCommand& c) {
    return hold_execute && c.command == MissionCommand::kExecute;
  };
  auto due = [&](const PendingCommand& c) { return c.effective_time <= now && !held(c); };
  for (const PendingCommand& c : pending_commands_) {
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

void AgentNode::run_tick(const Tick& tick) {
  if (answered_tick_ == 0) stages_.restart();  // profile the ticks, not the start-up
  stages_.enter(kStageFlight);
  clock_.update(tick.sim_time);
  // The view first: a command waits while simworld does not list this agent.
  update_membership(tick);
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
  stages_.enter(kStagePerception);
  integrate_depth(tick, peers);
  stages_.enter(kStageFlight);
  FlightWorld world;
  world.field = &esdf_field_;
  world.peers = peers;
  world.own_in_formation = !membership_.has_mission() || membership_.in_formation(id_);
  const FlightOutput out =
      flight_.step(fsm_.state(), tick.sim_time, tick.dt, est, progress.landed, progress, world);
  if (out.replan) stages_.attribute(kStagePlanning, 1e-3 * out.replan->solve_ms);
  stages_.enter(kStageOutput);
  rotor_speeds_ = out.rotor_speeds;
  // Broadcast before answering the tick, so that the answer's
  // trajectory_seq covers it.
  if (out.new_plan) publish_trajectory(*out.new_plan);
  if (out.plan_status && *out.plan_status != planner::PlanStatus::kOptimized) {
    ++plan_fallbacks_;
    if (plan_fallbacks_ <= 5 || plan_fallbacks_ % 100 == 0) {
      spdlog::warn(
          "agent {}: t={:.2f} s replan #{} not optimized: {} (attempts: {}; last check: {} at "
          "t={:.2f} s, obstacle {:.2f} m, peer {:.2f} m, speed {:.2f} m/s, acc {:.2f} m/s2)",
          id_, tick.sim_time, plan_fallbacks_, planner::to_string(*out.plan_status),
          out.plan_attempts, planner::to_string(out.plan_check.failure),
          out.plan_check.first_failure_time_s, out.plan_check.min_obstacle_distance_m,
          out.plan_check.min_peer_distance_m, out.plan_check.max_speed_mps,
          out.plan_check.max_acceleration_mps2);
    }
  }
  if (planner_log_.is_open() && out.replan) {
    const ReplanRecord& r = *out.replan;
    planner_log_ << fmt::format(
        "{:.4f},{:.4f},{},{},{}\n", tick.sim_time, r.solve_ms, planner::to_string(r.status),
        r.iterations,
        r.trigger == planner::ReplanTrigger::kNone ? "periodic" : planner::to_string(r.trigger));
  }
  if (reference_log_.is_open()) {
    const auto g = flight_.global_reference(tick.sim_time);
    const Eigen::Vector3d r = out.motors_on ? out.reference.position : est.position;
    const Eigen::Vector3d gp = g.value_or(Eigen::Vector3d::Zero());
    reference_log_ << fmt::format(
        "{:.4f},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{:.4f},{:.4f},{:.4f}\n",
        tick.sim_time, id_, to_string(fsm_.state()), r.x(), r.y(), r.z(), est.position.x(),
        est.position.y(), est.position.z(), g ? 1 : 0, gp.x(), gp.y(), gp.z());
  }
  if (fsm_.on_tick(progress)) {
    transition_log("tick");
    publish_heartbeat();
  }
  if (fsm_.airborne_state()) airborne_time_s_ += tick.dt;

  swarm_msgs_Actuators a{};
  a.uav_id = id_;
  a.tick = tick.tick;
  a.trajectory_seq = trajectory_seq_;
  a.rotor_speeds._buffer = rotor_speeds_.data();
  a.rotor_speeds._length = static_cast<uint32_t>(rotor_speeds_.size());
  a.rotor_speeds._maximum = a.rotor_speeds._length;
  a.rotor_speeds._release = false;
  // On the grid k * odometry_period_s of simulated time, so that every run
  // publishes the same samples.
  const double period = params_.odometry_period_s;
  if (period <= 0.0 || tick.sim_time >= next_odometry_s_ - kOdometryGridSlack * period) {
    publish_odometry(est);
    if (period > 0.0)
      next_odometry_s_ = (std::floor(tick.sim_time / period + kOdometryGridSlack) + 1.0) * period;
  }
  // Out of the swarm (dropped, or a late joiner not yet readmitted), the
  // agent does not answer: simworld ignores a failed agent's answers, and
  // a tick that still lists its id is its dead predecessor's.
  const bool answer = !(tick.lockstep && membership_.self_out());
  if (const dds_return_t rc = answer ? actuators_writer_.write(a) : DDS_RETCODE_OK; rc < 0) {
    spdlog::error("agent {}: writing sim/actuators failed: {}", id_, dds::retcode_text(rc));
  }
  answered_tick_ = tick.tick;
}

void AgentNode::publish_odometry(const ControllerState& estimate) {
  // The state estimate (EKF or direct), as the controller uses it.
  swarm_msgs_Odometry o{};
  o.uav_id = id_;
  o.stamp = own_.stamp;
  o.position = to_msg(estimate.position);
  o.velocity = to_msg(estimate.velocity);
  o.orientation = to_msg(estimate.orientation.normalized());
  o.angular_velocity = to_msg(estimate.angular_velocity_body);
  if (const dds_return_t rc = odometry_writer_.write(o); rc < 0) {
    spdlog::error("agent {}: writing swarm/odometry failed: {}", id_, dds::retcode_text(rc));
  }
}

void AgentNode::publish_heartbeat() {
  swarm_msgs_Heartbeat hb{};
  hb.uav_id = id_;
  hb.seq = ++heartbeat_seq_;
  hb.stamp = clock_.valid() ? clock_.now() : 0.0;
  hb.state = to_msg(fsm_.state());
  hb.is_central = membership_.has_mission() ? membership_.is_central()
                                            : mission_ && mission_->central_uav_id == id_;
  hb.mission_id = fsm_.mission_id();
  hb.flight_time_left = params_.endurance_s - airborne_time_s_;
  hb.last_tick = answered_tick_;
  if (const dds_return_t rc = heartbeat_writer_.write(hb); rc < 0) {
    spdlog::error("agent {}: writing swarm/heartbeat failed: {}", id_, dds::retcode_text(rc));
  }
  last_heartbeat_wall_ = wall_now();
}

void AgentNode::transition_log(const char* cause) {
  spdlog::info("agent {}: -> {} ({}; {})", id_, to_string(fsm_.state()), fsm_.last_reason(), cause);
}

int AgentNode::run() {
  spdlog::info("agent {}: waiting for simworld's clock", id_);
  publish_heartbeat();
  while (!shutdown_.requested() && !sim_ended_) {
    stages_.enter(kStageWait);
    waitset_.wait(kMaxWaitSlice);
    stages_.enter(kStageInputs);
    take_inputs();
    handle_mission_preparation();
    if (pending_tick_ && tick_ready(*pending_tick_)) {
      run_tick(*pending_tick_);
      pending_tick_.reset();
    }
    stages_.enter(kStageOther);
    const double wall = wall_now();
    excuse_own_stop(wall);
    if (wall - last_heartbeat_wall_ >= params_.heartbeat_period_s) publish_heartbeat();
    if (fsm_.airborne_state() && wall - last_input_wall_ > params_.input_timeout_s) {
      FlightProgress lost;
      lost.have_state = have_state_;
      lost.inputs_lost = true;
      if (fsm_.on_tick(lost)) transition_log("input timeout");
    }
  }
  spdlog::info("agent {}: {} in state {}; {} depth frames mapped, {} rejected", id_,
               sim_ended_ ? "simulation ended" : "stopping", to_string(fsm_.state()), depth_frames_,
               depth_rejected_);
  explored_inserter_.finish();
  if (!explored_map_file_.empty()) {
    std::string error;
    if (explored_.write_binary(explored_map_file_, &error)) {
      spdlog::info("agent {}: explored map written to {}", id_, explored_map_file_);
    } else {
      spdlog::error("agent {}: cannot write the explored map: {}", id_, error);
      return 1;
    }
  }
  return 0;
}

}  // namespace swarm::agent
