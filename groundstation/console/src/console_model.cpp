#include "swarm/console/console_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

namespace swarm::console {
namespace {

// Positions go to the page to the centimetre: finer is noise on a map of
// tens of metres and only lengthens the stream.
constexpr double kCoordinateResolutionM = 0.01;
constexpr double kAngleResolutionRad = 0.001;
// A loss fraction to a tenth of a per cent (one heartbeat in a thousand).
constexpr double kLossResolution = 0.001;
// Refused map updates logged one by one; later ones are only counted (the
// layer's updates_rejected), so that a hostile sender cannot flood the log.
constexpr std::uint64_t kLoggedMapRejects = 5;

double quantize(double v, double resolution) { return std::round(v / resolution) * resolution; }

nlohmann::json xyz(const Eigen::Vector3d& p) {
  return nlohmann::json::array({quantize(p.x(), kCoordinateResolutionM),
                                quantize(p.y(), kCoordinateResolutionM),
                                quantize(p.z(), kCoordinateResolutionM)});
}

nlohmann::json xy(const Eigen::Vector3d& p) {
  return nlohmann::json::array(
      {quantize(p.x(), kCoordinateResolutionM), quantize(p.y(), kCoordinateResolutionM)});
}

template <class T>
nlohmann::json opt(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::string format(const char* fmt, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

std::string sim_event_text(const SimEvent& e) {
  std::string text;
  switch (e.kind) {
    case SimEventKind::kCollisionObstacle:
      text = format("UAV %u hit obstacle %d", e.uav_id, e.obstacle_index);
      break;
    case SimEventKind::kCollisionUav:
      text = format("UAV %u touched UAV %u", e.uav_id, e.other_uav_id);
      break;
    case SimEventKind::kCollisionGround:
      text = format("UAV %u hit the ground", e.uav_id);
      break;
    case SimEventKind::kSpawned:
      text = format("UAV %u spawned", e.uav_id);
      break;
    case SimEventKind::kLanded:
      text = format("UAV %u landed", e.uav_id);
      break;
    case SimEventKind::kFailed:
      text = format("UAV %u failed (failsafe landing)", e.uav_id);
      break;
    case SimEventKind::kCrashed:
      text = format("UAV %u crashed", e.uav_id);
      break;
    case SimEventKind::kSimEnd:
      text = "simulation ended";
      break;
  }
  if (e.kind != SimEventKind::kSimEnd) {
    text += format(" at (%.1f, %.1f, %.1f)", e.position.x(), e.position.y(), e.position.z());
  }
  if (!e.detail.empty()) text += ": " + e.detail;
  return text;
}

nlohmann::json event_json(const ConsoleEvent& e) {
  return {{"seq", e.seq},
          {"console_time_s", e.console_time_s},
          {"sim_time_s", opt(e.sim_time)},
          {"kind", e.kind},
          {"uav_id", opt(e.uav_id)},
          {"text", e.text}};
}

}  // namespace

double yaw_of(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

std::string poi_status(const monitor::PoiStatus& poi, std::optional<double> mission_time) {
  if (poi.arrival) return poi.in_window() ? "reached_in_window" : "reached_late";
  if (poi.passed) return "passed";
  if (mission_time && *mission_time > poi.window_close) return "missed";
  return "pending";
}

ConsoleModel::ConsoleModel(const ConsoleParams& params) : params_(params) {}

void ConsoleModel::log(double now_s, std::optional<double> sim_time, std::string kind,
                       std::optional<uint16_t> uav, std::string text) {
  events_.push_back({++event_seq_, now_s, sim_time, std::move(kind), uav, std::move(text)});
  while (static_cast<int>(events_.size()) > params_.event_log_size) events_.pop_front();
}

void ConsoleModel::on_heartbeat(const monitor::HeartbeatInput& hb, double now_s) {
  last_now_s_ = now_s;
  Track& t = tracks_[hb.uav_id];
  if (t.state != hb.state) {
    log(now_s, hb.stamp, "state", hb.uav_id,
        t.state.empty() ? format("UAV %u seen in %s", hb.uav_id, hb.state.c_str())
                        : format("UAV %u: %s -> %s", hb.uav_id, t.state.c_str(), hb.state.c_str()));
    t.state = hb.state;
  }
  if (hb.is_central && !t.central) {
    log(now_s, hb.stamp, "central", hb.uav_id, format("UAV %u is the central UAV", hb.uav_id));
  }
  t.central = hb.is_central;
  if (!t.link) t.link.emplace(params_.link_window_s);
  t.link->on_heartbeat(hb.seq, now_s);
}

void ConsoleModel::on_odometry(const Odometry& odom, double now_s) {
  last_now_s_ = now_s;
  Track& t = tracks_[odom.uav_id];
  t.heading = yaw_of(odom.orientation);
  if (params_.trail_points == 0) return;
  if (t.trail.empty() || (odom.position - t.trail.back()).norm() >= params_.trail_spacing_m) {
    t.trail.push_back(odom.position);
    ++t.trail_total;
    while (static_cast<int>(t.trail.size()) > params_.trail_points) t.trail.pop_front();
  }
}

void ConsoleModel::on_mission(const MissionPlan& mission) {
  if (mission_id_ == mission.mission_id) return;  // a repeat (transient-local)
  mission_id_ = mission.mission_id;
  poi_arrived_.clear();
  const int pois = std::max(0, static_cast<int>(mission.waypoints.size()) - 2);
  log(last_now_s_, std::nullopt, "mission", std::nullopt,
      format("mission %u: %d POIs, %zu UAVs in formation, central UAV %u", mission.mission_id, pois,
             mission.slots.size(), mission.central_uav_id));
}

void ConsoleModel::on_command(const monitor::CommandInput& c) {
  log(last_now_s_, c.issue_time, "command", std::nullopt,
      format("%s for mission %u (seq %u), effective at t=%.2f s", c.kind.c_str(), c.mission_id,
             c.seq, c.effective_time));
}

void ConsoleModel::on_sim_event(const SimEvent& e) {
  log(last_now_s_, e.time, event_name(e.kind),
      e.uav_id != 0 ? std::optional<uint16_t>(e.uav_id) : std::nullopt, sim_event_text(e));
}

void ConsoleModel::on_map_update(const mapshare::MapUpdate& update, double now_s) {
  last_now_s_ = now_s;
  if (!explored_) return;
  const groundstation::FuseResult r = explored_->fuse(update);
  if (r.rejected && explored_->map().stats().rejected_total() <= kLoggedMapRejects) {
    log(now_s, std::isfinite(update.stamp_s) ? std::optional<double>(update.stamp_s) : std::nullopt,
        "map", update.uav_id,
        r.reason + " refused (" + groundstation::to_string(*r.rejected) + ")");
  }
}

void ConsoleModel::set_world(const world::WorldSpec& w, const std::string& label) {
  nlohmann::json cylinders = nlohmann::json::array();
  for (const world::Cylinder& c : w.cylinders) {
    cylinders.push_back({quantize(c.x, kCoordinateResolutionM),
                         quantize(c.y, kCoordinateResolutionM),
                         quantize(c.radius, kCoordinateResolutionM)});
  }
  nlohmann::json boxes = nlohmann::json::array();
  for (const world::Box& b : w.boxes) {
    boxes.push_back(
        {quantize(b.min.x(), kCoordinateResolutionM), quantize(b.min.y(), kCoordinateResolutionM),
         quantize(b.max.x(), kCoordinateResolutionM), quantize(b.max.y(), kCoordinateResolutionM)});
  }
  world_ = {{"label", label},
            {"bounds_min", xy(w.bounds_min)},
            {"bounds_max", xy(w.bounds_max)},
            {"cylinders", cylinders},
            {"boxes", boxes}};
}

void ConsoleModel::note(const std::string& text, double now_s) {
  last_now_s_ = now_s;
  log(now_s, std::nullopt, "console", std::nullopt, text);
}

nlohmann::json ConsoleModel::mission_json(const monitor::Snapshot& snap,
                                          const std::optional<MissionPlan>& mission,
                                          const monitor::MissionProgress& progress) const {
  if (!mission || mission->waypoints.empty()) return nullptr;
  nlohmann::json j;
  j["mission_id"] = mission->mission_id;
  j["central_uav_id"] = mission->central_uav_id;
  j["formation_shape"] = formation_shape_name(mission->shape);
  j["formation_scale_m"] = mission->scale;
  j["cruise_speed_mps"] = mission->cruise_speed;
  j["flight_time_budget_s"] = mission->flight_time_budget;
  j["takeoff_duration_s"] = mission->takeoff_duration;
  j["home"] = xyz(mission->waypoints.front().position);
  nlohmann::json tour = nlohmann::json::array();
  for (const MissionWaypoint& w : mission->waypoints) tour.push_back(xyz(w.position));
  j["tour"] = tour;
  nlohmann::json slots = nlohmann::json::array();
  for (const MissionSlot& s : mission->slots) slots.push_back(s.uav_id);
  j["slot_uav_ids"] = slots;
  const std::optional<double> mission_time = snap.swarm.mission_time;
  nlohmann::json pois = nlohmann::json::array();
  for (const MissionWaypoint& w : mission->waypoints) {
    if (w.poi_id == 0) continue;  // home
    nlohmann::json p;
    p["id"] = w.poi_id;
    p["position"] = xyz(w.position);
    p["window_open_s"] = w.window_open;
    p["window_close_s"] = w.window_close;
    p["planned_arrival_s"] = w.planned_arrival;
    p["service_time_s"] = w.service_time;
    p["arrival_s"] = nullptr;
    p["status"] = poi_status(monitor::PoiStatus{w.poi_id, w.window_open, w.window_close,
                                                w.planned_arrival, std::nullopt, false},
                             mission_time);
    if (progress.has_mission()) {
      for (const monitor::PoiStatus& s : progress.pois()) {
        if (s.poi_id != w.poi_id) continue;
        p["arrival_s"] = opt(s.arrival);
        p["status"] = poi_status(s, mission_time);
      }
    }
    pois.push_back(p);
  }
  j["pois"] = pois;
  // The prize collected: the prizes of the POIs reached in their window,
  // when the prize book covers the mission (prize_book.hpp).
  nlohmann::json prize = {{"collected", nullptr}, {"source", nullptr}, {"unknown_reason", nullptr}};
  if (!prize_book_) {
    prize["unknown_reason"] =
        "no topic carries the prizes, and the console has no POI file to take them from "
        "(--scenario)";
  } else {
    const auto prizes = mission_prizes(*mission, *prize_book_);
    if (const auto* why = std::get_if<std::string>(&prizes)) {
      prize["unknown_reason"] = *why;
    } else {
      const auto& of = std::get<std::map<uint32_t, double>>(prizes);
      double collected = 0.0;
      for (const nlohmann::json& p : pois) {
        if (p["status"] == "reached_in_window") collected += of.at(p["id"].get<uint32_t>());
      }
      prize["collected"] = collected;
      prize["source"] = prize_book_->source;
    }
  }
  j["prize"] = std::move(prize);
  // ETA: the rest of the route from the central UAV (to the next POI, then
  // along the tour to its end) at the cruise speed. The plan's schedule
  // alone says nothing once the swarm runs late.
  j["eta_s"] = nullptr;
  j["remaining_route_m"] = nullptr;
  std::optional<Eigen::Vector3d> central_position;
  for (const monitor::UavSnapshot& u : snap.uavs) {
    if (snap.swarm.central_id && u.id == *snap.swarm.central_id) central_position = u.position;
  }
  if (central_position && mission_time && mission->cruise_speed > 0.0) {
    // The next POI's waypoint, or the tour's end when every POI is passed.
    size_t next = mission->waypoints.size() - 1;
    if (snap.swarm.next_poi) {
      for (size_t i = 0; i < mission->waypoints.size(); ++i) {
        if (mission->waypoints[i].poi_id == *snap.swarm.next_poi) next = i;
      }
    }
    double remaining = (mission->waypoints[next].position - *central_position).norm();
    for (size_t i = next + 1; i < mission->waypoints.size(); ++i) {
      remaining += (mission->waypoints[i].position - mission->waypoints[i - 1].position).norm();
    }
    j["remaining_route_m"] = remaining;
    j["eta_s"] = remaining / mission->cruise_speed;
  }
  j["next_poi"] = opt(snap.swarm.next_poi);
  j["pois_passed"] = snap.swarm.pois_passed;
  j["pois_in_window"] = snap.swarm.pois_in_window;
  return j;
}

nlohmann::json ConsoleModel::uav_json(const monitor::UavSnapshot& u, const Track* track, bool full,
                                      double now_s) const {
  nlohmann::json j;
  j["id"] = u.id;
  j["status"] = monitor::to_string(u.status);
  j["lost_reasons"] = u.lost_reasons;
  j["in_mission"] = u.in_mission;
  j["state"] = u.state;
  j["role"] = u.is_central ? "central" : "member";
  j["position"] = u.position ? xyz(*u.position) : nlohmann::json(nullptr);
  j["heading_rad"] = track && track->heading
                         ? nlohmann::json(quantize(*track->heading, kAngleResolutionRad))
                         : nlohmann::json(nullptr);
  j["speed_mps"] = opt(u.speed_mps);
  j["heartbeat_age_s"] = opt(u.heartbeat_age_s);
  j["odom_age_s"] = opt(u.odometry_age_s);
  j["heartbeat_rate_hz"] = u.heartbeat_rate_hz;
  j["flight_time_left_s"] = opt(u.flight_time_left_s);
  j["formation_deviation_m"] = opt(u.formation_deviation_m);
  j["desired_distance_m"] = opt(u.desired_distance_m);
  j["liveliness_alive"] = opt(u.liveliness_alive);
  // The link as the console sees it: heartbeats received per second, the
  // fraction lost (sequence gaps) over link_window_s, DDS liveliness and
  // missed deadlines of the heartbeat reader.
  nlohmann::json link;
  link["heartbeat_rate_hz"] = u.heartbeat_rate_hz;
  link["window_s"] = params_.link_window_s;
  const LinkSummary ls = track && track->link ? track->link->summary(now_s) : LinkSummary{};
  link["heartbeat_loss"] =
      ls.loss ? nlohmann::json(quantize(*ls.loss, kLossResolution)) : nlohmann::json(nullptr);
  link["heartbeats_received"] = ls.received_in_window;
  link["heartbeats_missed"] = ls.missed_in_window;
  link["heartbeats_missed_total"] = ls.missed_total;
  link["restarts"] = ls.restarts;
  link["liveliness_alive"] = opt(u.liveliness_alive);
  link["deadline_missed"] = u.deadline_missed;
  j["link"] = std::move(link);
  // The trail: the whole kept trail, or the points added since the previous
  // update; trail_from is the index (over the UAV's whole flight) of the
  // first point sent.
  nlohmann::json trail = nlohmann::json::array();
  uint64_t from = 0;
  if (track) {
    const uint64_t first_kept = track->trail_total - track->trail.size();
    from = full ? first_kept : std::max(first_kept, track->trail_sent);
    for (uint64_t i = from; i < track->trail_total; ++i) {
      trail.push_back(xy(track->trail[static_cast<size_t>(i - first_kept)]));
    }
  }
  j["trail"] = trail;
  j["trail_from"] = from;
  return j;
}

ConsoleModel::Rendered ConsoleModel::update(const monitor::Snapshot& snap,
                                            const std::optional<MissionPlan>& mission,
                                            const monitor::MissionProgress& progress) {
  const double now = snap.monitor_time_s;
  last_now_s_ = now;
  // Losses and returns: the monitor's verdict, compared with the previous one.
  for (const monitor::UavSnapshot& u : snap.uavs) {
    Track& t = tracks_[u.id];
    const std::string status = monitor::to_string(u.status);
    if (t.status && *t.status != status) {
      if (u.status == monitor::UavStatus::kLost) {
        std::string reasons;
        for (const std::string& r : u.lost_reasons) reasons += (reasons.empty() ? "" : ", ") + r;
        log(now, snap.swarm.sim_time, "lost", u.id,
            format("UAV %u lost (%s)", u.id, reasons.c_str()));
      } else if (u.status == monitor::UavStatus::kLive && *t.status == "lost") {
        log(now, snap.swarm.sim_time, "live", u.id, format("UAV %u is back", u.id));
      }
    }
    t.status = status;
  }
  // POI arrivals.
  if (progress.has_mission()) {
    for (const monitor::PoiStatus& p : progress.pois()) {
      if (!p.arrival || poi_arrived_[p.poi_id]) continue;
      poi_arrived_[p.poi_id] = true;
      log(now, snap.swarm.sim_time, "poi", std::nullopt,
          format("POI %u reached at mission time %.1f s (%s window [%.0f, %.0f] s)", p.poi_id,
                 *p.arrival, p.in_window() ? "inside" : "outside", p.window_open, p.window_close));
    }
  }

  nlohmann::json common;
  common["schema"] = kStateSchema;
  common["console_time_s"] = now;
  common["clock"] = {{"sim_time_s", opt(snap.swarm.sim_time)},
                     {"mission_time_s", opt(snap.swarm.mission_time)},
                     {"tick", opt(snap.swarm.tick)},
                     {"lockstep", opt(snap.swarm.lockstep)}};
  common["swarm"] = {{"mission_id", opt(snap.swarm.mission_id)},
                     {"central_id", opt(snap.swarm.central_id)},
                     {"live", snap.swarm.live},
                     {"lost", snap.swarm.lost},
                     {"formation_members", snap.swarm.formation_members},
                     {"formation_laplacian", opt(snap.swarm.formation_laplacian)},
                     {"last_command", opt(snap.swarm.last_command)},
                     {"last_command_seq", opt(snap.swarm.last_command_seq)},
                     {"progress", opt(snap.swarm.progress)}};
  common["mission"] = mission_json(snap, mission, progress);
  // Formation lines: the central UAV to each live formation member.
  nlohmann::json lines = nlohmann::json::array();
  if (snap.swarm.central_id) {
    for (const monitor::UavSnapshot& u : snap.uavs) {
      if (u.id == *snap.swarm.central_id || !u.in_mission || !u.position ||
          u.status != monitor::UavStatus::kLive) {
        continue;
      }
      lines.push_back({{"from", *snap.swarm.central_id},
                       {"to", u.id},
                       {"deviation_m", opt(u.formation_deviation_m)},
                       {"desired_m", opt(u.desired_distance_m)}});
    }
  }
  common["formation_lines"] = lines;
  nlohmann::json alerts = nlohmann::json::array();
  for (const monitor::Alert& a : snap.alerts) {
    alerts.push_back({{"kind", a.kind}, {"uav_id", opt(a.uav_id)}, {"detail", a.detail}});
  }
  common["alerts"] = alerts;

  Rendered r{common, common};
  r.full["type"] = "full";
  r.full["world"] = world_;
  r.delta["type"] = "delta";
  if (explored_) {
    ExploredLayer::Rendered e = explored_->update(now);
    r.full["explored"] = std::move(e.full);
    r.delta["explored"] = std::move(e.delta);
  } else {
    r.full["explored"] = nullptr;
    r.delta["explored"] = nullptr;
  }
  nlohmann::json full_uavs = nlohmann::json::array();
  nlohmann::json delta_uavs = nlohmann::json::array();
  for (const monitor::UavSnapshot& u : snap.uavs) {
    const auto it = tracks_.find(u.id);
    const Track* track = it == tracks_.end() ? nullptr : &it->second;
    full_uavs.push_back(uav_json(u, track, true, now));
    delta_uavs.push_back(uav_json(u, track, false, now));
  }
  r.full["uavs"] = full_uavs;
  r.delta["uavs"] = delta_uavs;
  for (auto& [id, t] : tracks_) t.trail_sent = t.trail_total;
  nlohmann::json all_events = nlohmann::json::array();
  nlohmann::json new_events = nlohmann::json::array();
  for (const ConsoleEvent& e : events_) {
    all_events.push_back(event_json(e));
    if (e.seq > events_sent_) new_events.push_back(event_json(e));
  }
  events_sent_ = event_seq_;
  r.full["events"] = all_events;
  r.delta["events"] = new_events;
  return r;
}

}  // namespace swarm::console
