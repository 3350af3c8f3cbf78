// swarm-monitor: a passive DDS observer of the swarm. It joins the
// domain with readers only and shows, per UAV, role, FSM state, position,
// speed, heartbeat/odometry/trajectory rates and ages, formation error and
// flight time left; for the swarm the mission, its progress and the formation
// error; for DDS the participants and endpoints (host, process, pid) and QoS
// mismatches; and alerts. docs/monitor.md describes the output.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <optional>

#include "monitor_node.hpp"
#include "swarm/common/shutdown.hpp"
#include "swarm/monitor/render.hpp"

namespace {

void print(const swarm::monitor::Snapshot& snap, bool json, bool clear_screen) {
  if (json) {
    std::cout << swarm::monitor::to_json(snap).dump() << std::endl;
  } else {
    std::cout << swarm::monitor::render_table(snap, clear_screen) << std::flush;
  }
}

}  // namespace

int main(int argc, char** argv) {
  swarm::ShutdownSignal shutdown;
  CLI::App app{
      "swarm-monitor: passive DDS observer of the swarm. Shows per UAV role, FSM state, position, "
      "speed, "
      "rates and ages, formation error, flight time left; mission progress; DDS participants, "
      "endpoints and "
      "QoS mismatches; alerts. Refreshing terminal view, or JSON lines with --json "
      "(docs/monitor.md)."};
  std::string config_path;
  unsigned domain_id = 0;
  bool once = false;
  bool json = false;
  bool no_clear = false;
  std::optional<double> window_s;
  std::optional<double> period_s;
  std::optional<double> discovery_wait_s;
  std::optional<double> heartbeat_lost_s;
  std::optional<int> max_id;
  double duration_s = 0.0;
  app.add_option("--config", config_path,
                 "Monitor parameters, YAML (docs/monitor.md); defaults when absent");
  app.add_option("--domain-id", domain_id, "DDS domain id")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  app.add_flag("--once", once, "Print one snapshot after a bounded discovery wait and exit");
  app.add_flag("--json", json,
               "Print one JSON object per refresh, one per line, instead of the table");
  app.add_flag("--no-clear", no_clear, "Do not clear the terminal between two tables (for logs)");
  app.add_option("--window", window_s, "Sliding window of the rates, s (rate_window_s)")
      ->check(CLI::Range(0.1, 60.0));
  app.add_option("--period", period_s, "Refresh period, s (refresh_period_s)")
      ->check(CLI::Range(0.05, 60.0));
  app.add_option("--discovery-wait", discovery_wait_s,
                 "Longest observation before a --once snapshot, s")
      ->check(CLI::Range(0.0, 600.0));
  app.add_option("--heartbeat-lost", heartbeat_lost_s,
                 "Heartbeat age at which a UAV is lost, s (heartbeat_lost_s)")
      ->check(CLI::Range(0.05, 600.0));
  app.add_option("--duration", duration_s, "Stop after this many seconds (0: until Ctrl-C)")
      ->check(CLI::Range(0.0, 1.0e6))
      ->capture_default_str();
  app.add_option("--max-id", max_id, "Largest UAV id accepted; samples with other ids are rejected")
      ->check(CLI::Range(1, 64));
  CLI11_PARSE(app, argc, argv);
  try {
    swarm::monitor::MonitorParams params;
    if (!config_path.empty()) params.load(swarm::ConfigNode::load_file(config_path));
    if (window_s) params.rate_window_s = *window_s;
    if (period_s) params.refresh_period_s = *period_s;
    if (discovery_wait_s) params.discovery_wait_s = *discovery_wait_s;
    if (heartbeat_lost_s) params.heartbeat_lost_s = *heartbeat_lost_s;
    if (max_id) params.max_uav_id = *max_id;
    params.validate();

    swarm::monitor::MonitorNode node(domain_id, params, shutdown);
    if (once) {
      // One rate window at least (rates need it), then until every UAV of the
      // mission is seen, bounded by the discovery wait (and --duration).
      double max_s = std::max(params.rate_window_s, params.discovery_wait_s);
      if (duration_s > 0.0) max_s = std::min(max_s, duration_s);
      node.collect_for_snapshot(std::min(params.rate_window_s, max_s), max_s);
      print(node.snapshot(), json, false);
      return 0;
    }
    double next_s = 0.0;
    while (!shutdown.requested()) {
      next_s += params.refresh_period_s;
      if (duration_s > 0.0) next_s = std::min(next_s, duration_s);
      node.collect_until(next_s);
      print(node.snapshot(), json, !no_clear);
      if (duration_s > 0.0 && node.now_s() >= duration_s) break;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "swarm-monitor: " << e.what() << std::endl;
    return 2;
  }
}
