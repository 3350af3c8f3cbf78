// Parameters of swarm-console: where it listens, who may command, how often
// it pushes the swarm's state and how much history the page gets. Loaded
// from YAML (docs/console.md lists every key); the command line may override
// the address, port, token and web root.
#pragma once

#include <string>

#include "swarm/common/config.hpp"
#include "swarm/monitor/params.hpp"

namespace swarm::console {

struct ConsoleParams {
  // IPv4 address the HTTP server binds to. Loopback (127.0.0.0/8) by default:
  // the console can send commands to the swarm, so any other address needs an
  // access token (validate()).
  std::string bind_address = "127.0.0.1";
  // TCP port; 0 lets the system choose one (the console prints it).
  int port = 8620;
  // Shared secret every /api request must carry when set (header
  // "Authorization: Bearer TOKEN", or "?token=TOKEN" for the event stream,
  // which browsers open without headers). Empty: no token, loopback only.
  std::string access_token;
  // Folder of the page (index.html, console.js, console.css).
  std::string web_root;
  // s wall between two state pushes to the page: 10 Hz follows the
  // odometry's 20 Hz (simulated) closely enough for a map view.
  double push_period_s = 0.1;
  // Trail of each UAV: a point is kept when the UAV has moved this far from
  // the previous one, at most trail_points points (600 x 0.25 m = 150 m, about
  // the paper mission's path length).
  double trail_spacing_m = 0.25;
  int trail_points = 600;
  // Newest entries of the event log kept and sent.
  int event_log_size = 200;
  // Longest simultaneous event streams (one server thread each).
  int max_stream_clients = 8;
  // Command timing: simulated margin before the command takes effect, wall
  // wait for the agents (the values of `groundstation command`).
  double command_margin_s = 0.5;
  double command_wait_s = 5.0;
  // s (console, wall): the window over which each UAV's heartbeat loss is
  // counted (link_quality.hpp); the agents send about 5 heartbeats per
  // second, so 10 s judges some 50.
  double link_window_s = 10.0;
  // The observation part (rates, loss threshold, arrival radius).
  monitor::MonitorParams monitor;

  // Reads the keys; 'monitor' is a sub-mapping with the monitor's keys.
  void load(const ConfigNode& node);
  // Throws ConfigError: a non-loopback or unparsable bind address without a
  // token, a token shorter than kMinTokenLength or with characters outside
  // [A-Za-z0-9._~-], a missing web root.
  void validate() const;
};

// Characters: long enough that guessing is hopeless (16 of 66 symbols is
// about 96 bits), short enough to paste.
inline constexpr int kMinTokenLength = 16;

}  // namespace swarm::console
