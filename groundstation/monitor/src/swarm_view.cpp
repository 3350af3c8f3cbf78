#include "swarm/monitor/swarm_view.hpp"

#include <algorithm>
#include <set>

#include "swarm/monitor/formation_error.hpp"

namespace swarm::monitor {
namespace {

// The FSM state in which agents fly the mission and replan (idl/swarm.idl).
constexpr const char* kExecutingState = "EXECUTING";

// States in which an agent runs its control loop and so publishes odometry
// every tick; before EXECUTE (lockstep waits for it) and after landing it
// only publishes now and then (about 1 Hz in MISSION_RECEIVED).
bool flying(const std::string& state) {
  return state == "TAKEOFF" || state == kExecutingState || state == "RETURN_HOME" ||
         state == "LANDING";
}

}  // namespace

const char* to_string(UavStatus s) {
  switch (s) {
    case UavStatus::kLive:
      return "live";
    case UavStatus::kLost:
      return "lost";
    case UavStatus::kUnseen:
      return "unseen";
  }
  return "unknown";
}

SwarmView::SwarmView(const MonitorParams& params, uint32_t domain_id, double start_s)
    : params_(params),
      domain_id_(domain_id),
      start_s_(start_s),
      progress_(params.arrival_radius_m) {}

SwarmView::Uav& SwarmView::uav(uint16_t id) {
  auto it = uavs_.find(id);
  if (it == uavs_.end()) it = uavs_.emplace(id, Uav(params_.rate_window_s, start_s_)).first;
  return it->second;
}

void SwarmView::on_heartbeat(const HeartbeatInput& hb, double now_s) {
  Uav& u = uav(hb.uav_id);
  if (!u.heartbeat) u.first_heartbeat_s = now_s;
  if (!u.heartbeat || u.heartbeat->state != hb.state) u.state_since_s = now_s;
  // A new writer is a restarted agent: its liveliness and simworld's
  // failure verdict on the old process no longer apply.
  if (u.heartbeat && u.heartbeat->writer_handle != hb.writer_handle) {
    writer_alive_.erase(u.heartbeat->writer_handle);
    u.failed_by_sim = false;
  }
  u.heartbeat = hb;
  u.heartbeat_rate.record(now_s);
  instance_uav_[hb.instance_handle] = hb.uav_id;
}

void SwarmView::on_odometry(const Odometry& odom, double now_s) {
  Uav& u = uav(odom.uav_id);
  u.odometry = odom;
  u.odometry_rate.record(now_s);
  // The UAV acting as central leads the route: its heartbeat says so; before
  // any heartbeat says so, the mission's central.
  bool central = u.heartbeat && u.heartbeat->is_central;
  if (!central && mission_ && odom.uav_id == mission_->central_uav_id) {
    central = std::none_of(uavs_.begin(), uavs_.end(), [](const auto& kv) {
      return kv.second.heartbeat && kv.second.heartbeat->is_central;
    });
  }
  if (central) progress_.on_central_odometry(odom.stamp, odom.position);
}

void SwarmView::on_trajectory(const TrajectoryInput& traj, double now_s) {
  Uav& u = uav(traj.uav_id);
  u.trajectory = traj;
  u.trajectory_rate.record(now_s);
}

void SwarmView::on_map_update(const MapUpdateInput& update, double now_s) {
  uav(update.uav_id).map_update_rate.record(now_s, static_cast<double>(update.bytes));
}

void SwarmView::on_mission(const MissionPlan& mission) {
  if (mission_ && mission_->mission_id == mission.mission_id) return;  // a repeat
  mission_ = mission;
  progress_ = MissionProgress(params_.arrival_radius_m);
  progress_.on_mission(mission);
  if (last_command_ && last_command_->mission_id == mission.mission_id &&
      last_command_->kind == "EXECUTE") {
    progress_.on_execute(last_command_->effective_time);
  }
}

void SwarmView::on_command(const CommandInput& command) {
  if (last_command_ && last_command_->mission_id == command.mission_id &&
      last_command_->seq >= command.seq) {
    return;  // a repeat (transient-local) or an older command
  }
  last_command_ = command;
  if (command.kind == "EXECUTE" && mission_ && mission_->mission_id == command.mission_id &&
      !progress_.executing()) {
    progress_.on_execute(command.effective_time);
  }
}

void SwarmView::on_clock(const ClockInput& clock) {
  if (!clock_ || clock.tick >= clock_->tick) clock_ = clock;
}

void SwarmView::on_sim_event(const SimEvent& event) {
  if (event.uav_id == 0) return;
  if (event.kind == SimEventKind::kFailed) uav(event.uav_id).failed_by_sim = true;
  if (event.kind == SimEventKind::kSpawned) uav(event.uav_id).failed_by_sim = false;
}

void SwarmView::on_liveliness(const LivelinessInput& change) {
  writer_alive_[change.writer_handle] = change.alive;
}

void SwarmView::on_deadline_missed(const DeadlineMissInput& miss, double now_s) {
  auto it = instance_uav_.find(miss.instance_handle);
  if (it == instance_uav_.end()) return;  // an instance never seen with data
  Uav& u = uav(it->second);
  ++u.deadline_missed;
  u.last_deadline_miss_s = now_s;
}

void SwarmView::on_participant(const ParticipantInput& participant) {
  participants_[participant.guid] = participant;
}
void SwarmView::on_participant_gone(const std::string& guid) { participants_.erase(guid); }
void SwarmView::on_endpoint(const EndpointInput& endpoint) { endpoints_[endpoint.guid] = endpoint; }
void SwarmView::on_endpoint_gone(const std::string& guid) { endpoints_.erase(guid); }

bool SwarmView::complete() const {
  if (!mission_) return false;
  for (const MissionSlot& s : mission_->slots) {
    auto it = uavs_.find(s.uav_id);
    if (it == uavs_.end() || !it->second.heartbeat || !it->second.odometry) return false;
  }
  return true;
}

UavSnapshot SwarmView::uav_snapshot(uint16_t id, const Uav& u, double now_s) const {
  UavSnapshot s;
  s.id = id;
  if (mission_) {
    s.in_mission = std::any_of(mission_->slots.begin(), mission_->slots.end(),
                               [&](const MissionSlot& slot) { return slot.uav_id == id; });
  }
  s.heartbeat_rate_hz = u.heartbeat_rate.rate_hz(now_s);
  s.odometry_rate_hz = u.odometry_rate.rate_hz(now_s);
  s.trajectory_rate_hz = u.trajectory_rate.rate_hz(now_s);
  s.map_update_rate_hz = u.map_update_rate.rate_hz(now_s);
  s.map_update_bytes_per_s = u.map_update_rate.amount_per_s(now_s);
  s.map_updates = u.map_update_rate.total();
  s.heartbeat_age_s = u.heartbeat_rate.age_s(now_s);
  s.odometry_age_s = u.odometry_rate.age_s(now_s);
  s.trajectory_age_s = u.trajectory_rate.age_s(now_s);
  s.deadline_missed = u.deadline_missed;
  s.failed_by_sim = u.failed_by_sim;
  if (u.heartbeat) {
    const HeartbeatInput& hb = *u.heartbeat;
    s.state = hb.state;
    s.is_central = hb.is_central;
    s.mission_id = hb.mission_id;
    s.heartbeat_seq = hb.seq;
    s.last_tick = hb.last_tick;
    s.flight_time_left_s = hb.flight_time_left_s;
    auto alive = writer_alive_.find(hb.writer_handle);
    if (alive != writer_alive_.end()) s.liveliness_alive = alive->second;
  }
  if (u.odometry) {
    s.position = u.odometry->position;
    s.speed_mps = u.odometry->velocity.norm();
    s.odometry_stamp = u.odometry->stamp;
  }
  if (u.trajectory) s.trajectory_seq = u.trajectory->seq;

  if (u.heartbeat && *s.heartbeat_age_s > params_.heartbeat_lost_s) {
    s.lost_reasons.push_back("heartbeat_timeout");
  }
  if (s.liveliness_alive && !*s.liveliness_alive) s.lost_reasons.push_back("liveliness_lost");
  if (u.failed_by_sim) s.lost_reasons.push_back("sim_failed");
  if (!u.heartbeat && now_s - start_s_ > params_.heartbeat_lost_s + kDiscoveryGraceS) {
    s.lost_reasons.push_back("never_seen");
  }
  if (!s.lost_reasons.empty()) {
    s.status = UavStatus::kLost;
  } else {
    s.status = u.heartbeat ? UavStatus::kLive : UavStatus::kUnseen;
  }
  return s;
}

std::optional<uint16_t> SwarmView::live_central(const std::vector<UavSnapshot>& uavs) const {
  for (const UavSnapshot& u : uavs) {
    if (u.status == UavStatus::kLive && u.is_central) return u.id;
  }
  return std::nullopt;
}

DdsSnapshot SwarmView::dds_snapshot() const {
  DdsSnapshot d;
  d.domain_id = domain_id_;
  std::map<std::string, ParticipantSnapshot> by_guid;
  for (const auto& [guid, p] : participants_) by_guid[guid].info = p;
  std::vector<EndpointInput> endpoints;
  for (const auto& [guid, e] : endpoints_) {
    endpoints.push_back(e);
    auto it = by_guid.find(e.participant_guid);
    if (it == by_guid.end()) continue;  // its participant not (yet) discovered
    std::vector<std::string>& list = e.is_writer ? it->second.writes : it->second.reads;
    if (std::find(list.begin(), list.end(), e.topic) == list.end()) list.push_back(e.topic);
  }
  for (auto& [guid, p] : by_guid) {
    std::sort(p.writes.begin(), p.writes.end());
    std::sort(p.reads.begin(), p.reads.end());
    d.participants.push_back(std::move(p));
  }
  d.endpoints = static_cast<int>(endpoints_.size());
  d.own_readers = own_readers_;
  d.qos_mismatches = find_qos_mismatches(endpoints);
  for (const OwnReaderStatus& r : own_readers_) d.rejected_samples += r.rejected_samples;
  return d;
}

Snapshot SwarmView::snapshot(double now_s) const {
  Snapshot snap;
  snap.monitor_time_s = now_s - start_s_;
  // Every UAV heard of, plus the mission's UAVs not heard of yet.
  std::set<uint16_t> ids;
  for (const auto& [id, u] : uavs_) ids.insert(id);
  if (mission_) {
    for (const MissionSlot& s : mission_->slots) ids.insert(s.uav_id);
  }
  const Uav empty(params_.rate_window_s, start_s_);
  for (uint16_t id : ids) {
    auto it = uavs_.find(id);
    snap.uavs.push_back(uav_snapshot(id, it == uavs_.end() ? empty : it->second, now_s));
  }

  SwarmSnapshot& sw = snap.swarm;
  sw.central_id = live_central(snap.uavs);
  for (const UavSnapshot& u : snap.uavs) {
    sw.lost += u.status == UavStatus::kLost ? 1 : 0;
    sw.live += u.status == UavStatus::kLive ? 1 : 0;
  }
  if (mission_) {
    sw.mission_id = mission_->mission_id;
    sw.mission_central_id = mission_->central_uav_id;
    sw.formation_shape = formation_shape_name(mission_->shape);
    sw.formation_scale_m = mission_->scale;
    std::map<uint16_t, Eigen::Vector3d> positions;
    for (const UavSnapshot& u : snap.uavs) {
      if (u.status == UavStatus::kLive && u.position && u.odometry_age_s &&
          *u.odometry_age_s <= params_.heartbeat_lost_s) {
        positions[u.id] = *u.position;
      }
    }
    const FormationError fe = formation_error(mission_->slots, positions,
                                              sw.central_id.value_or(mission_->central_uav_id));
    sw.formation_laplacian = fe.laplacian;
    sw.formation_members = fe.members;
    for (UavSnapshot& u : snap.uavs) {
      if (auto d = fe.deviation_m.find(u.id); d != fe.deviation_m.end()) {
        u.formation_deviation_m = d->second;
      }
      if (auto d = fe.desired_distance_m.find(u.id); d != fe.desired_distance_m.end()) {
        u.desired_distance_m = d->second;
      }
    }
    sw.progress = progress_.fraction();
    sw.pois_total = static_cast<int>(progress_.pois().size());
    sw.pois_passed = progress_.passed_count();
    sw.pois_in_window = progress_.in_window_count();
    sw.next_poi = progress_.next_poi();
    sw.progress_joined_late = progress_.joined_late();
  }
  if (last_command_) {
    sw.last_command = last_command_->kind;
    sw.last_command_seq = last_command_->seq;
  }
  sw.execute_time = progress_.execute_time();
  if (clock_) {
    sw.sim_time = clock_->sim_time;
    sw.tick = clock_->tick;
    sw.lockstep = clock_->lockstep;
    if (sw.execute_time) sw.mission_time = clock_->sim_time - *sw.execute_time;
  }
  snap.dds = dds_snapshot();
  add_alerts(snap, now_s);
  return snap;
}

void SwarmView::add_alerts(Snapshot& snap, double now_s) const {
  auto add = [&](std::string kind, std::optional<uint16_t> id, std::string topic,
                 std::string detail, std::optional<double> value = std::nullopt,
                 std::optional<double> threshold = std::nullopt) {
    snap.alerts.push_back(
        {std::move(kind), id, std::move(topic), std::move(detail), value, threshold});
  };
  for (const UavSnapshot& u : snap.uavs) {
    if (u.status == UavStatus::kLost) {
      std::string reasons;
      for (const std::string& r : u.lost_reasons) reasons += (reasons.empty() ? "" : ",") + r;
      add("uav_lost", u.id, "swarm/heartbeat", reasons, u.heartbeat_age_s,
          params_.heartbeat_lost_s);
      continue;
    }
    if (u.status != UavStatus::kLive) continue;
    const Uav& state = uavs_.at(u.id);
    // A missed deadline is news for one rate window, then only a count.
    if (state.last_deadline_miss_s &&
        now_s - *state.last_deadline_miss_s <= params_.rate_window_s) {
      add("deadline_missed", u.id, "swarm/heartbeat",
          "requested deadline missed (total count in value)", u.deadline_missed);
    }
    // Rates are judged only over a window the UAV was observed for entirely.
    if (now_s - state.first_heartbeat_s < params_.rate_window_s) continue;
    auto check = [&](const char* topic, double rate, double min_rate) {
      if (min_rate > 0.0 && rate < min_rate) {
        add("rate_low", u.id, topic, "rate below threshold", rate, min_rate);
      }
    };
    check("swarm/heartbeat", u.heartbeat_rate_hz, params_.min_heartbeat_rate_hz);
    // Stream rates are judged in a state held for a whole window.
    const bool settled = now_s - state.state_since_s >= params_.rate_window_s;
    if (flying(u.state) && settled) {
      check("swarm/odometry", u.odometry_rate_hz, params_.min_odometry_rate_hz);
    }
    if (u.state == kExecutingState && settled) {
      check("swarm/trajectory", u.trajectory_rate_hz, params_.min_trajectory_rate_hz);
    }
  }
  int centrals = 0;
  for (const UavSnapshot& u : snap.uavs) {
    centrals += u.status == UavStatus::kLive && u.is_central ? 1 : 0;
  }
  if (centrals > 1) {
    add("several_central", std::nullopt, "swarm/heartbeat",
        std::to_string(centrals) + " live UAVs claim central");
  }
  if (centrals == 0 && snap.swarm.live > 0 && snap.swarm.execute_time) {
    add("no_central", std::nullopt, "swarm/heartbeat",
        "no live UAV claims central during the mission");
  }
  for (const OwnReaderStatus& r : snap.dds.own_readers) {
    if (r.requested_incompatible_qos > 0) {
      add("qos_incompatible", std::nullopt, r.topic,
          "a writer offers QoS incompatible with the monitor's reader (last policy " +
              r.last_incompatible_policy + ")",
          r.requested_incompatible_qos);
    }
    if (r.rejected_samples > 0) {
      add("samples_rejected", std::nullopt, r.topic, r.last_reject_reason,
          static_cast<double>(r.rejected_samples));
    }
  }
  for (const QosMismatch& m : snap.dds.qos_mismatches) {
    std::string policies;
    for (const std::string& p : m.policies) policies += (policies.empty() ? "" : ",") + p;
    add("qos_mismatch", std::nullopt, m.topic,
        "writer " + m.writer_guid + " / reader " + m.reader_guid + ": " + policies);
  }
}

}  // namespace swarm::monitor
