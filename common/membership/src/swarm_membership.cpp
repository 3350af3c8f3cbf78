#include "swarm/membership/swarm_membership.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace swarm {

void MembershipParams::load(const ConfigNode& node) {
  node.read("lost_after_s", lost_after_s, Bounds<double>{0.05, 60.0});
  node.read("use_liveliness", use_liveliness);
  node.read("use_deadline", use_deadline);
  node.read("body_brake_time_s", body_brake_time_s, Bounds<double>{0.01, 60.0});
  node.read("body_descent_speed_mps", body_descent_speed_mps, Bounds<double>{0.01, 20.0});
  node.read("body_landing_clearance_m", body_landing_clearance_m, Bounds<double>{0.0, 50.0});
  node.read("rejoin_slot_radius_m", rejoin_slot_radius_m, Bounds<double>{0.01, 50.0});
  node.reject_unknown_keys();
}

Eigen::Vector3d predict_lost_body(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                  double elapsed_s, double ground_z_m,
                                  const MembershipParams& params) {
  const double tau = std::max(elapsed_s, 0.0);
  const double drift = params.body_brake_time_s * (1.0 - std::exp(-tau / params.body_brake_time_s));
  Eigen::Vector3d p = position;
  p.x() += velocity.x() * drift;
  p.y() += velocity.y() * drift;
  p.z() = std::max(std::min(position.z(), ground_z_m),
                   position.z() - params.body_descent_speed_mps * tau);
  return p;
}

Eigen::Vector3d landing_spot_clear_of(Eigen::Vector3d slot, std::span<const Eigen::Vector3d> spots,
                                      double clearance_m) {
  // Alternating pushes; they converge (geometrically) when a clear point
  // is near. Bounded; stops once a pass moves nothing.
  constexpr int kMaxPasses = 50;
  constexpr double kTolerance = 1e-9;  // m
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    bool moved = false;
    for (const Eigen::Vector3d& spot : spots) {
      const Eigen::Vector2d d = slot.head<2>() - spot.head<2>();
      const double n = d.norm();
      if (n >= clearance_m - kTolerance) continue;
      const Eigen::Vector2d away = n > 1e-9 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::UnitX();
      slot.head<2>() = spot.head<2>() + clearance_m * away;
      moved = true;
    }
    if (!moved) break;
  }
  return slot;
}

const char* to_string(LossReason r) {
  switch (r) {
    case LossReason::kLockstepView:
      return "not in the simulator's live list";
    case LossReason::kHeartbeatTimeout:
      return "heartbeat timeout";
    case LossReason::kLivelinessLost:
      return "DDS liveliness lost";
    case LossReason::kDeadlineMissed:
      return "heartbeat deadline missed";
  }
  return "unknown";
}

std::vector<Member> mission_members(const MissionPlan& plan) {
  constexpr double kMillimetresPerMetre = 1000.0;  // capability resolution: 1 mm
  std::vector<Member> members;
  for (const MissionSlot& s : plan.slots) {
    members.push_back(
        {s.uav_id, -static_cast<int64_t>(std::llround(s.offset.norm() * kMillimetresPerMetre))});
  }
  return members;
}

std::optional<uint16_t> elect_central(std::span<const ElectionCandidate> candidates) {
  std::optional<ElectionCandidate> best;
  for (const ElectionCandidate& c : candidates) {
    if (!c.live) continue;
    if (!best || c.capability > best->capability ||
        (c.capability == best->capability && c.id < best->id)) {
      best = c;
    }
  }
  if (!best) return std::nullopt;
  return best->id;
}

SwarmMembership::SwarmMembership(uint16_t own_id, MembershipParams params)
    : own_id_(own_id), params_(params) {}

void SwarmMembership::set_mission(std::vector<Member> members, uint16_t central_id) {
  members_.clear();
  for (const Member& m : members) members_[m.id].capability = m.capability;
  central_ = central_id;
  // A restarted agent takes the mission before simworld readmits it: what
  // the views said about itself so far still holds.
  if (members_.count(own_id_)) members_.at(own_id_).live = !self_out_;
}

bool SwarmMembership::is_live(uint16_t id) const {
  if (id == own_id_) return !self_out_;
  auto it = members_.find(id);
  return it != members_.end() && it->second.live;
}

std::vector<uint16_t> SwarmMembership::live_members() const {
  std::vector<uint16_t> out;
  for (const auto& [id, r] : members_) {
    if (is_live(id)) out.push_back(id);
  }
  return out;
}

std::vector<uint16_t> SwarmMembership::lost_members() const {
  std::vector<uint16_t> out;
  for (const auto& [id, r] : members_) {
    if (!is_live(id)) out.push_back(id);
  }
  return out;
}

void SwarmMembership::lose(uint16_t id, LossReason reason, std::vector<MembershipChange>& out) {
  PeerRecord& r = members_.at(id);
  if (!r.live) return;
  r.live = false;
  r.heard_since_loss = false;
  out.push_back({MembershipChange::Kind::kLost, id, 0, reason});
}

