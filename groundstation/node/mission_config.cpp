#include "mission_config.hpp"

namespace swarm::groundstation {

void MissionConfig::load(const ConfigNode& node) {
  int id = static_cast<int>(mission_id);
  node.read("mission_id", id, Bounds<int>{1, 1 << 30});
  mission_id = static_cast<uint32_t>(id);
  node.read("cruise_speed_mps", cruise_speed_mps, Bounds<double>{0.1, 30.0});
  node.read("flight_time_budget_s", flight_time_budget_s, Bounds<double>{1.0, 1.0e5});
  node.read("formation_scale_m", formation_scale_m, Bounds<double>{0.5, 100.0});
  uint32_t next_id = 1;
  for (const ConfigNode& w : node.child_list("waypoints")) {
    RouteWaypoint rw;
    rw.poi_id = next_id++;
    w.require("position", rw.position, Bounds<double>{-1.0e4, 1.0e4});
    w.read("service_time_s", rw.service_time_s, Bounds<double>{0.0, 3600.0});
    w.read("window_open_s", rw.window_open_s, Bounds<double>{0.0, 1.0e6});
    w.read("window_close_s", rw.window_close_s, Bounds<double>{0.0, 1.0e6});
    w.reject_unknown_keys();
    if (rw.window_close_s < rw.window_open_s) w.fail("window_close_s", "is before window_open_s");
    waypoints.push_back(rw);
  }
  node.reject_unknown_keys();
}

void DispatchParams::load(const ConfigNode& node) {
  node.read("ready_timeout_s", ready_timeout_s, Bounds<double>{0.1, 3600.0});
  node.read("execute_margin_s", execute_margin_s, Bounds<double>{0.0, 600.0});
  node.read("progress_period_s", progress_period_s, Bounds<double>{0.1, 3600.0});
  node.read("heartbeat_timeout_s", heartbeat_timeout_s, Bounds<double>{0.1, 600.0});
  node.reject_unknown_keys();
}

}  // namespace swarm::groundstation
