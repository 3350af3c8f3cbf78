#include "dispatch_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "swarm/dds/convert/clock.hpp"
#include "swarm/dds/convert/command.hpp"
#include "swarm/dds/convert/heartbeat.hpp"
#include "swarm/dds/convert/mission.hpp"
#include "swarm/dds/convert/odometry.hpp"
#include "swarm/dds/convert/sim_event.hpp"
#include "swarm/groundstation/fleet_database.hpp"

namespace swarm::groundstation {
namespace {

constexpr std::chrono::milliseconds kMaxWaitSlice{100};

// The shape's index in idl/gs.idl FormationShape (MissionPlan::shape).
int shape_index(formation::FormationShape s) {
  switch (s) {
    case formation::FormationShape::kPolygon:
      return swarm_msgs_SHAPE_POLYGON;
    case formation::FormationShape::kLine:
      return swarm_msgs_SHAPE_LINE;
    case formation::FormationShape::kWedge:
      return swarm_msgs_SHAPE_WEDGE;
    case formation::FormationShape::kTetrahedron:
      return swarm_msgs_SHAPE_TETRAHEDRON;
    case formation::FormationShape::kPrism:
      return swarm_msgs_SHAPE_PRISM;
    case formation::FormationShape::kCustom:
      return swarm_msgs_SHAPE_CUSTOM;
  }
  return swarm_msgs_SHAPE_CUSTOM;
}

// The gs/mission content: home, the route, home again, with the planned
// arrivals of the timed route (make_route); the formation's slots (slot 0,
// the geometric centre, is the central UAV's; the others take the remaining
// slots in id order).
MissionPlan mission_plan(const MissionConfig& mission, const Scenario& scenario,
                         const std::vector<uint16_t>& ids, const TimedRoute& route) {
  MissionPlan plan = route_plan(mission, scenario.home(), route);
  const uint16_t central =
      mission.selection ? mission.selection->swarm.central_uav_id : scenario.swarm().central_id;
  for (uint16_t id : scenario.swarm().ids()) {
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) plan.standby_ids.push_back(id);
  }
  const std::map<uint16_t, Eigen::Vector3d> slots = formation::assign_formation_slots(
      ids, central, formation::formation_offsets(mission.formation));
  plan.slots.push_back({central, slots.at(central)});
  for (const auto& [id, offset] : slots) {
    if (id != central) plan.slots.push_back({id, offset});
  }
  plan.mission_id = mission.mission_id;
  plan.start_time = 0.0;
  plan.shape = shape_index(mission.formation.shape);
  plan.scale = mission.formation.edge_length_m;
  plan.central_uav_id = central;
  plan.flight_time_budget = mission.flight_time_budget_s;
  return plan;
}

}  // namespace

std::vector<uint16_t> mission_members(const MissionConfig& mission, const Scenario& scenario) {
  if (!mission.selection) return scenario.swarm().ids();
  std::vector<uint16_t> ids = mission.selection->swarm.member_ids;
  std::sort(ids.begin(), ids.end());
  return ids;
}

const char* to_string(MissionOutcome o) {
  switch (o) {
    case MissionOutcome::kCompleted:
      return "completed";
    case MissionOutcome::kIncomplete:
      return "incomplete";
    case MissionOutcome::kInterrupted:
      return "interrupted";
    case MissionOutcome::kNotStarted:
      return "not started";
    case MissionOutcome::kRejected:
      return "rejected";
  }
  return "unknown";
}

DispatchNode::DispatchNode(const Scenario& scenario, MissionConfig mission, DispatchParams params,
                           uint32_t domain_id, ShutdownSignal& shutdown)
    : DispatchNode(scenario, mission, params, domain_id, shutdown,
                   make_route(mission, scenario.home(), params.arrival_radius_m),
                   /*wake_on_signal=*/true) {}

