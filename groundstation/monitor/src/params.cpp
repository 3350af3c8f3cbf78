#include "swarm/monitor/params.hpp"

#include <string>

namespace swarm::monitor {

void MonitorParams::load(const ConfigNode& node) {
  node.read("refresh_period_s", refresh_period_s, Bounds<double>{0.05, 60.0});
  node.read("rate_window_s", rate_window_s, Bounds<double>{0.1, 60.0});
  node.read("discovery_wait_s", discovery_wait_s, Bounds<double>{0.0, 600.0});
  node.read("heartbeat_lost_s", heartbeat_lost_s, Bounds<double>{0.05, 600.0});
  node.read("min_heartbeat_rate_hz", min_heartbeat_rate_hz, Bounds<double>{0.0, 1.0e4});
  node.read("min_odometry_rate_hz", min_odometry_rate_hz, Bounds<double>{0.0, 1.0e4});
  node.read("min_trajectory_rate_hz", min_trajectory_rate_hz, Bounds<double>{0.0, 1.0e4});
  node.read("arrival_radius_m", arrival_radius_m, Bounds<double>{0.01, 100.0});
  node.read("max_uav_id", max_uav_id, Bounds<int>{1, 64});
  node.reject_unknown_keys();
  validate();
}

void MonitorParams::validate() const {
  // A rate below 1/window cannot be told from "no sample in the window": the
  // alert would fire on a healthy but slow stream.
  auto check_rate = [&](const char* name, double rate_hz) {
    if (rate_hz > 0.0 && rate_hz * rate_window_s < 1.0) {
      throw ConfigError(std::string(name) + " = " + std::to_string(rate_hz) +
                        " Hz is below one sample per rate window (rate_window_s = " +
                        std::to_string(rate_window_s) + " s): lengthen the window");
    }
  };
  check_rate("min_heartbeat_rate_hz", min_heartbeat_rate_hz);
  check_rate("min_odometry_rate_hz", min_odometry_rate_hz);
  check_rate("min_trajectory_rate_hz", min_trajectory_rate_hz);
  if (refresh_period_s <= 0.0 || rate_window_s <= 0.0 || heartbeat_lost_s <= 0.0) {
    throw ConfigError("refresh_period_s, rate_window_s and heartbeat_lost_s must be > 0");
  }
}

}  // namespace swarm::monitor
