// AgentCore's rejoin wiring (docs/resilience.md, "Rejoin"): what the agent
// does when simworld drops it, when simworld readmits it, when a peer
// rejoins, and how rejoined members (itself included) are taken back into
// the formation term. The rules live in agent/membership (SwarmMembership),
// agent/mission (on_dropped) and agent/flight (late_takeoff.hpp).
#include <spdlog/spdlog.h>

#include <algorithm>

#include "swarm/runtime/agent_core.hpp"

namespace swarm::agent {

void AgentCore::drop_stale_state() {
  // Nothing from before the drop may steer the UAV: the last depth frame
  // (taken where the UAV was), the estimator's state, a peer wait begun
  // before the stop, and its own last plan. The local map is kept: the
  // obstacles it holds do not move. Peers' plans are taken per tick by the
  // seq the clock announces, so older ones are never used.
  pending_depth_.reset();
  estimator_->reset();
  peer_wait_began_wall_ = -1.0;
  own_plan_.reset();
}

void AgentCore::note_first_state(uint64_t tick) {
  // simworld starts the clock only after EXECUTE, so a first state of a
  // later tick comes to a process that was not there at the start.
  if (!lockstep_ || tick == 0) return;
  late_joiner_ = true;
  membership_.begin_as_late_joiner();
  spdlog::warn(
      "agent {}: the clock already runs (tick {}): joining late, out of the swarm until simworld "
      "readmits this agent",
      id_, tick);
}

void AgentCore::excuse_own_stop(double wall) {
  // The input timeout measures simworld's silence while this process runs.
  // Two checks further apart than the timeout mean the process itself did
  // not run (stopped, e.g. SIGSTOP, or stalled in one tick): it judges its
  // inputs afresh on what arrives next, not on the gap, and the
  // membership view then tells it whether it was dropped.
  if (wall - last_timeout_check_wall_ > params_.input_timeout_s) {
    spdlog::warn("agent {}: this process did not run for {:.2f} s; inputs judged afresh", id_,
                 wall - last_timeout_check_wall_);
    last_input_wall_ = std::max(last_input_wall_, wall);
  }
  last_timeout_check_wall_ = wall;
}

void AgentCore::on_self_dropped(const ClockTick& tick) {
  // simworld's failsafe owns the body now (it lands it); the agent stands
  // by on the ground state with its mission and asks to rejoin through its
  // heartbeat's MISSION_RECEIVED state.
  const bool stood_by = fsm_.on_dropped();
  drop_stale_state();
  if (stood_by && executed_) pending_commands_.push_back(*executed_);
  spdlog::warn(
      "agent {}: t={:.3f} s tick {}: simworld dropped this agent from the swarm; not acting on "
      "stale state{}",
      id_, tick.sim_time, tick.tick,
      stood_by ? "; standing by to rejoin (MISSION_RECEIVED)" : " (FAILSAFE)");
  if (stood_by) transition_log("dropped");
}

void AgentCore::on_self_readmitted(const ClockTick& tick) {
  // Continue the trajectory seq above what simworld announced for this UAV,
  // also as a new process: the peers keep the newest plans by seq.
  for (const auto& [id, seq] : tick.live) {
    if (id == id_) trajectory_seq_ = std::max(trajectory_seq_, seq);
  }
  drop_stale_state();
  spdlog::warn(
      "agent {}: t={:.3f} s tick {}: simworld readmitted this agent (rejoin); late take-off from "
      "({:.2f}, {:.2f}, {:.2f}), catching up with its slot",
      id_, tick.sim_time, tick.tick, own_.position.x(), own_.position.y(), own_.position.z());
}

void AgentCore::on_peer_rejoined(const ClockTick& tick, uint16_t id) {
  if (tick.lockstep) {
    // Its body stays avoided until the clock announces a plan of its own
    // newer than the one listed now (its climb), the same tick everywhere.
    for (const auto& [peer, seq] : tick.live) {
      if (peer == id) rejoin_seq_[id] = seq;
    }
  } else {
    lost_bodies_.erase(id);
    update_landing_obstacles();
  }
  spdlog::info(
      "agent {}: t={:.3f} s tick {}: peer {} rejoined; avoided, out of the formation term until "
      "back in its slot",
      id_, tick.sim_time, tick.tick, id);
}

void AgentCore::update_catch_up(const ClockTick& tick) {
  std::map<uint16_t, uint32_t> announced;
  for (const auto& [id, seq] : tick.live) announced[id] = seq;
  for (auto it = rejoin_seq_.begin(); it != rejoin_seq_.end();) {
    auto a = announced.find(it->first);
    if (a != announced.end() && a->second > it->second) {
      lost_bodies_.erase(it->first);
      update_landing_obstacles();
      it = rejoin_seq_.erase(it);
    } else {
      ++it;
    }
  }
  if (!mission_ || !membership_.has_mission()) return;
  const std::optional<PreparedMission>& prepared = flight_.mission();
  if (!prepared) return;
  const double tau = flight_.mission_time(tick.sim_time);
  for (uint16_t id : membership_.catching_up_members()) {
    // The plan every agent holds for this member at this tick: the one
    // the clock announces (for itself: its newest, which the clock lists).
    const bspline::UniformBSpline* plan = nullptr;
    if (id == id_) {
      if (own_plan_) plan = &*own_plan_;
    } else if (!lost_bodies_.count(id)) {
      auto h = peer_history_.find(id);
      auto a = announced.find(id);
      if (h != peer_history_.end() && a != announced.end())
        plan = plan_at_or_below(h->second, a->second);
    }
    const auto slot = mission_->slot_of(id);
    if (!plan || !slot) continue;
    const Eigen::Vector3d at = plan->evaluate(tick.sim_time);
    const Eigen::Vector3d want = prepared->frame->slot_reference(tau, slot->offset).position;
    if (auto change = membership_.on_slot_distance(id, (at - want).norm())) {
      spdlog::info("agent {}: t={:.3f} s tick {}: {} back in formation ({:.2f} m from its slot)",
                   id_, tick.sim_time, tick.tick,
                   id == id_ ? std::string("this UAV is") : fmt::format("peer {} is", id),
                   (at - want).norm());
    }
  }
}

}  // namespace swarm::agent
