#include <gtest/gtest.h>

#include "swarm/monitor/render.hpp"
#include "swarm/monitor/swarm_view.hpp"

namespace swarm::monitor {
namespace {

Snapshot sample_snapshot() {
  MonitorParams params;
  SwarmView view(params, 172, 0.0);
  MissionPlan m;
  m.mission_id = 3;
  m.central_uav_id = 1;
  m.shape = 1;  // line (kFormationShapeNames)
  m.scale = 2.0;
  m.waypoints = {{0, {0, 0, 0}, 0, 0, 1e6}, {8, {5, 0, 2}, 10, 0, 50}, {0, {0, 0, 0}, 20, 0, 1e6}};
  m.slots = {{1, {0, 0, 0}}, {2, {2, 0, 0}}, {3, {-2, 0, 0}}};
  view.on_mission(m);
  view.on_clock({42, 4.2, true});
  for (int k = 1; k <= 25; ++k) {
    const double t = 0.1 * k;
    HeartbeatInput hb;
    hb.uav_id = 1;
    hb.seq = static_cast<uint32_t>(k);
    hb.state = "TAKEOFF";
    hb.is_central = true;
    hb.mission_id = 3;
    hb.flight_time_left_s = 600.0;
    hb.last_tick = 40 + static_cast<uint64_t>(k);
    view.on_heartbeat(hb, t);
    view.on_odometry({1, t, {1.0, 2.0, 3.0}, {0.0, 0.0, 1.0}}, t);
  }
  // UAV 1 shares its map at 2 Hz, 1124 bytes a sample, from t = 0.5 s.
  for (int k = 1; k <= 4; ++k) view.on_map_update({1, static_cast<uint32_t>(k), 1124}, 0.5 * k);
  view.on_participant({"p1", "vm", "agent", 1234, false});
  return view.snapshot(2.5);  // UAVs 2 and 3 never seen: lost
}

TEST(MonitorRender, JsonCarriesEveryDocumentedField) {
  const nlohmann::json j = to_json(sample_snapshot());
  EXPECT_EQ(j["schema"], kJsonSchema);
  EXPECT_EQ(j["domain_id"], 172);
  ASSERT_EQ(j["agents"].size(), 3u);
  const nlohmann::json& a = j["agents"][0];
  for (const char* key : {"id",
                          "status",
                          "lost_reasons",
                          "in_mission",
                          "state",
                          "role",
                          "mission_id",
                          "heartbeat_seq",
                          "last_tick",
                          "flight_time_left_s",
                          "heartbeat_age_s",
                          "odom_age_s",
                          "trajectory_age_s",
                          "heartbeat_rate_hz",
                          "odom_rate_hz",
                          "trajectory_rate_hz",
                          "map_update_rate_hz",
                          "map_update_bytes_per_s",
                          "map_updates",
                          "position",
                          "speed_mps",
                          "odom_stamp",
                          "trajectory_seq",
                          "formation_deviation_m",
                          "desired_distance_m",
                          "liveliness_alive",
                          "deadline_missed",
                          "failed"}) {
    EXPECT_TRUE(a.contains(key)) << key;
  }
  EXPECT_EQ(a["id"], 1);
  EXPECT_EQ(a["role"], "central");
  EXPECT_EQ(a["state"], "TAKEOFF");
  EXPECT_EQ(a["status"], "live");
  EXPECT_EQ(a["last_tick"], 65);
  EXPECT_EQ(a["position"], nlohmann::json::array({1.0, 2.0, 3.0}));
  EXPECT_DOUBLE_EQ(a["speed_mps"].get<double>(), 1.0);
  EXPECT_NEAR(a["heartbeat_age_s"].get<double>(), 0.0, 1e-9);
  EXPECT_TRUE(a["trajectory_age_s"].is_null());
  // The default 2 s window at 2.5 s holds the updates at 1.0, 1.5, 2.0: 3 in 2 s.
  EXPECT_DOUBLE_EQ(a["map_update_rate_hz"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(a["map_update_bytes_per_s"].get<double>(), 1.5 * 1124);
  EXPECT_EQ(a["map_updates"], 4);
  const nlohmann::json& unseen = j["agents"][1];
  EXPECT_EQ(unseen["state"], "UNKNOWN");
  EXPECT_EQ(unseen["status"], "lost");
  EXPECT_TRUE(unseen["position"].is_null());
  EXPECT_TRUE(unseen["heartbeat_age_s"].is_null());
  EXPECT_EQ(j["swarm"]["mission_id"], 3);
  EXPECT_EQ(j["swarm"]["formation_shape"], "line");
  EXPECT_EQ(j["swarm"]["tick"], 42);
  EXPECT_TRUE(j["swarm"]["prize_collected"].is_null());
  EXPECT_EQ(j["swarm"]["pois_total"], 1);
  EXPECT_EQ(j["dds"]["participants"][0]["pid"], 1234);
  EXPECT_EQ(j["dds"]["participants"][0]["process"], "agent");
  int lost_alerts = 0;
  for (const auto& alert : j["alerts"]) lost_alerts += alert["kind"] == "uav_lost" ? 1 : 0;
  EXPECT_EQ(lost_alerts, 2);
  // One line per refresh: the dump has no newline and parses back.
  const std::string line = j.dump();
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(line), j);
}

TEST(MonitorRender, TableShowsEveryUavAndTheAlerts) {
  const std::string table = render_table(sample_snapshot(), true);
  EXPECT_EQ(table.rfind("\033[H\033[2J", 0), 0u);
  EXPECT_NE(table.find("TAKEOFF"), std::string::npos);
  EXPECT_NE(table.find("central"), std::string::npos);
  EXPECT_NE(table.find("uav_lost"), std::string::npos);
  EXPECT_NE(table.find("agent"), std::string::npos);
  // The map-update columns and UAV 1's figures (1.5 Hz, 1686 B/s).
  EXPECT_NE(table.find("mapHz"), std::string::npos);
  EXPECT_NE(table.find("map B/s"), std::string::npos);
  EXPECT_NE(table.find("   1.5    1686 "), std::string::npos) << table;
  const std::string plain = render_table(sample_snapshot(), false);
  EXPECT_EQ(plain.find('\033'), std::string::npos);
  // Header + 2 swarm lines + column header + 3 UAV rows at least.
  EXPECT_GE(std::count(plain.begin(), plain.end(), '\n'), 6);
}

}  // namespace
}  // namespace swarm::monitor