DispatchNode::DispatchNode(const Scenario& scenario, MissionConfig mission, DispatchParams params,
                           uint32_t domain_id, ShutdownSignal& shutdown, TimedRoute route,
                           bool wake_on_signal)
    : scenario_(scenario),
      mission_(std::move(mission)),
      params_(params),
      shutdown_(shutdown),
      ids_(mission_members(mission_, scenario)),
      participant_(domain_id),
      cyclone_log_(participant_.rejects()),
      mission_topic_(participant_),
      command_topic_(participant_),
      heartbeat_topic_(participant_),
      clock_topic_(participant_),
      events_topic_(participant_),
      odometry_topic_(participant_),
      mission_writer_(participant_, mission_topic_),
      command_writer_(participant_, command_topic_),
      heartbeat_reader_(participant_, heartbeat_topic_, dds::swarm_limits(scenario.swarm().count)),
      clock_reader_(participant_, clock_topic_, dds::swarm_limits(scenario.swarm().count)),
      events_reader_(participant_, events_topic_, dds::swarm_limits(scenario.swarm().count)),
      odometry_reader_(participant_, odometry_topic_, dds::swarm_limits(scenario.swarm().count)),
      command_reader_(participant_, command_topic_, dds::swarm_limits(scenario.swarm().count)),
      wake_(participant_),
      waitset_(participant_),
      route_(std::move(route)),
      plan_(mission_plan(mission_, scenario_, ids_, route_)),
      sample_(dds::to_msg(plan_, sample_storage_)),
      tracker_(plan_, MissionTrackerParams{params_.arrival_radius_m, params_.membership}),
      wall_origin_(std::chrono::steady_clock::now()),
      command_seq_(mission_.mission_id) {
  participant_.rejects().set_process("groundstation");
  for (uint16_t id : ids_) agents_[id] = AgentStatus{};
  for (uint16_t id : plan_.standby_ids) standby_[id] = AgentStatus{};
  waitset_.attach(heartbeat_reader_);
  waitset_.attach(clock_reader_);
  waitset_.attach(events_reader_);
  waitset_.attach(odometry_reader_);
  waitset_.attach(command_reader_);
  waitset_.attach(wake_);
  if (wake_on_signal) shutdown_.on_signal([this] { wake_.trigger(); });
}

void DispatchNode::request_stop() {
  stop_requested_ = true;
  wake_.trigger();
}

double DispatchNode::wall_now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_origin_).count();
}

