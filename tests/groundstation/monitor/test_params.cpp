#include <gtest/gtest.h>

#include "swarm/monitor/params.hpp"

namespace swarm::monitor {
namespace {

MonitorParams load(const std::string& yaml) {
  MonitorParams p;
  p.load(ConfigNode::from_string(yaml, "test.yaml"));
  return p;
}

TEST(MonitorParams, DefaultsAreValid) {
  MonitorParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_NO_THROW(load(""));
  // The integration tests' helper runs `--once --window 1.0`.
  p.rate_window_s = 1.0;
  EXPECT_NO_THROW(p.validate());
}

TEST(MonitorParams, ShippedConfigFileHoldsTheDefaults) {
  MonitorParams p;
  p.load(ConfigNode::load_file(std::string(SWARM_SOURCE_DIR) +
                               "/groundstation/monitor/config/monitor.yaml"));
  const MonitorParams d;
  EXPECT_DOUBLE_EQ(p.refresh_period_s, d.refresh_period_s);
  EXPECT_DOUBLE_EQ(p.rate_window_s, d.rate_window_s);
  EXPECT_DOUBLE_EQ(p.discovery_wait_s, d.discovery_wait_s);
  EXPECT_DOUBLE_EQ(p.heartbeat_lost_s, d.heartbeat_lost_s);
  EXPECT_DOUBLE_EQ(p.min_heartbeat_rate_hz, d.min_heartbeat_rate_hz);
  EXPECT_DOUBLE_EQ(p.min_odometry_rate_hz, d.min_odometry_rate_hz);
  EXPECT_DOUBLE_EQ(p.min_trajectory_rate_hz, d.min_trajectory_rate_hz);
  EXPECT_DOUBLE_EQ(p.arrival_radius_m, d.arrival_radius_m);
  EXPECT_EQ(p.max_uav_id, d.max_uav_id);
}

TEST(MonitorParams, ReadsEveryKey) {
  const MonitorParams p = load(
      "refresh_period_s: 0.5\nrate_window_s: 4.0\ndiscovery_wait_s: 6.0\nheartbeat_lost_s: 2.0\n"
      "min_heartbeat_rate_hz: 1.0\nmin_odometry_rate_hz: 10.0\nmin_trajectory_rate_hz: 0.5\n"
      "arrival_radius_m: 2.0\nmax_uav_id: 10\n");
  EXPECT_DOUBLE_EQ(p.refresh_period_s, 0.5);
  EXPECT_DOUBLE_EQ(p.rate_window_s, 4.0);
  EXPECT_DOUBLE_EQ(p.discovery_wait_s, 6.0);
  EXPECT_DOUBLE_EQ(p.heartbeat_lost_s, 2.0);
  EXPECT_DOUBLE_EQ(p.min_heartbeat_rate_hz, 1.0);
  EXPECT_DOUBLE_EQ(p.min_odometry_rate_hz, 10.0);
  EXPECT_DOUBLE_EQ(p.min_trajectory_rate_hz, 0.5);
  EXPECT_DOUBLE_EQ(p.arrival_radius_m, 2.0);
  EXPECT_EQ(p.max_uav_id, 10);
}

TEST(MonitorParams, RejectsTyposOutOfRangeAndInconsistentValues) {
  EXPECT_THROW(load("heartbeat_lost: 1.0\n"), ConfigError);
  EXPECT_THROW(load("heartbeat_lost_s: -1.0\n"), ConfigError);
  EXPECT_THROW(load("max_uav_id: 100\n"), ConfigError);
  EXPECT_THROW(load("rate_window_s: fast\n"), ConfigError);
  // 0.2 Hz cannot be measured over a 2 s window.
  EXPECT_THROW(load("min_odometry_rate_hz: 0.2\n"), ConfigError);
  try {
    load("min_trajectory_rate_hz: 0.1\nrate_window_s: 1.0\n");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("min_trajectory_rate_hz"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarm::monitor
