// AgentCore's membership wiring: this tick's view (lockstep: the clock's
// live list; real time: heartbeat ages and DDS status) into lost bodies,
// rejoins and central changes for the flight manager, the planner's peers
// and the log. The rules themselves live in agent/membership.
#include <spdlog/spdlog.h>

#include <algorithm>

#include "swarm/runtime/agent_core.hpp"

namespace swarm::agent {

void AgentCore::install_membership(const MissionPlan& plan) {
  membership_.set_mission(mission_members(plan), plan.central_uav_id);
  update_landing_obstacles();  // the members leave the UAVs on the ground
}

void AgentCore::update_landing_obstacles() {
  // Where each lost body comes to rest and where the UAVs on the ground
  // lie: nobody lands on them.
  constexpr double kLongAfterS = 1.0e3;  // s, the prediction's limit
  const double ground_z = mission_ ? mission_->waypoints.front().position.z() : 0.0;
  std::map<uint16_t, Eigen::Vector3d> rest;
  for (const auto& [id, body] : lost_bodies_) {
    rest[id] =
        predict_lost_body(body.position, body.velocity, kLongAfterS, ground_z, params_.membership);
  }
  const std::vector<uint16_t> live =
      membership_.has_mission() ? membership_.live_members() : std::vector<uint16_t>{};
  flight_.set_landing_obstacles(landing_obstacles(id_, live, rest, ground_sightings_),
                                params_.membership.body_landing_clearance_m);
}

void AgentCore::update_membership(const ClockTick& tick, double wall) {
  std::vector<MembershipChange> changes;
  if (tick.lockstep) {
    std::vector<uint16_t> live;
    for (const auto& [id, seq] : tick.live) live.push_back(id);
    changes = membership_.on_lockstep_view(live);
  } else {
    changes = membership_.update_real_time(wall);
  }
  for (const MembershipChange& c : changes) {
    switch (c.kind) {
      case MembershipChange::Kind::kLost: {
        if (c.id == id_) {
          on_self_dropped(tick);
          break;
        }
        // The body starts where its last announced plan puts it now.
        std::optional<LostBody> body;
        auto h = peer_history_.find(c.id);
        if (h != peer_history_.end() && !h->second.empty()) {
          // Lockstep: the plan the last clock announced (the same on every
          // agent); real time: the newest received.
          auto seq = last_announced_seq_.find(c.id);
          auto it = !tick.lockstep || seq == last_announced_seq_.end()
                        ? h->second.end()
                        : h->second.upper_bound(seq->second);
          if (it != h->second.begin()) {
            --it;
            const double t = std::min(tick.sim_time, it->second.end_time());
            LostBody b{it->second.evaluate(t, 0), it->second.evaluate(t, 1), tick.sim_time};
            if (tick.sim_time > it->second.end_time()) b.velocity.setZero();  // held at its end
            if (b.position.allFinite() && b.velocity.allFinite()) body = b;
          }
        }
        if (body) lost_bodies_[c.id] = *body;
        update_landing_obstacles();  // also without a body: where it lies, if reported
        spdlog::warn(
            "agent {}: t={:.3f} s tick {}: peer {} lost ({}); formation over {} live members{}",
            id_, tick.sim_time, tick.tick, c.id, to_string(c.reason),
            membership_.live_members().size(),
            body ? fmt::format(", its body avoided from ({:.2f}, {:.2f}, {:.2f})",
                               body->position.x(), body->position.y(), body->position.z())
                 : std::string());
        break;
      }
      case MembershipChange::Kind::kRejoined:
        if (c.id == id_) {
          on_self_readmitted(tick);
        } else {
          on_peer_rejoined(tick, c.id);
        }
        break;
      case MembershipChange::Kind::kInFormation:
        break;  // reported by update_catch_up
      case MembershipChange::Kind::kCentralChanged:
        spdlog::warn("agent {}: t={:.3f} s tick {}: central UAV is now {} (was {}){}", id_,
                     tick.sim_time, tick.tick, c.id, c.previous,
                     c.id == id_ ? "; this UAV takes the role" : "");
        break;
    }
  }
  update_catch_up(tick);
  if (sightings_changed_ || !changes.empty()) {
    // A rejoined member leaves the obstacles once live, a reported
    // touch-down joins them: at a tick boundary.
    sightings_changed_ = false;
    update_landing_obstacles();
  }
  if (!changes.empty()) queue_heartbeat(wall);
  for (const auto& [id, seq] : tick.live) last_announced_seq_[id] = seq;
}

}  // namespace swarm::agent
