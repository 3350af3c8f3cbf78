#include <gtest/gtest.h>

#include <algorithm>

#include "swarm/monitor/swarm_view.hpp"

namespace swarm::monitor {
namespace {

SimEvent failed_event(uint16_t id, double t) {
  SimEvent e;
  e.kind = SimEventKind::kFailed;
  e.time = t;
  e.uav_id = id;
  return e;
}

MissionPlan square_mission() {
  MissionPlan m;
  m.mission_id = 7;
  m.central_uav_id = 1;
  m.shape = 0;  // polygon (kFormationShapeNames)
  m.scale = 4.0;
  m.takeoff_duration = 8.0;
  m.waypoints = {{0, {0, 0, 2}, 0, 0, 1e6}, {3, {6, 0, 2}, 12, 0, 100}, {0, {0, 0, 2}, 30, 0, 1e6}};
  m.slots = {{1, {0, 0, 0}}, {2, {2, 2, 0}}, {3, {2, -2, 0}}, {4, {-2, -2, 0}}, {5, {-2, 2, 0}}};
  return m;
}

HeartbeatInput heartbeat(uint16_t id, uint32_t seq, const std::string& state = "EXECUTING") {
  HeartbeatInput hb;
  hb.uav_id = id;
  hb.seq = seq;
  hb.state = state;
  hb.is_central = id == 1;
  hb.mission_id = 7;
  hb.flight_time_left_s = 900.0 - seq;
  hb.last_tick = 10 * seq;
  hb.writer_handle = 1000 + id;
  hb.instance_handle = 2000 + id;
  return hb;
}

const UavSnapshot& find(const Snapshot& s, uint16_t id) {
  auto it =
      std::find_if(s.uavs.begin(), s.uavs.end(), [id](const UavSnapshot& u) { return u.id == id; });
  if (it == s.uavs.end())
    throw std::runtime_error("no UAV " + std::to_string(id) + " in the snapshot");
  return *it;
}

int count_alerts(const Snapshot& s, const std::string& kind,
                 std::optional<uint16_t> id = std::nullopt) {
  return static_cast<int>(std::count_if(s.alerts.begin(), s.alerts.end(), [&](const Alert& a) {
    return a.kind == kind && (!id || a.uav_id == id);
  }));
}

// Synthetic swarm: 5 UAVs in the square offset by `centre`, heartbeats at 5 Hz
// and odometry at 50 Hz from t = 0.1 s; UAVs in `silent_after` stop at the
// given time.
class MonitorSwarmView : public ::testing::Test {
 protected:
  void SetUp() override {
    params_.heartbeat_lost_s = 1.0;
    params_.rate_window_s = 2.0;
    params_.min_odometry_rate_hz = 20.0;
    params_.min_heartbeat_rate_hz = 2.0;
    // The synthetic swarm sends no trajectories unless a test says so.
    params_.min_trajectory_rate_hz = 0.0;
  }

  void run(SwarmView& view, double from_s, double to_s,
           const std::map<uint16_t, double>& silent_after = {}, int odom_every = 1) {
    const MissionPlan m = square_mission();
    for (int k = static_cast<int>(std::lround(from_s * 100)); k <= std::lround(to_s * 100); ++k) {
      const double t = k * 0.01;
      for (const MissionSlot& s : m.slots) {
        auto silent = silent_after.find(s.uav_id);
        if (silent != silent_after.end() && t > silent->second) continue;
        if (k % 2 == 0 && (k / 2) % odom_every == 0) {  // 50 Hz / odom_every
          Odometry o;
          o.uav_id = s.uav_id;
          o.stamp = t;
          o.position = s.offset + centre_;
          o.velocity = {3.0, 4.0, 0.0};
          view.on_odometry(o, t);
        }
        if (k % 20 == 10)
          view.on_heartbeat(heartbeat(s.uav_id, static_cast<uint32_t>(k / 20 + 1)), t);
      }
    }
  }

