// AgentCore's inputs, mission preparation, heartbeats and supervision
// between ticks; the tick itself is in core_tick.cpp.
#include "swarm/runtime/agent_core.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

namespace swarm::agent {
namespace {

// Plans kept per peer: a lockstep tick needs at most the previous one.
constexpr std::size_t kPeerHistory = 4;

}  // namespace

AgentCore::AgentCore(uint16_t uav_id, const vehicle::VehicleParams& vehicle, AgentParams params,
                     bool lockstep)
    : id_(uav_id),
      params_(std::move(params)),
      lockstep_(lockstep),
      flight_(uav_id, vehicle, params_.flight, params_.flight_manager, params_.planner),
      estimator_(make_state_estimator(params_.estimation, params_.flight.estimator)),
      membership_(uav_id, params_.membership),
      odometry_grid_(params_.odometry_period_s),
      local_map_(params_.local_map),
      esdf_field_(local_map_.esdf()),
      explored_(params_.explored_map),
      explored_inserter_(explored_),
      map_grid_(params_.map_share.period_s) {
  local_map_.set_change_log(params_.map_share.enabled);
  if (params_.map_share.enabled) {
    local_map_.set_peer_hold({params_.map_share.hold_radius_m,
                              static_cast<std::size_t>(params_.map_share.max_held_voxels)});
  }
  if (!explored_inserter_.idle_priority()) {
    spdlog::info("agent {}: the explored-map worker runs at normal priority (SCHED_IDLE refused)",
                 id_);
  }
}

void AgentCore::accept_state(const OwnState& state, double wall) {
  if (have_state_ && state.tick < own_.tick) return;
  own_ = state;
  if (!have_state_) note_first_state(state.tick);
  have_state_ = true;
  last_input_wall_ = wall;
  if (fsm_.state() == MissionState::kBoot) {
    FlightProgress p;
    p.have_state = true;
    if (fsm_.on_tick(p)) transition_log("state");
  }
}

void AgentCore::accept_depth(perception::DepthImage image, uint32_t seq) {
  pending_depth_ = std::move(image);
  newest_depth_seq_ = std::max(newest_depth_seq_, seq);
}

void AgentCore::accept_peer_trajectory(uint16_t uav_id, uint32_t seq,
                                       bspline::UniformBSpline spline) {
  if (uav_id == id_) return;
  PlanHistory& history = peer_history_[uav_id];
  history.insert_or_assign(seq, std::move(spline));
  while (history.size() > kPeerHistory) history.erase(history.begin());
  uint32_t& newest = peer_trajectory_seq_[uav_id];
  newest = std::max(newest, seq);
}

void AgentCore::accept_sim_event(const SimEvent& event) {
  if (event.kind == SimEventKind::kSimEnd) sim_ended_ = true;
  const bool touched_down =
      event.kind == SimEventKind::kLanded || event.kind == SimEventKind::kCollisionGround;
  if ((touched_down || event.kind == SimEventKind::kSpawned) && event.uav_id != id_ &&
      event.position.allFinite()) {
    ground_sightings_[event.uav_id] = GroundSighting{event.position, touched_down};
    sightings_changed_ = true;
  }
  if (event.kind == SimEventKind::kFailed && event.uav_id == id_) {
    spdlog::warn("agent {}: simworld declared this agent failed ({})", id_, event.detail);
  }
}

void AgentCore::accept_mission(MissionPlan plan) {
  if (!plan.slot_of(id_) && !plan.is_standby(id_)) {
    spdlog::info("agent {}: mission {} does not include this UAV; ignored", id_, plan.mission_id);
    return;
  }
  // Kept until the state machine can take it (it may arrive in BOOT, as a
  // transient-local sample, before the first state).
  offered_mission_ = std::move(plan);
}

void AgentCore::accept_command(const CommandSample& command) {
  const uint32_t mine = preparing_.valid() ? preparing_id_ : fsm_.mission_id();
  auto drop = [&](const char* why) {
    if (counters_.commands_dropped++ == 0) {
      spdlog::warn(
          "agent {}: {} for mission {} (seq {}) dropped: {} (the first; the others are "
          "counted)",
          id_, to_string(command.command), command.mission_id, command.seq, why);
    }
  };
  if (mine != 0 && command.mission_id != mine) {
    drop("not the mission this agent holds");
    return;
  }
  if (mine != 0) {  // what was kept while the mission was unknown
    std::erase_if(command_seq_, [mine](const auto& kv) { return kv.first != mine; });
    std::erase_if(pending_commands_,
                  [mine](const CommandSample& c) { return c.mission_id != mine; });
  }
  auto it = command_seq_.find(command.mission_id);
  if (it == command_seq_.end()) {
    if (command_seq_.size() >= kMaxCommandMissions) {
      drop("commands of too many missions before this agent has one");
      return;
    }
    it = command_seq_.emplace(command.mission_id, 0).first;
  }
  if (command.seq <= it->second) return;  // a repeat or an older command
  if (pending_commands_.size() >= kMaxPendingCommands) {
    drop("too many commands waiting for their effective time");
    return;
  }
  it->second = command.seq;
  pending_commands_.push_back(command);
}

void AgentCore::accept_clock(ClockTick tick, double wall) {
  // Any clock sample, also the current tick republished while simworld
  // waits for a slow or failed agent, shows that simworld is there.
  last_input_wall_ = wall;
  if (tick.tick <= answered_tick_ || (pending_tick_ && tick.tick <= pending_tick_->tick)) return;
  pending_tick_ = std::move(tick);
}

void AgentCore::accept_peer_heartbeat(uint16_t uav_id, double wall) {
  membership_.on_heartbeat(uav_id, wall);
}

void AgentCore::accept_peer_liveliness(uint16_t uav_id, bool alive, double wall) {
  membership_.on_liveliness(uav_id, alive, wall);
}

void AgentCore::accept_peer_deadline_missed(uint16_t uav_id, double wall) {
  membership_.on_deadline_missed(uav_id, wall);
}

std::optional<Heartbeat> AgentCore::poll_mission_preparation(double wall) {
  if (preparing_.valid()) {
    if (preparing_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
      return std::nullopt;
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
        return heartbeat(wall);
      }
    } else {
      rejected_mission_id_ = preparing_id_;
      const std::string& why = std::get<std::string>(result);
      spdlog::error("agent {}: mission {} cannot be flown: {}", id_, preparing_id_, why);
      // The ground station learns it from the heartbeat (state and detail)
      // at once instead of waiting out its ready timeout.
      if (fsm_.on_rejected(preparing_id_, "mission " + std::to_string(preparing_id_) +
                                              " cannot be flown: " + why)) {
        detail_ = fsm_.last_reason();
        transition_log("mission rejected");
        return heartbeat(wall);
      }
    }
    return std::nullopt;
  }
  if (!offered_mission_ || !have_state_) return std::nullopt;
  const bool can_take =
      fsm_.state() == MissionState::kReady || fsm_.state() == MissionState::kMissionReceived ||
      fsm_.state() == MissionState::kStandby || fsm_.state() == MissionState::kRejected;
  const uint32_t id = offered_mission_->mission_id;
  if (!can_take || id == fsm_.mission_id() || id == rejected_mission_id_) {
    offered_mission_.reset();
    return std::nullopt;
  }
  if (!offered_mission_->slot_of(id_)) {
    // Listed as standing by: no reference to prepare, stay on the ground.
    offered_mission_.reset();
    if (!fsm_.on_standby(id)) return std::nullopt;
    detail_ = "not selected for mission " + std::to_string(id);
    spdlog::info("agent {}: mission {} does not select this UAV; standing by on the ground", id_,
                 id);
    transition_log("standby");
    return heartbeat(wall);
  }
  preparing_id_ = id;
  spdlog::info("agent {}: planning mission {} ({} waypoints)", id_, id,
               offered_mission_->waypoints.size());
  // A late joiner (note_first_state) takes off late from where its body
  // lies, so the normal take-off need not fit.
  preparing_ = std::async(std::launch::async, prepare_mission, *offered_mission_, id_,
                          own_.position, params_.flight, params_.flight_manager, !late_joiner_);
  offered_mission_.reset();
  return std::nullopt;
}

