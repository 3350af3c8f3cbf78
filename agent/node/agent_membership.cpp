// The node's swarm-membership wiring: heartbeats and DDS status reports in,
// the membership's verdicts (lost, rejoined, new central) out to the flight
// manager, the planner's peers and the log. Split from agent_node.cpp, which
// keeps the tick loop; the rules themselves live in agent/membership.
#include <spdlog/spdlog.h>

#include <algorithm>

#include "agent_node.hpp"
#include "swarm/dds/convert.hpp"

namespace swarm::agent {

void AgentNode::take_heartbeats() {
  const double wall = wall_now();
  heartbeat_reader_.take([&](const swarm_msgs_Heartbeat& hb, const dds_sample_info_t& info) {
    if (hb.uav_id == id_) return;
    heartbeat_writer_uav_[info.publication_handle] = hb.uav_id;
    heartbeat_instance_uav_[info.instance_handle] = hb.uav_id;
    membership_.on_heartbeat(hb.uav_id, wall);
  });
  std::vector<dds::LivelinessReport> liveliness;
  std::vector<dds::DeadlineReport> deadlines;
  heartbeat_status_.drain(liveliness, deadlines);
  for (const dds::LivelinessReport& r : liveliness) {
    // A merged report (several writers) names only one: its direction is
    // unknown, and the heartbeat age rule finds the losses it hides.
    const std::optional<bool> alive = r.alive();
    auto it = heartbeat_writer_uav_.find(r.writer);
    if (alive && it != heartbeat_writer_uav_.end())
      membership_.on_liveliness(it->second, *alive, wall);
  }
  for (const dds::DeadlineReport& d : deadlines) {
    auto it = heartbeat_instance_uav_.find(d.instance);
    if (it != heartbeat_instance_uav_.end()) membership_.on_deadline_missed(it->second, wall);
  }
}

void AgentNode::install_membership(const MissionPlan& plan) {
  // Capability to be central: closeness of the slot to the formation's
  // centre (the reference every slot is offset from), in mm; ties go to the
  // lowest id (docs/resilience.md). Only mission data: the same on every
  // agent.
  std::vector<Member> members;
  for (const MissionSlot& s : plan.slots) {
    members.push_back({s.uav_id, -static_cast<int64_t>(std::llround(s.offset.norm() * 1000.0))});
  }
  membership_.set_mission(std::move(members), plan.central_uav_id);
}

void AgentNode::update_landing_obstacles() {
  // Where each lost body comes to rest: nobody lands on it.
  constexpr double kLongAfterS = 1.0e3;  // s, the prediction's limit
  const double ground_z = mission_ ? mission_->waypoints.front().position.z() : 0.0;
  std::vector<Eigen::Vector3d> spots;
  for (const auto& [id, body] : lost_bodies_) {
    spots.push_back(
        predict_lost_body(body.position, body.velocity, kLongAfterS, ground_z, params_.membership));
  }
  flight_.set_landing_obstacles(std::move(spots), params_.membership.body_landing_clearance_m);
}

void AgentNode::update_membership(const Tick& tick) {
  std::vector<MembershipChange> changes;
  if (tick.lockstep) {
    std::vector<uint16_t> live;
    for (const auto& [id, seq] : tick.live) live.push_back(id);
    changes = membership_.on_lockstep_view(live);
  } else {
    changes = membership_.update_real_time(wall_now());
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
        if (body) {
          lost_bodies_[c.id] = *body;
          update_landing_obstacles();
        }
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
  if (!changes.empty()) publish_heartbeat();
  for (const auto& [id, seq] : tick.live) last_announced_seq_[id] = seq;
}

}  // namespace swarm::agent