  MonitorParams params_;
  Eigen::Vector3d centre_{5.0, 1.0, 2.0};
};

TEST_F(MonitorSwarmView, LiveSwarmReportsRatesRolesAndNoAlerts) {
  SwarmView view(params_, 171, 0.0);
  view.on_mission(square_mission());
  view.on_command({7, "EXECUTE", 0.0, 1.0, 1});
  view.on_clock({500, 10.0, true});
  EXPECT_FALSE(view.complete());
  run(view, 0.0, 5.0);
  EXPECT_TRUE(view.complete());
  const Snapshot s = view.snapshot(5.0);
  ASSERT_EQ(s.uavs.size(), 5u);
  for (const UavSnapshot& u : s.uavs) {
    EXPECT_EQ(u.status, UavStatus::kLive) << u.id;
    EXPECT_EQ(u.state, "EXECUTING");
    EXPECT_EQ(u.is_central, u.id == 1);
    EXPECT_TRUE(u.in_mission);
    // 5 Hz heartbeats (at .1, .3, ...) and 50 Hz odometry over (3, 5].
    EXPECT_NEAR(u.heartbeat_rate_hz, 5.0, 1e-9) << u.id;
    EXPECT_NEAR(u.odometry_rate_hz, 50.0, 1e-9) << u.id;
    EXPECT_NEAR(*u.heartbeat_age_s, 0.1, 1e-9);
    EXPECT_NEAR(*u.odometry_age_s, 0.0, 1e-9);
    EXPECT_NEAR(*u.speed_mps, 5.0, 1e-12);
    EXPECT_DOUBLE_EQ(*u.odometry_stamp, 5.0);
    EXPECT_TRUE(u.position->isApprox(square_mission().slots[u.id - 1].offset + centre_));
    EXPECT_FALSE(u.trajectory_age_s.has_value());
  }
  EXPECT_EQ(s.swarm.central_id, 1);
  EXPECT_EQ(s.swarm.mission_id, 7u);
  EXPECT_EQ(s.swarm.live, 5);
  EXPECT_EQ(s.swarm.lost, 0);
  EXPECT_NEAR(*s.swarm.formation_laplacian, 0.0, 1e-12);
  EXPECT_EQ(s.swarm.formation_members, 5);
  EXPECT_NEAR(*find(s, 3).formation_deviation_m, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(*s.swarm.mission_time, 9.0);  // sim 10 s, EXECUTE effective at 1 s
  EXPECT_EQ(s.swarm.last_command, "EXECUTE");
  EXPECT_TRUE(s.alerts.empty()) << s.alerts.front().kind << " " << s.alerts.front().detail;
}

TEST_F(MonitorSwarmView, SilentUavIsLostAfterTheThresholdAndOthersStayLive) {
  SwarmView view(params_, 171, 0.0);
  view.on_mission(square_mission());
  // UAV 3's last heartbeat is at 2.1 s.
  run(view, 0.0, 3.0, {{3, 2.2}});
  Snapshot s = view.snapshot(3.0);
  EXPECT_EQ(find(s, 3).status, UavStatus::kLive);  // age 0.9 s < 1 s
  EXPECT_EQ(count_alerts(s, "uav_lost"), 0);
  run(view, 3.01, 3.2, {{3, 2.2}});
  s = view.snapshot(3.2);
  const UavSnapshot& lost = find(s, 3);
  EXPECT_EQ(lost.status, UavStatus::kLost);
  EXPECT_EQ(lost.lost_reasons, std::vector<std::string>{"heartbeat_timeout"});
  EXPECT_EQ(count_alerts(s, "uav_lost", 3), 1);
  EXPECT_EQ(count_alerts(s, "uav_lost"), 1);
  EXPECT_EQ(s.swarm.lost, 1);
  EXPECT_EQ(s.swarm.live, 4);
  // The lost UAV leaves the formation error.
  EXPECT_EQ(s.swarm.formation_members, 4);
  EXPECT_FALSE(find(s, 3).formation_deviation_m.has_value());
}

TEST_F(MonitorSwarmView, LivelinessLostMarksTheUavOfThatWriter) {
  SwarmView view(params_, 171, 0.0);
  run(view, 0.0, 1.0);
  view.on_liveliness({1000 + 4, false});
  Snapshot s = view.snapshot(1.0);
  EXPECT_EQ(find(s, 4).status, UavStatus::kLost);
  EXPECT_EQ(find(s, 4).lost_reasons, std::vector<std::string>{"liveliness_lost"});
  EXPECT_EQ(find(s, 5).status, UavStatus::kLive);
  view.on_liveliness({1000 + 4, true});
  EXPECT_EQ(find(view.snapshot(1.0), 4).status, UavStatus::kLive);
  // A restarted agent (new writer) is live again even if the old writer died
  // and simworld declared the old process failed.
  view.on_liveliness({1000 + 4, false});
  view.on_sim_event(failed_event(4, 12.0));
  EXPECT_EQ(find(view.snapshot(1.0), 4).lost_reasons,
            (std::vector<std::string>{"liveliness_lost", "sim_failed"}));
  HeartbeatInput restarted = heartbeat(4, 1);
  restarted.writer_handle = 9999;
  view.on_heartbeat(restarted, 1.05);
  EXPECT_EQ(find(view.snapshot(1.1), 4).status, UavStatus::kLive);
}

TEST_F(MonitorSwarmView, MissionUavNeverSeenIsLostAfterTheDiscoveryGrace) {
  SwarmView view(params_, 171, 0.0);
  view.on_mission(square_mission());
  run(view, 0.0, 1.5, {{2, -1.0}});
  EXPECT_FALSE(view.complete());
  Snapshot s = view.snapshot(1.5);
  EXPECT_EQ(find(s, 2).status, UavStatus::kUnseen);
  EXPECT_EQ(find(s, 2).state, "UNKNOWN");
  EXPECT_EQ(count_alerts(s, "uav_lost"), 0);
  s = view.snapshot(params_.heartbeat_lost_s + kDiscoveryGraceS + 0.01);
  EXPECT_EQ(find(s, 2).status, UavStatus::kLost);
  EXPECT_EQ(find(s, 2).lost_reasons, std::vector<std::string>{"never_seen"});
}

TEST_F(MonitorSwarmView, SlowOdometryRaisesRateAlertOnlyAfterAFullWindow) {
  SwarmView view(params_, 171, 0.0);
  run(view, 0.0, 1.5, {}, 5);  // 10 Hz < 20 Hz
  // Seen for 1.4 s only (< 2 s window): no verdict yet.
  EXPECT_EQ(count_alerts(view.snapshot(1.5), "rate_low"), 0);
  run(view, 1.51, 4.0, {}, 5);
  const Snapshot s = view.snapshot(4.0);
  EXPECT_EQ(count_alerts(s, "rate_low"), 5);
  for (const Alert& a : s.alerts) {
    if (a.kind != "rate_low") continue;
    EXPECT_EQ(a.topic, "swarm/odometry");
    EXPECT_NEAR(*a.value, 10.0, 1e-9);
    EXPECT_DOUBLE_EQ(*a.threshold, 20.0);
  }
}

TEST_F(MonitorSwarmView, OdometryRateNotJudgedOnTheGround) {
  SwarmView view(params_, 171, 0.0);
  // Heartbeats at 5 Hz, odometry at 1 Hz (as agents send it while waiting
  // for EXECUTE), for UAVs 1 and 2, over ticks of 0.1 s.
  auto feed = [&](int from_k, int to_k, const std::string& state) {
    for (int k = from_k; k <= to_k; ++k) {
      const double t = 0.1 * k;
      for (uint16_t id = 1; id <= 2; ++id) {
        if (k % 2 == 0) view.on_heartbeat(heartbeat(id, static_cast<uint32_t>(k), state), t);
        if (k % 10 == 0) view.on_odometry({id, t, {0, 0, 0}, {0, 0, 0}}, t);
      }
    }
  };
  feed(0, 40, "MISSION_RECEIVED");
  EXPECT_EQ(count_alerts(view.snapshot(4.0), "rate_low"), 0);
  // Flying: TAKEOFF since 4.2 s. Not judged before a whole window in it...
  feed(41, 61, "TAKEOFF");
  EXPECT_EQ(count_alerts(view.snapshot(6.1), "rate_low"), 0);
  // ...then the same 1 Hz is an alert for both.
  feed(62, 70, "TAKEOFF");
  const Snapshot s = view.snapshot(7.0);
  EXPECT_EQ(count_alerts(s, "rate_low", 1), 1);
  EXPECT_EQ(count_alerts(s, "rate_low"), 2);
}

TEST_F(MonitorSwarmView, TrajectoryRateCheckedOnlyWhileExecuting) {
  params_.min_trajectory_rate_hz = 1.0;
  SwarmView view(params_, 171, 0.0);
  run(view, 0.0, 4.0);  // EXECUTING, no trajectory at all
  EXPECT_EQ(count_alerts(view.snapshot(4.0), "rate_low"), 5);
  for (uint16_t id = 1; id <= 5; ++id) {
    for (double t = 0.1; t <= 4.0; t += 0.25) view.on_trajectory({id, 1, t}, t);
  }
  const Snapshot s = view.snapshot(4.0);
  EXPECT_EQ(count_alerts(s, "rate_low"), 0);
  EXPECT_NEAR(find(s, 2).trajectory_rate_hz, 4.0, 1e-9);
}

TEST_F(MonitorSwarmView, CentralRoleAlerts) {
  SwarmView view(params_, 171, 0.0);
  view.on_mission(square_mission());
  view.on_command({7, "EXECUTE", 0.0, 1.0, 1});
  run(view, 0.0, 1.0, {{1, -1.0}});  // the central never speaks
  Snapshot s = view.snapshot(1.0);
  EXPECT_FALSE(s.swarm.central_id.has_value());
  EXPECT_EQ(count_alerts(s, "no_central"), 1);
  HeartbeatInput second = heartbeat(2, 99);
  second.is_central = true;
  view.on_heartbeat(second, 1.0);
  HeartbeatInput third = heartbeat(3, 99);
  third.is_central = true;
  view.on_heartbeat(third, 1.0);
  s = view.snapshot(1.0);
  EXPECT_EQ(count_alerts(s, "several_central"), 1);
  EXPECT_EQ(count_alerts(s, "no_central"), 0);
}

TEST_F(MonitorSwarmView, DeadlineMissIsAttributedToItsInstance) {
  SwarmView view(params_, 171, 0.0);
  run(view, 0.0, 1.0);
  view.on_deadline_missed({2000 + 5}, 1.0);
  view.on_deadline_missed({424242}, 1.0);  // unknown instance: ignored
  Snapshot s = view.snapshot(1.0);
  EXPECT_EQ(find(s, 5).deadline_missed, 1u);
  EXPECT_EQ(count_alerts(s, "deadline_missed", 5), 1);
  EXPECT_EQ(count_alerts(s, "deadline_missed"), 1);
  run(view, 1.01, 4.0);
  EXPECT_EQ(count_alerts(view.snapshot(4.0), "deadline_missed"), 0);  // old news after a window
}

TEST_F(MonitorSwarmView, SimFailedEventMarksTheUavLost) {
  SwarmView view(params_, 171, 0.0);
  run(view, 0.0, 1.0);
  view.on_sim_event(failed_event(2, 12.0));
  EXPECT_EQ(find(view.snapshot(1.0), 2).lost_reasons, std::vector<std::string>{"sim_failed"});
  EXPECT_TRUE(find(view.snapshot(1.0), 2).failed_by_sim);
}

TEST_F(MonitorSwarmView, ProgressFollowsTheHeartbeatCentral) {
  SwarmView view(params_, 171, 0.0);
  view.on_mission(square_mission());
  view.on_command({7, "EXECUTE", 0.0, 0.0, 1});
  centre_ = {0.0, 0.0, 2.0};
  run(view, 0.0, 0.5);
  EXPECT_EQ(view.snapshot(0.5).swarm.pois_passed, 0);
  // The central (UAV 1, offset 0) reaches POI 3 at (6, 0, 2).
  centre_ = {6.0, 0.2, 2.0};
  run(view, 0.51, 1.0);
  const Snapshot s = view.snapshot(1.0);
  EXPECT_EQ(s.swarm.pois_passed, 1);
  EXPECT_EQ(s.swarm.pois_total, 1);
  EXPECT_DOUBLE_EQ(*s.swarm.progress, 1.0);
  EXPECT_EQ(s.swarm.pois_in_window, 1);
}

TEST_F(MonitorSwarmView, DdsGraphAndMismatches) {
  SwarmView view(params_, 171, 0.0);
  view.on_participant({"p1", "vm", "agent", 101, false});
  view.on_participant({"p2", "vm", "swarm-monitor", 202, true});
  EndpointQos offered;
  offered.reliability = EndpointQos::Reliability::kReliable;
  offered.deadline_s = 5.0;
  EndpointQos requested = offered;
  requested.deadline_s = 1.0;
  view.on_endpoint({"w1", "p1", "swarm/heartbeat", "swarm_msgs::Heartbeat", true, offered});
  view.on_endpoint({"w2", "p1", "swarm/odometry", "swarm_msgs::Odometry", true, offered});
  view.on_endpoint({"r1", "p2", "swarm/heartbeat", "swarm_msgs::Heartbeat", false, requested});
  view.set_own_readers({{"swarm/heartbeat", 3, "uav_id 99 out of range", 1, "DEADLINE", 0}});
  Snapshot s = view.snapshot(1.0);
  ASSERT_EQ(s.dds.participants.size(), 2u);
  EXPECT_EQ(s.dds.participants[0].info.process, "agent");
  EXPECT_EQ(s.dds.participants[0].writes,
            (std::vector<std::string>{"swarm/heartbeat", "swarm/odometry"}));
  EXPECT_EQ(s.dds.participants[1].reads, std::vector<std::string>{"swarm/heartbeat"});
  EXPECT_EQ(s.dds.endpoints, 3);
  ASSERT_EQ(s.dds.qos_mismatches.size(), 1u);
  EXPECT_EQ(s.dds.qos_mismatches[0].policies, std::vector<std::string>{"DEADLINE"});
  EXPECT_EQ(s.dds.rejected_samples, 3u);
  EXPECT_EQ(count_alerts(s, "qos_mismatch"), 1);
  EXPECT_EQ(count_alerts(s, "qos_incompatible"), 1);
  EXPECT_EQ(count_alerts(s, "samples_rejected"), 1);
  view.on_endpoint_gone("w1");
  view.on_participant_gone("p2");
  s = view.snapshot(1.0);
  EXPECT_EQ(s.dds.participants.size(), 1u);
  EXPECT_TRUE(s.dds.qos_mismatches.empty());
}

}  // namespace
}  // namespace swarm::monitor