Heartbeat AgentCore::heartbeat(double wall) {
  Heartbeat hb;
  hb.uav_id = id_;
  hb.seq = ++heartbeat_seq_;
  hb.stamp = clock_.valid() ? clock_.now() : 0.0;
  hb.state = fsm_.state();
  hb.is_central = membership_.has_mission() ? membership_.is_central()
                                            : mission_ && mission_->central_uav_id == id_;
  hb.mission_id = fsm_.mission_id();
  hb.flight_time_left = params_.endurance_s - airborne_time_s_;
  hb.last_tick = answered_tick_;
  // What a restarted ground station needs to republish this EXECUTE for a
  // member that joins after it (docs/resilience.md, "Ground station loss").
  if (executed_ && executed_->mission_id == hb.mission_id) {
    hb.execute_time = executed_->effective_time;
    hb.execute_seq = executed_->seq;
  }
  if (hb.state == MissionState::kStandby || hb.state == MissionState::kRejected) {
    hb.detail = detail_.substr(0, Heartbeat::kMaxDetail);
  }
  last_heartbeat_wall_ = wall;
  return hb;
}

void AgentCore::queue_heartbeat(double wall) { heartbeats_out_.push_back(heartbeat(wall)); }

std::optional<Heartbeat> AgentCore::supervise(double wall) {
  excuse_own_stop(wall);
  std::optional<Heartbeat> hb;
  if (wall - last_heartbeat_wall_ >= params_.heartbeat_period_s) hb = heartbeat(wall);
  if (fsm_.airborne_state() && wall - last_input_wall_ > params_.input_timeout_s) {
    FlightProgress lost;
    lost.have_state = have_state_;
    lost.inputs_lost = true;
    if (fsm_.on_tick(lost)) transition_log("input timeout");
  }
  return hb;
}

void AgentCore::transition_log(const char* cause) const {
  spdlog::info("agent {}: -> {} ({}; {})", id_, to_string(fsm_.state()), fsm_.last_reason(), cause);
}

const exploredmap::ExploredMap& AgentCore::finish_explored_map() {
  explored_inserter_.finish();
  return explored_;
}

}  // namespace swarm::agent