void DispatchNode::take_inputs() {
  const double wall = wall_now();
  heartbeat_reader_.take([&](const swarm_msgs_Heartbeat& msg, const dds_sample_info_t&) {
    const Heartbeat hb = dds::from_msg(msg);
    if (auto it = standby_.find(hb.uav_id); it != standby_.end()) {
      if (it->second.state != hb.state) {
        spdlog::info("groundstation: agent {} (not selected) is {}", hb.uav_id,
                     to_string(hb.state));
      }
      it->second.state = hb.state;
      it->second.mission_id = hb.mission_id;
      return;
    }
    if (!agents_.count(hb.uav_id)) return;  // not an agent of this scenario
    AgentStatus& a = agents_[hb.uav_id];
    note_airborne(a, hb);
    if (hb.state == MissionState::kRejected && hb.mission_id == mission_.mission_id &&
        a.state != MissionState::kRejected) {
      spdlog::error("groundstation: agent {} rejected mission {}: {}", hb.uav_id, hb.mission_id,
                    hb.detail);
      rejections_.push_back("agent " + std::to_string(hb.uav_id) + ": " + hb.detail);
    }
    if (a.state != hb.state) {
      spdlog::info("groundstation: agent {} is {}", hb.uav_id, to_string(hb.state));
    }
    a.state = hb.state;
    a.mission_id = hb.mission_id;
    a.last = hb;
    if (hb.is_central && !a.is_central && execute_sim_time_ >= 0) {
      spdlog::warn("groundstation: t={:.2f} s agent {} reports the central role", sim_time_,
                   hb.uav_id);
    }
    a.is_central = hb.is_central;
    tracker_.on_heartbeat(hb.uav_id, wall);
  });
  clock_reader_.take([&](const swarm_msgs_Clock& msg, const dds_sample_info_t&) {
    const ClockTick c = dds::from_msg(msg);
    sim_time_ = std::max(sim_time_, c.sim_time);
    have_clock_ = true;
    std::vector<uint16_t> live;
    for (const auto& [id, seq] : c.live) live.push_back(id);
    log_membership(tracker_.on_clock(c.tick, c.lockstep, live));
  });
  events_reader_.take([&](const swarm_msgs_SimEvent& msg, const dds_sample_info_t&) {
    const SimEvent e = dds::from_msg(msg);
    std::ostringstream line;
    line << "t=" << e.time << " s " << event_name(e.kind) << " uav=" << e.uav_id
         << " other=" << e.other_uav_id << " obstacle=" << e.obstacle_index << " " << e.detail;
    event_lines_.push_back(line.str());
    switch (e.kind) {
      case SimEventKind::kSimEnd:
        sim_ended_ = true;
        break;
      case SimEventKind::kFailed:
        spdlog::warn("groundstation: simworld declared agent {} failed: {}", e.uav_id, e.detail);
        break;
      case SimEventKind::kCollisionObstacle:
      case SimEventKind::kCollisionUav:
      case SimEventKind::kCollisionGround:
        ++collisions_;
        spdlog::warn("groundstation: collision reported: {}", line.str());
        break;
      default:
        break;
    }
  });
  odometry_reader_.take([&](const swarm_msgs_Odometry& msg, const dds_sample_info_t&) {
    const Odometry o = dds::from_msg(msg);
    for (const std::size_t i : tracker_.on_odometry(o.uav_id, o.stamp, o.position)) {
      const RouteWaypoint& w = route_.waypoints[i];
      const TrackedPoi& p = tracker_.pois()[i];
      if (!tracker_.mission_time_known()) {
        spdlog::info(
            "groundstation: POI {} {} reached at t={:.1f} s (simulated; mission time unknown "
            "after the restart)",
            w.poi_id, w.name, p.arrival_sim_s);
        continue;
      }
      spdlog::info(
          "groundstation: POI {} {} reached at t={:.1f} s (mission time; window {:.0f}..{:.0f} "
          "s){}",
          w.poi_id, w.name, p.arrival_s, w.window_open_s, w.window_close_s,
          p.in_window() ? "" : " OUTSIDE ITS WINDOW");
    }
  });
  command_reader_.take([&](const swarm_msgs_Command& msg, const dds_sample_info_t& info) {
    const std::optional<CommandSample> c = dds::from_msg(msg);
    if (!c || c->mission_id != mission_.mission_id) return;
    command_seq_.observe(c->mission_id, c->seq);
    // Only an ABORT written after this node published the mission: a
    // restarted node also gets the transient-local commands of the flight
    // it will follow.
    if (c->command == MissionCommand::kAbort && !following() && abort_before_execute_seq_ == 0 &&
        info.source_timestamp >= published_at_) {
      abort_before_execute_seq_ = c->seq;
      spdlog::warn("groundstation: mission {} aborted before take-off (ABORT seq {} on gs/command)",
                   mission_.mission_id, c->seq);
    }
  });
  log_membership(tracker_.update(wall));
}

void DispatchNode::note_airborne(AgentStatus& a, const Heartbeat& hb) const {
  const bool flying = hb.state == MissionState::kTakeoff || hb.state == MissionState::kExecuting ||
                      hb.state == MissionState::kReturnHome || hb.state == MissionState::kLanding ||
                      hb.state == MissionState::kFailsafe || hb.state == MissionState::kAborted;
  if (flying && a.takeoff_stamp < 0) a.takeoff_stamp = hb.stamp;
  if (a.takeoff_stamp >= 0) a.last_stamp = std::max(a.last_stamp, hb.stamp);
}

void DispatchNode::record_sorties(MissionOutcome outcome) const {
  if (!mission_.fleet || !mission_.fleet->is_database()) return;
  std::vector<Sortie> sorties;
  for (const auto& [id, a] : agents_) {
    Sortie o;
    o.uav_id = id;
    o.mission_id = mission_.mission_id;
    o.flown_s = a.takeoff_stamp >= 0 ? std::max(0.0, a.last_stamp - a.takeoff_stamp) : 0.0;
    o.outcome = tracker_.is_lost(id)                     ? std::string("lost")
                : a.state == MissionState::kLanded       ? std::string("landed")
                : outcome == MissionOutcome::kNotStarted ? std::string("not started")
                                                         : std::string(to_string(a.state));
    sorties.push_back(o);
  }
  try {
    FleetDatabase(mission_.fleet->source).record_sorties(sorties);
    spdlog::info("groundstation: {} sorties recorded in {}", sorties.size(),
                 mission_.fleet->source);
  } catch (const std::exception& e) {
    spdlog::error("groundstation: recording the sorties failed: {}", e.what());
  }
}