void SwarmMembership::reelect(std::vector<MembershipChange>& out) {
  if (is_live(central_)) return;
  std::vector<ElectionCandidate> candidates;
  for (const auto& [id, r] : members_) candidates.push_back({id, is_live(id), r.capability});
  const std::optional<uint16_t> next = elect_central(candidates);
  if (!next || *next == central_) return;
  out.push_back({MembershipChange::Kind::kCentralChanged, *next, central_, {}});
  central_ = *next;
}

std::vector<MembershipChange> SwarmMembership::on_lockstep_view(
    std::span<const uint16_t> live_ids) {
  std::vector<MembershipChange> out;
  const std::set<uint16_t> live(live_ids.begin(), live_ids.end());
  // A late joiner does not take its id's listing for its own until a view
  // has left it out (begin_as_late_joiner).
  if (awaiting_unlisted_ && !live.count(own_id_)) awaiting_unlisted_ = false;
  const bool self_listed = live.count(own_id_) != 0 && !awaiting_unlisted_;
  const auto own = members_.find(own_id_);
  if (!self_listed) {
    // Listed before and not now: simworld dropped this agent. A restarted
    // agent not readmitted yet is out too, but was never dropped here.
    if (seen_self_in_view_ && !self_out_) {
      self_dropped_ = true;
      if (own != members_.end()) {
        own->second.live = false;
        out.push_back({MembershipChange::Kind::kLost, own_id_, 0, LossReason::kLockstepView});
      }
    }
    self_out_ = true;
  } else {
    if (self_out_) {
      // Readmitted by simworld: in the swarm again, catching up.
      self_out_ = false;
      self_dropped_ = false;
      if (own != members_.end()) {
        own->second.live = true;
        own->second.catching_up = true;
      }
      out.push_back({MembershipChange::Kind::kRejoined, own_id_, 0, {}});
    }
    seen_self_in_view_ = true;
  }
  for (auto& [id, r] : members_) {
    if (id == own_id_) continue;
    if (!live.count(id)) {
      lose(id, LossReason::kLockstepView, out);
    } else if (!r.live) {
      // simworld lists a failed member only after readmitting it.
      r.live = true;
      r.catching_up = true;
      out.push_back({MembershipChange::Kind::kRejoined, id, 0, {}});
    }
  }
  if (!members_.empty()) reelect(out);
  return out;
}

void SwarmMembership::begin_as_late_joiner() {
  self_out_ = true;
  awaiting_unlisted_ = true;
  seen_self_in_view_ = false;
  if (members_.count(own_id_)) members_.at(own_id_).live = false;
}

std::optional<MembershipChange> SwarmMembership::on_slot_distance(uint16_t id, double distance_m) {
  auto it = members_.find(id);
  if (it == members_.end() || !is_live(id) || !it->second.catching_up) return std::nullopt;
  if (!(distance_m <= params_.rejoin_slot_radius_m)) return std::nullopt;  // NaN stays out
  it->second.catching_up = false;
  return MembershipChange{MembershipChange::Kind::kInFormation, id, 0, {}};
}

bool SwarmMembership::catching_up(uint16_t id) const {
  auto it = members_.find(id);
  return it != members_.end() && it->second.catching_up;
}

std::vector<uint16_t> SwarmMembership::catching_up_members() const {
  std::vector<uint16_t> out;
  for (const auto& [id, r] : members_) {
    if (r.catching_up && is_live(id)) out.push_back(id);
  }
  return out;
}

void SwarmMembership::on_heartbeat(uint16_t id, double wall_now) {
  auto it = members_.find(id);
  if (it == members_.end() || id == own_id_) return;
  it->second.last_heartbeat_wall = wall_now;
  it->second.deadline_missed = false;
  if (!it->second.live) it->second.heard_since_loss = true;
}

void SwarmMembership::on_liveliness(uint16_t id, bool alive, double) {
  auto it = members_.find(id);
  if (it == members_.end() || id == own_id_) return;
  it->second.liveliness_lost = !alive;
}

void SwarmMembership::on_deadline_missed(uint16_t id, double) {
  auto it = members_.find(id);
  if (it == members_.end() || id == own_id_) return;
  it->second.deadline_missed = true;
}

std::vector<MembershipChange> SwarmMembership::update_real_time(double wall_now) {
  std::vector<MembershipChange> out;
  for (auto& [id, r] : members_) {
    if (id == own_id_) continue;
    if (r.live) {
      if (params_.use_liveliness && r.liveliness_lost) {
        lose(id, LossReason::kLivelinessLost, out);
      } else if (params_.use_deadline && r.deadline_missed) {
        lose(id, LossReason::kDeadlineMissed, out);
      } else if (r.last_heartbeat_wall >= 0.0 &&
                 wall_now - r.last_heartbeat_wall > params_.lost_after_s) {
        lose(id, LossReason::kHeartbeatTimeout, out);
      }
    } else if (r.heard_since_loss && !r.liveliness_lost &&
               wall_now - r.last_heartbeat_wall <= params_.lost_after_s) {
      r.live = true;
      r.heard_since_loss = false;
      r.catching_up = true;
      out.push_back({MembershipChange::Kind::kRejoined, id, 0, {}});
    }
  }
  reelect(out);
  return out;
}

}  // namespace swarm
