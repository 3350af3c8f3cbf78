#include "dispatch_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "swarm/dds/convert.hpp"

namespace swarm::groundstation {
namespace {

constexpr std::chrono::milliseconds kMaxWaitSlice{100};

}  // namespace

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
  }
  return "unknown";
}

DispatchNode::DispatchNode(const Scenario& scenario, MissionConfig mission, DispatchParams params,
                           uint32_t domain_id, ShutdownSignal& shutdown)
    : scenario_(scenario),
      mission_(std::move(mission)),
      params_(params),
      shutdown_(shutdown),
      ids_(scenario.swarm().ids()),
      participant_(domain_id),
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
      wake_(participant_),
      waitset_(participant_),
      wall_origin_(std::chrono::steady_clock::now()) {
  for (uint16_t id : ids_) agents_[id] = AgentStatus{};
  waitset_.attach(heartbeat_reader_);
  waitset_.attach(clock_reader_);
  waitset_.attach(events_reader_);
  waitset_.attach(odometry_reader_);
  waitset_.attach(wake_);
  shutdown_.on_signal([this] { wake_.trigger(); });
  build_mission_sample();
}

double DispatchNode::wall_now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_origin_).count();
}

swarm_msgs_FormationShape shape_msg(formation::FormationShape s) {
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

void DispatchNode::build_mission_sample() {
  const Eigen::Vector3d home = scenario_.home();
  auto add = [&](uint32_t poi, const Eigen::Vector3d& p, double service, double open,
                 double close) {
    swarm_msgs_Waypoint w{};
    w.poi_id = poi;
    w.position = dds::to_msg(p);
    w.window_open = open;
    w.window_close = close;
    w.service_time = service;
    waypoints_.push_back(w);
  };
  constexpr double kOpenEnded = 1.0e6;  // s, "no window" (SampleLimits::max_time_s)
  add(0, home, 0.0, 0.0, kOpenEnded);
  // Planned arrivals: the planner's, or straight legs at cruise speed from
  // the start of the central reference; the agents' global reference
  // re-times them within the windows.
  double t = mission_.takeoff_duration_s;
  Eigen::Vector3d prev = home + Eigen::Vector3d(0, 0, mission_.cruise_altitude_m);
  for (const RouteWaypoint& w : make_route(mission_, home)) {
    progress_.push_back({w, -1.0});
    t += (w.position - prev).norm() / mission_.cruise_speed_mps;
    add(w.poi_id, w.position, w.service_time_s, w.window_open_s, w.window_close_s);
    waypoints_.back().planned_arrival =
        w.planned_arrival_s > 0 ? w.planned_arrival_s : std::max(t, w.window_open_s);
    t = waypoints_.back().planned_arrival + w.service_time_s;
    prev = w.position;
  }
  add(0, home, 0.0, 0.0, kOpenEnded);
  waypoints_.back().planned_arrival =
      t + (home + Eigen::Vector3d(0, 0, mission_.cruise_altitude_m) - prev).norm() /
              mission_.cruise_speed_mps;
  route_end_planned_s_ = waypoints_.back().planned_arrival;
  for (std::size_t i = 0; i < progress_.size(); ++i) {
    progress_[i].waypoint.planned_arrival_s = waypoints_[i + 1].planned_arrival;
  }
  arrivals_ = metrics::PoiArrivals(poi_targets(/*judge_windows=*/true));

  // Slot 0 (the geometric centre) is the central UAV; the others take the
  // remaining slots in id order.
  const uint16_t central = scenario_.swarm().central_id;
  const std::map<uint16_t, Eigen::Vector3d> slots = formation::assign_formation_slots(
      ids_, central, formation::formation_offsets(mission_.formation));
  slots_.push_back({central, dds::to_msg(slots.at(central))});
  for (const auto& [id, offset] : slots) {
    if (id != central) slots_.push_back({id, dds::to_msg(offset)});
  }
  sample_.mission_id = mission_.mission_id;
  sample_.start_time = 0.0;
  sample_.waypoints = {static_cast<uint32_t>(waypoints_.size()),
                       static_cast<uint32_t>(waypoints_.size()), waypoints_.data(), false};
  sample_.formation.shape = shape_msg(mission_.formation.shape);
  sample_.formation.scale = mission_.formation.edge_length_m;
  sample_.formation.slots = {static_cast<uint32_t>(slots_.size()),
                             static_cast<uint32_t>(slots_.size()), slots_.data(), false};
  sample_.central_uav_id = central;
  sample_.cruise_speed = mission_.cruise_speed_mps;
  sample_.flight_time_budget = mission_.flight_time_budget_s;
  sample_.takeoff_duration = mission_.takeoff_duration_s;
  sample_.cruise_altitude = mission_.cruise_altitude_m;
}

void DispatchNode::take_inputs() {
  const double wall = wall_now();
  heartbeat_reader_.take([&](const swarm_msgs_Heartbeat& hb, const dds_sample_info_t&) {
    AgentStatus& a = agents_[hb.uav_id];
    if (a.state != hb.state) {
      spdlog::info("groundstation: agent {} is {}", hb.uav_id, dds::agent_state_name(hb.state));
    }
    // A failed agent that takes off again in this mission was readmitted
    // by simworld (docs/resilience.md, "Rejoin"): it counts again, and the
    // mission is done only once it has landed too. TAKEOFF is the first
    // state a readmitted agent reports; a continued agent's stale heartbeat
    // still says what it flew before it was dropped.
    if (a.failed && hb.mission_id == mission_.mission_id && hb.state == swarm_msgs_AGENT_TAKEOFF) {
      a.failed = false;
      spdlog::warn("groundstation: t={:.2f} s agent {} rejoined the mission (readmitted)",
                   sim_time_, hb.uav_id);
    }
    a.state = hb.state;
    a.mission_id = hb.mission_id;
    if (hb.is_central && !a.is_central && execute_sim_time_ >= 0) {
      spdlog::warn("groundstation: t={:.2f} s agent {} reports the central role", sim_time_,
                   hb.uav_id);
    }
    a.is_central = hb.is_central;
    a.last_heartbeat_wall = wall;
  });
  clock_reader_.take([&](const swarm_msgs_Clock& c, const dds_sample_info_t&) {
    sim_time_ = std::max(sim_time_, c.sim_time);
    have_clock_ = true;
  });
  events_reader_.take([&](const swarm_msgs_SimEvent& e, const dds_sample_info_t&) {
    std::ostringstream line;
    constexpr const char* kKinds[] = {"collision_obstacle",
                                      "collision_uav",
                                      "collision_ground",
                                      "spawned",
                                      "landed",
                                      "failed",
                                      "crashed",
                                      "sim_end"};
    static_assert(swarm_msgs_EVENT_SIM_END == 7, "keep event names in step with sim.idl");
    line << "t=" << e.stamp << " s " << kKinds[static_cast<int>(e.kind)] << " uav=" << e.uav_id
         << " other=" << e.other_uav_id << " obstacle=" << e.obstacle_index << " " << e.detail;
    event_lines_.push_back(line.str());
    switch (e.kind) {
      case swarm_msgs_EVENT_SIM_END:
        sim_ended_ = true;
        break;
      case swarm_msgs_EVENT_FAILED:
        if (agents_.count(e.uav_id)) agents_[e.uav_id].failed = true;
        spdlog::warn("groundstation: simworld declared agent {} failed: {}", e.uav_id, e.detail);
        break;
      case swarm_msgs_EVENT_COLLISION_OBSTACLE:
      case swarm_msgs_EVENT_COLLISION_UAV:
      case swarm_msgs_EVENT_COLLISION_GROUND:
        ++collisions_;
        spdlog::warn("groundstation: collision reported: {}", line.str());
        break;
      default:
        break;
    }
  });
  const uint16_t central = current_central();
  odometry_reader_.take([&](const swarm_msgs_Odometry& o, const dds_sample_info_t&) {
    // The central UAV's arrival is the swarm's; every POI is judged on its
    // own (a POI missed costs its prize only).
    if (o.uav_id != central || !following()) return;
    // A central elected after a loss keeps its own slot (docs/resilience.md):
    // it passes a POI at its slot offset from the formation's reference.
    const double radius = params_.arrival_radius_m + slot_offset_norm(central);
    // Restarted mid-route, the ground station does not know mission time
    // zero: arrivals are kept in simulated time.
    const double t = recovered_ ? o.stamp : o.stamp - execute_sim_time_;
    for (const std::size_t i : arrivals_.observe(dds::from_msg(o.position), radius, t)) {
      PoiProgress& p = progress_[i];
      if (recovered_) {
        p.arrival_sim_s = t;
        spdlog::info(
            "groundstation: POI {} {} reached at t={:.1f} s (simulated; mission time unknown "
            "after the restart)",
            p.waypoint.poi_id, p.waypoint.name, t);
        continue;
      }
      p.arrival_s = t;
      spdlog::info(
          "groundstation: POI {} {} reached at t={:.1f} s (mission time; window {:.0f}..{:.0f} "
          "s){}",
          p.waypoint.poi_id, p.waypoint.name, p.arrival_s, p.waypoint.window_open_s,
          p.waypoint.window_close_s, p.in_window() ? "" : " OUTSIDE ITS WINDOW");
    }
  });
  for (auto& [id, a] : agents_) {
    // Restarted mid-mission: an agent not heard since is gone (simworld's
    // earlier events are not replayed to a late joiner).
    if (recovered_ && !a.failed && a.last_heartbeat_wall < 0 &&
        wall - recovered_wall_ > params_.heartbeat_timeout_s) {
      a.failed = true;
      spdlog::warn("groundstation: agent {} not heard since the restart; counted as lost", id);
    }
    if (!a.failed && a.last_heartbeat_wall >= 0 &&
        wall - a.last_heartbeat_wall > params_.heartbeat_timeout_s) {
      a.failed = true;
      spdlog::warn("groundstation: agent {} lost (no heartbeat for {} s)", id,
                   params_.heartbeat_timeout_s);
    }
  }
}

std::vector<metrics::PoiTarget> DispatchNode::poi_targets(bool judge_windows) const {
  constexpr double kAlways = std::numeric_limits<double>::infinity();
  std::vector<metrics::PoiTarget> out;
  for (const PoiProgress& p : progress_) {
    const RouteWaypoint& w = p.waypoint;
    out.push_back({w.position, judge_windows ? w.window_open_s : -kAlways,
                   judge_windows ? w.window_close_s : kAlways});
  }
  return out;
}

uint16_t DispatchNode::current_central() const {
  // The live agent that reports the role (the agents elect a new one when
  // the central is lost); the mission's central until anyone does.
  for (const auto& [id, a] : agents_) {
    if (a.is_central && !a.failed) return id;
  }
  return scenario_.swarm().central_id;
}

double DispatchNode::slot_offset_norm(uint16_t id) const {
  for (const swarm_msgs_FormationSlot& s : slots_) {
    if (s.uav_id == id) return dds::from_msg(s.offset).norm();
  }
  return 0.0;
}

bool DispatchNode::mission_in_progress() const {
  for (const auto& [id, a] : agents_) {
    if (a.failed || a.mission_id != mission_.mission_id) continue;
    switch (a.state) {
      case swarm_msgs_AGENT_TAKEOFF:
      case swarm_msgs_AGENT_EXECUTING:
      case swarm_msgs_AGENT_RETURN_HOME:
      case swarm_msgs_AGENT_LANDING:
      case swarm_msgs_AGENT_FAILSAFE:
      case swarm_msgs_AGENT_ABORTED:
        return true;
      default:
        break;
    }
  }
  return false;
}

bool DispatchNode::all_have_mission() const {
  for (const auto& [id, a] : agents_) {
    if (a.failed) continue;
    if (a.mission_id != mission_.mission_id || a.state != swarm_msgs_AGENT_MISSION_RECEIVED)
      return false;
  }
  return true;
}

bool DispatchNode::all_done() const {
  bool any_alive = false;
  for (const auto& [id, a] : agents_) {
    if (a.failed) continue;
    any_alive = true;
    if (a.state != swarm_msgs_AGENT_LANDED) return false;
  }
  return any_alive;
}

void DispatchNode::send_command(swarm_msgs_CommandKind kind) {
  swarm_msgs_Command c{};
  c.mission_id = mission_.mission_id;
  c.kind = kind;
  // Before the clock runs (lockstep waits for EXECUTE) time 0 is next.
  c.issue_time = have_clock_ ? sim_time_ : 0.0;
  c.effective_time = c.issue_time + params_.execute_margin_s;
  c.seq = ++command_seq_;
  if (const dds_return_t rc = command_writer_.write(c); rc < 0) {
    spdlog::error("groundstation: writing gs/command failed: {}", dds::retcode_text(rc));
  }
  if (kind == swarm_msgs_CMD_EXECUTE) execute_sim_time_ = c.effective_time;
}

double DispatchNode::prize_collected() const {
  double prize = 0.0;
  for (const PoiProgress& p : progress_) prize += p.in_window() ? p.waypoint.prize : 0.0;
  return prize;
}

void DispatchNode::print_progress() {
  std::ostringstream s;
  for (const auto& [id, a] : agents_) {
    s << " " << id << (a.is_central ? "*" : "") << ":"
      << (a.failed ? "LOST" : dds::agent_state_name(a.state));
  }
  const double mission_time = execute_sim_time_ >= 0 ? sim_time_ - execute_sim_time_ : 0.0;
  spdlog::info(
      "groundstation: t={:.1f} s, POIs {}/{}, prize {}, ETA home {:.0f} s, collisions {}, agents{}",
      sim_time_, arrivals_.reached_count(), progress_.size(), prize_collected(),
      std::max(0.0, route_end_planned_s_ - mission_time), collisions_, s.str());
}

MissionOutcome DispatchNode::run(const std::string& report_path) {
  spdlog::info("groundstation: publishing mission {} ({} waypoints incl. home) to {} agents",
               mission_.mission_id, waypoints_.size(), ids_.size());
  if (const dds_return_t rc = mission_writer_.write(sample_); rc < 0) {
    throw dds::DdsError("publish gs/mission", rc);
  }
  const double ready_deadline = wall_now() + params_.ready_timeout_s;
  MissionOutcome outcome = MissionOutcome::kNotStarted;
  double next_progress = wall_now() + params_.progress_period_s;
  while (!shutdown_.requested() && !sim_ended_) {
    waitset_.wait(kMaxWaitSlice);
    take_inputs();
    if (!following() && mission_in_progress()) {
      recovered_ = true;
      recovered_wall_ = wall_now();
      arrivals_ = metrics::PoiArrivals(poi_targets(/*judge_windows=*/false));
      spdlog::warn(
          "groundstation: mission {} is already flying (t={:.2f} s): restarted during the "
          "mission, following it without sending EXECUTE again",
          mission_.mission_id, sim_time_);
    }
    if (!following()) {
      const bool ready = all_have_mission();
      if (ready || wall_now() > ready_deadline) {
        if (!ready)
          spdlog::warn(
              "groundstation: not every agent reported the mission within {} s; executing with "
              "those that did",
              params_.ready_timeout_s);
        send_command(swarm_msgs_CMD_EXECUTE);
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
    while (!shutdown_.requested() && !sim_ended_ && wall_now() < until) {
      waitset_.wait(kMaxWaitSlice);
      take_inputs();
    }
  }
  take_inputs();  // the last heartbeats may have come with the end of the simulation
  if (outcome != MissionOutcome::kCompleted && following() && all_done()) {
    outcome = MissionOutcome::kCompleted;
  }
  if (outcome != MissionOutcome::kCompleted) {
    outcome = shutdown_.requested() ? MissionOutcome::kInterrupted
              : !following()        ? MissionOutcome::kNotStarted
                                    : MissionOutcome::kIncomplete;
  }
  print_progress();
  spdlog::info("groundstation: mission {} {}", mission_.mission_id, to_string(outcome));
  if (!report_path.empty()) write_report(report_path, outcome);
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
  if (recovered_) {
    out << "- the ground station was restarted during the mission: POIs before the restart "
           "are not known, later arrivals are in simulated time (window not judged)\n";
  }
  out << "\n";
  out << "| UAV | role | final state |\n|---|---|---|\n";
  for (const auto& [id, a] : agents_) {
    out << "| " << id << " | " << (a.is_central ? "central" : "member") << " | "
        << (a.failed ? "LOST" : dds::agent_state_name(a.state)) << " |\n";
  }
  out << "\n## POIs (mission time, s; arrival of the central UAV within "
      << params_.arrival_radius_m << " m)\n\n";
  out << "| POI | name | prize | window | planned | arrival | in window "
         "|\n|---|---|---|---|---|---|---|\n";
  for (const PoiProgress& p : progress_) {
    out << "| " << p.waypoint.poi_id << " | " << p.waypoint.name << " | " << p.waypoint.prize
        << " | " << p.waypoint.window_open_s << "-" << p.waypoint.window_close_s << " | "
        << p.waypoint.planned_arrival_s << " | ";
    if (p.arrival_s >= 0) {
      out << p.arrival_s << " | " << (p.in_window() ? "yes" : "NO") << " |\n";
    } else if (p.arrival_sim_s >= 0) {
      out << "sim t=" << p.arrival_sim_s << " | unknown |\n";
    } else {
      out << "- | not visited |\n";
    }
  }
  out << "\n- POIs visited in their window: "
      << std::count_if(progress_.begin(), progress_.end(),
                       [](const PoiProgress& p) { return p.in_window(); })
      << " of " << progress_.size() << "\n- prize collected: " << prize_collected() << "\n";
  out << "\n## simworld events\n\n";
  for (const std::string& l : event_lines_) out << "- " << l << "\n";
  spdlog::info("groundstation: report written to {}", path);
}

}  // namespace swarm::groundstation