void DispatchNode::log_membership(const std::vector<MembershipChange>& changes) const {
  for (const MembershipChange& c : changes) {
    switch (c.kind) {
      case MembershipChange::Kind::kLost:
        spdlog::warn("groundstation: t={:.2f} s agent {} lost ({})", sim_time_, c.id,
                     to_string(c.reason));
        break;
      case MembershipChange::Kind::kRejoined:
        spdlog::warn("groundstation: t={:.2f} s agent {} rejoined the mission (readmitted)",
                     sim_time_, c.id);
        break;
      case MembershipChange::Kind::kCentralChanged:
        spdlog::warn("groundstation: t={:.2f} s central UAV is now {} (was {})", sim_time_, c.id,
                     c.previous);
        break;
      case MembershipChange::Kind::kInFormation:
        break;
    }
  }
}

bool DispatchNode::mission_in_progress() const {
  for (const auto& [id, a] : agents_) {
    if (tracker_.is_lost(id) || a.mission_id != mission_.mission_id) continue;
    switch (a.state) {
      case MissionState::kTakeoff:
      case MissionState::kExecuting:
      case MissionState::kReturnHome:
      case MissionState::kLanding:
      case MissionState::kFailsafe:
      case MissionState::kAborted:
        return true;
      case MissionState::kLanded:
        // Landed after taking this mission's EXECUTE: the mission was flown
        // while no ground station ran. Publishing it again would ask the
        // landed swarm for a second flight the simulation does not give.
        if (a.last.execute_seq > 0) return true;
        break;
      default:
        break;
    }
  }
  return false;
}

bool DispatchNode::holds_mission(const AgentStatus& a) const {
  return a.mission_id == mission_.mission_id && a.state == MissionState::kMissionReceived;
}

bool DispatchNode::all_have_mission() const {
  return std::all_of(agents_.begin(), agents_.end(), [&](const auto& entry) {
    return tracker_.is_lost(entry.first) || holds_mission(entry.second);
  });
}

bool DispatchNode::any_has_mission() const {
  return std::any_of(agents_.begin(), agents_.end(), [&](const auto& entry) {
    return !tracker_.is_lost(entry.first) && holds_mission(entry.second);
  });
}

bool DispatchNode::all_done() const {
  bool any_alive = false;
  for (const auto& [id, a] : agents_) {
    if (tracker_.is_lost(id)) continue;
    any_alive = true;
    if (a.state != MissionState::kLanded) return false;
  }
  return any_alive;
}

void DispatchNode::send_command(MissionCommand command) {
  CommandSample c;
  c.mission_id = mission_.mission_id;
  c.command = command;
  // Before the clock runs (lockstep waits for EXECUTE) time 0 is next.
  c.issue_time = have_clock_ ? sim_time_ : 0.0;
  c.effective_time = c.issue_time + params_.execute_margin_s;
  const std::optional<uint32_t> seq = command_seq_.next();
  if (!seq) {
    spdlog::error("groundstation: no gs/command seq left for mission {} (one carried {})",
                  mission_.mission_id, command_seq_.newest());
    return;
  }
  c.seq = *seq;
  if (const dds_return_t rc = command_writer_.write(dds::to_msg(c)); rc < 0) {
    spdlog::error("groundstation: writing gs/command failed: {}", dds::retcode_text(rc));
  }
  if (command == MissionCommand::kExecute) {
    execute_sim_time_ = c.effective_time;
    tracker_.on_execute(execute_sim_time_);
  }
}

void DispatchNode::resume_flying_mission() {
  std::vector<Heartbeat> heartbeats;
  for (const auto& [id, a] : agents_) heartbeats.push_back(a.last);
  const std::optional<CommandSample> execute =
      execute_to_republish(mission_.mission_id, heartbeats);
  tracker_.on_restart(wall_now(),
                      execute ? std::optional<double>(execute->effective_time) : std::nullopt);
  if (!execute) {
    spdlog::warn(
        "groundstation: mission {} is already flying (t={:.2f} s): restarted during the "
        "mission, following it; no member reported its EXECUTE, so a member that joins later "
        "cannot take off",
        mission_.mission_id, sim_time_);
    return;
  }
  // The same command (effective time, seq) the members took: they drop the
  // copy by its seq; an agent that joins later takes it from the
  // transient-local topic. Own commands continue above its seq.
  CommandSample c = *execute;
  c.issue_time = have_clock_ ? sim_time_ : c.effective_time;
  command_seq_.observe(c.mission_id, c.seq);
  execute_sim_time_ = c.effective_time;
  if (const dds_return_t rc = command_writer_.write(dds::to_msg(c)); rc < 0) {
    spdlog::error("groundstation: writing gs/command failed: {}", dds::retcode_text(rc));
  }
  spdlog::warn(
      "groundstation: mission {} is already flying (t={:.2f} s): restarted during the "
      "mission, following it; the members' EXECUTE (seq {}, effective at t={:.2f} s) "
      "republished for agents that join later",
      mission_.mission_id, sim_time_, c.seq, c.effective_time);
}

