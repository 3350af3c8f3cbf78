// Parameters of swarm-console: where it listens, who may command, how often
// it pushes the swarm's state and how much history the page gets. Loaded
// from YAML (docs/console.md lists every key); the command line may override
// the address, port, token and web root.
#pragma once

#include <string>

#include "swarm/common/config.hpp"
#include "swarm/monitor/params.hpp"

namespace swarm::console {

// The explored-map layer of the page (explored_layer.hpp): the swarm's
// swarm/map_update samples fused as the ground station does, drawn as
// occupied columns at the map's leaf size.
struct ExploredLayerParams {
  // Off: the console fuses nothing and the page has no explored layer.
  bool enabled = true;
  // s (console clock, wall) between two projections of the live map to
  // columns: the agents send an update every 0.5 s of simulated time, and a
  // map drawn once a second follows them closely enough for an operator.
  double period_s = 1.0;
  // Columns added, changed or removed in one push at most; the rest follow
  // in the next pushes. At most 17 bytes of JSON a column (indices of four
  // digits and a sign) and 10 pushes a second, 500 bound the layer's
  // stream to 85 kB/s per page.
  int max_cells_per_push = 500;
  // Columns drawn at most (the full state's layer); beyond them new columns
  // are counted, not drawn. 20000 columns of 0.4 m are 3200 m^2 of obstacle.
  int max_cells = 20000;
  // m, ENU z: a leaf is drawn when its centre lies in [min_z_m, max_z_m].
  // The agents' cameras see the ground, which makes its leaf layer occupied
  // wherever they looked; 0.5 m leaves out the layers [-0.4, 0.4) m around a
  // ground at z = 0 (at 0.4 m leaves) and keeps every obstacle above.
  double min_z_m = 0.5;
  double max_z_m = 100.0;

  void load(const ConfigNode& node);
  // Throws ConfigError: min_z_m not below max_z_m, a count or period out of
  // range.
  void validate() const;
};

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
  // The explored-map layer ('explored' sub-mapping).
  ExploredLayerParams explored;

  // Reads the keys; 'monitor' is a sub-mapping with the monitor's keys,
  // 'explored' one with ExploredLayerParams'.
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
