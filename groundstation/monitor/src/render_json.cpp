#include "swarm/monitor/render.hpp"

namespace swarm::monitor {
namespace {

template <class T>
nlohmann::json opt(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json vec(const std::optional<Eigen::Vector3d>& v) {
  if (!v) return nullptr;
  return nlohmann::json::array({v->x(), v->y(), v->z()});
}

nlohmann::json uav_json(const UavSnapshot& u) {
  nlohmann::json j;
  j["id"] = u.id;
  j["status"] = to_string(u.status);
  j["lost_reasons"] = u.lost_reasons;
  j["in_mission"] = u.in_mission;
  j["state"] = u.state;
  j["role"] = u.is_central ? "central" : "member";
  j["mission_id"] = u.mission_id;
  j["heartbeat_seq"] = u.heartbeat_seq;
  j["last_tick"] = u.last_tick;
  j["flight_time_left_s"] = opt(u.flight_time_left_s);
  j["heartbeat_age_s"] = opt(u.heartbeat_age_s);
  j["odom_age_s"] = opt(u.odometry_age_s);
  j["trajectory_age_s"] = opt(u.trajectory_age_s);
  j["heartbeat_rate_hz"] = u.heartbeat_rate_hz;
  j["odom_rate_hz"] = u.odometry_rate_hz;
  j["trajectory_rate_hz"] = u.trajectory_rate_hz;
  j["map_update_rate_hz"] = u.map_update_rate_hz;
  j["map_update_bytes_per_s"] = u.map_update_bytes_per_s;
  j["map_updates"] = u.map_updates;
  j["position"] = vec(u.position);
  j["speed_mps"] = opt(u.speed_mps);
  j["odom_stamp"] = opt(u.odometry_stamp);
  j["trajectory_seq"] = opt(u.trajectory_seq);
  j["formation_deviation_m"] = opt(u.formation_deviation_m);
  j["desired_distance_m"] = opt(u.desired_distance_m);
  j["liveliness_alive"] = opt(u.liveliness_alive);
  j["deadline_missed"] = u.deadline_missed;
  j["failed"] = u.failed_by_sim;
  return j;
}

nlohmann::json swarm_json(const SwarmSnapshot& s) {
  nlohmann::json j;
  j["mission_id"] = opt(s.mission_id);
  j["mission_central_id"] = opt(s.mission_central_id);
  j["central_id"] = opt(s.central_id);
  j["formation_shape"] =
      s.formation_shape.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.formation_shape);
  j["formation_scale_m"] = opt(s.formation_scale_m);
  j["formation_laplacian"] = opt(s.formation_laplacian);
  j["formation_members"] = s.formation_members;
  j["last_command"] = opt(s.last_command);
  j["last_command_seq"] = opt(s.last_command_seq);
  j["execute_time_s"] = opt(s.execute_time);
  j["sim_time_s"] = opt(s.sim_time);
  j["tick"] = opt(s.tick);
  j["lockstep"] = opt(s.lockstep);
  j["mission_time_s"] = opt(s.mission_time);
  j["progress"] = opt(s.progress);
  j["pois_total"] = s.pois_total;
  j["pois_passed"] = s.pois_passed;
  j["pois_in_window"] = s.pois_in_window;
  j["next_poi"] = opt(s.next_poi);
  j["progress_joined_late"] = s.progress_joined_late;
  // No topic carries the POIs' prizes (see docs/monitor.md).
  j["prize_collected"] = nullptr;
  j["live"] = s.live;
  j["lost"] = s.lost;
  return j;
}

nlohmann::json dds_json(const DdsSnapshot& d) {
  nlohmann::json j;
  j["domain_id"] = d.domain_id;
  j["endpoints"] = d.endpoints;
  nlohmann::json parts = nlohmann::json::array();
  for (const ParticipantSnapshot& p : d.participants) {
    parts.push_back({{"guid", p.info.guid},
                     {"host", p.info.host},
                     {"process", p.info.process},
                     {"pid", opt(p.info.pid)},
                     {"self", p.info.is_self},
                     {"writes", p.writes},
                     {"reads", p.reads}});
  }
  j["participants"] = parts;
  nlohmann::json readers = nlohmann::json::array();
  for (const OwnReaderStatus& r : d.own_readers) {
    readers.push_back({{"topic", r.topic},
                       {"matched_writers", r.matched_writers},
                       {"rejected_samples", r.rejected_samples},
                       {"last_reject_reason", r.last_reject_reason},
                       {"requested_incompatible_qos", r.requested_incompatible_qos},
                       {"last_incompatible_policy", r.last_incompatible_policy}});
  }
  j["own_readers"] = readers;
  nlohmann::json mismatches = nlohmann::json::array();
  for (const QosMismatch& m : d.qos_mismatches) {
    mismatches.push_back({{"topic", m.topic},
                          {"writer", m.writer_guid},
                          {"reader", m.reader_guid},
                          {"writer_participant", m.writer_participant},
                          {"reader_participant", m.reader_participant},
                          {"policies", m.policies}});
  }
  j["qos_mismatches"] = mismatches;
  return j;
}

}  // namespace

nlohmann::json to_json(const Snapshot& snapshot) {
  nlohmann::json out;
  out["schema"] = kJsonSchema;
  out["monitor_time_s"] = snapshot.monitor_time_s;
  out["domain_id"] = snapshot.dds.domain_id;
  nlohmann::json agents = nlohmann::json::array();
  for (const UavSnapshot& u : snapshot.uavs) agents.push_back(uav_json(u));
  out["agents"] = agents;
  out["swarm"] = swarm_json(snapshot.swarm);
  out["dds"] = dds_json(snapshot.dds);
  out["rejected_samples"] = snapshot.dds.rejected_samples;
  nlohmann::json alerts = nlohmann::json::array();
  for (const Alert& a : snapshot.alerts) {
    alerts.push_back({{"kind", a.kind},
                      {"uav_id", opt(a.uav_id)},
                      {"topic", a.topic},
                      {"detail", a.detail},
                      {"value", opt(a.value)},
                      {"threshold", opt(a.threshold)}});
  }
  out["alerts"] = alerts;
  return out;
}

}  // namespace swarm::monitor