double DispatchNode::prize_collected() const {
  double prize = 0.0;
  for (std::size_t i = 0; i < route_.waypoints.size(); ++i) {
    prize += tracker_.pois()[i].in_window() ? route_.waypoints[i].prize : 0.0;
  }
  return prize;
}

void DispatchNode::print_progress() {
  std::ostringstream s;
  for (const auto& [id, a] : agents_) {
    s << " " << id << (a.is_central ? "*" : "") << ":"
      << (tracker_.is_lost(id) ? "LOST" : to_string(a.state));
  }
  const double mission_time = execute_sim_time_ >= 0 ? sim_time_ - execute_sim_time_ : 0.0;
  spdlog::info(
      "groundstation: t={:.1f} s, POIs {}/{}, prize {}, ETA home {:.0f} s, collisions {}, agents{}",
      sim_time_, tracker_.reached_count(), route_.waypoints.size(), prize_collected(),
      std::max(0.0, plan_.waypoints.back().planned_arrival - mission_time), collisions_, s.str());
}

MissionOutcome DispatchNode::run(const std::string& report_path) {
  spdlog::info("groundstation: publishing mission {} ({} waypoints incl. home) to {} agents",
               mission_.mission_id, plan_.waypoints.size(), ids_.size());
  published_at_ = dds_time();
  if (const dds_return_t rc = mission_writer_.write(sample_); rc < 0) {
    throw dds::DdsError("publish gs/mission", rc);
  }
  const double ready_deadline = wall_now() + params_.ready_timeout_s;
  MissionOutcome outcome = MissionOutcome::kNotStarted;
  double next_progress = wall_now() + params_.progress_period_s;
  while (!stopping() && !sim_ended_) {
    waitset_.wait(kMaxWaitSlice);
    take_inputs();
    if (!following() && mission_in_progress()) resume_flying_mission();
    if (!following() && abort_before_execute_seq_ != 0) {
      // The operator aborted the mission before take-off: the agents went
      // back to READY; an EXECUTE now would fly it after all.
      break;
    }
    if (!following() && !rejections_.empty()) {
      // A member cannot fly the plan: nothing takes off.
      spdlog::error(
          "groundstation: mission {} rejected by {} agent(s) before take-off; not sending EXECUTE",
          mission_.mission_id, rejections_.size());
      outcome = MissionOutcome::kRejected;
      break;
    }
    if (!following()) {
      const bool ready = all_have_mission();
      if (!ready && wall_now() > ready_deadline && !any_has_mission()) {
        // An EXECUTE to nobody would leave this node following a mission
        // no agent flies, until it is stopped.
        spdlog::error(
            "groundstation: no agent reported mission {} within {} s; not sending EXECUTE",
            mission_.mission_id, params_.ready_timeout_s);
        break;
      }
      if (ready || wall_now() > ready_deadline) {
        if (!ready)
          spdlog::warn(
              "groundstation: not every agent reported the mission within {} s; executing with "
              "those that did",
              params_.ready_timeout_s);
        send_command(MissionCommand::kExecute);
        spdlog::info("groundstation: EXECUTE sent, effective at t={:.2f} s", execute_sim_time_);
      }
    } else if (all_done()) {
      outcome = MissionOutcome::kCompleted;
      break;
    }
    if (wall_now() >= next_progress) {
      next_progress += params_.progress_period_s;
      print_progress();
    }
  }
  if (outcome == MissionOutcome::kCompleted && have_clock_) {
    // Let the simulation end on its own (it stops a fixed simulated time
    // after the last landing), so that the run's end is deterministic.
    const double until = wall_now() + params_.end_wait_s;
    while (!stopping() && !sim_ended_ && wall_now() < until) {
      waitset_.wait(kMaxWaitSlice);
      take_inputs();
    }
  }
  take_inputs();  // the last heartbeats may have come with the end of the simulation
  if (outcome != MissionOutcome::kCompleted && following() && all_done()) {
    outcome = MissionOutcome::kCompleted;
  }
  if (outcome != MissionOutcome::kCompleted && outcome != MissionOutcome::kRejected) {
    outcome = stopping()     ? MissionOutcome::kInterrupted
              : !following() ? MissionOutcome::kNotStarted
                             : MissionOutcome::kIncomplete;
  }
  print_progress();
  spdlog::info("groundstation: mission {} {}", mission_.mission_id, to_string(outcome));
  if (!report_path.empty()) write_report(report_path, outcome);
  record_sorties(outcome);
  return outcome;
}

void DispatchNode::write_report(const std::string& path, MissionOutcome outcome) const {
  std::ofstream out(path);
  if (!out) {
    spdlog::error("groundstation: cannot write the mission report to {}", path);
    return;
  }
  out << "# Mission " << mission_.mission_id << " report\n\n";
  out << "- scenario: " << scenario_.path() << "\n";
  out << "- outcome: " << to_string(outcome) << "\n";
  out << "- simulated time at the end: " << sim_time_ << " s\n";
  out << "- collisions reported by simworld: " << collisions_ << "\n";
  for (const std::string& r : rejections_) out << "- mission rejected by " << r << "\n";
  if (abort_before_execute_seq_ != 0) {
    out << "- aborted before take-off (ABORT seq " << abort_before_execute_seq_
        << " on gs/command); EXECUTE not sent\n";
  }
  if (tracker_.restarted()) {
    out << "- the ground station was restarted during the mission: POIs before the restart "
           "are not known, "
        << (tracker_.mission_time_known()
                ? "later arrivals are in mission time (EXECUTE's time from the members)\n"
                : "later arrivals are in simulated time (window not judged)\n");
  }
  out << "\n";
  out << "| UAV | role | final state |\n|---|---|---|\n";
  for (const auto& [id, a] : agents_) {
    out << "| " << id << " | " << (a.is_central ? "central" : "member") << " | "
        << (tracker_.is_lost(id) ? "LOST" : to_string(a.state)) << " |\n";
  }
  for (const auto& [id, a] : standby_) {
    out << "| " << id << " | standby (not selected) | " << to_string(a.state) << " |\n";
  }
  if (mission_.selection) {
    out << "\n## Swarm selection (fleet " << mission_.fleet->source << ")\n\n"
        << selection_markdown(*mission_.selection);
  }
  out << "\n## POIs (mission time, s; arrival: the central UAV within " << params_.arrival_radius_m
      << " m; planned: its reference within that radius; service: the reference at the POI, "
         "planned)\n\n";
  out << "| POI | name | prize | window | planned | arrival | in window | service "
         "|\n|---|---|---|---|---|---|---|---|\n";
  int in_window = 0;
  for (std::size_t i = 0; i < route_.waypoints.size(); ++i) {
    const RouteWaypoint& w = route_.waypoints[i];
    const TrackedPoi& p = tracker_.pois()[i];
    out << "| " << w.poi_id << " | " << w.name << " | " << w.prize << " | " << w.window_open_s
        << "-" << w.window_close_s << " | " << w.planned_entry_s << " | ";
    if (p.arrival_s >= 0) {
      out << p.arrival_s << " | " << (p.in_window() ? "yes" : "NO");
    } else if (p.arrival_sim_s >= 0) {
      out << "sim t=" << p.arrival_sim_s << " | unknown";
    } else {
      out << "- | not visited";
    }
    out << " | " << w.planned_arrival_s << " |\n";
    in_window += p.in_window() ? 1 : 0;
  }
  out << "\n- POIs visited in their window: " << in_window << " of " << route_.waypoints.size()
      << "\n- prize collected: " << prize_collected() << "\n";
  out << "\n## simworld events\n\n";
  for (const std::string& l : event_lines_) out << "- " << l << "\n";
  spdlog::info("groundstation: report written to {}", path);
}

}  // namespace swarm::groundstation
