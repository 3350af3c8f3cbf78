#include "swarm/console/params.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "swarm/console/access.hpp"

namespace swarm::console {

namespace {

// m: a height band beyond this is no map of an area a UAV flies in (the
// live map refuses voxels beyond 10 km: LiveMapParams).
constexpr double kMaxAbsHeight_m = 1.0e4;

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g m", v);
  return buf;
}

}  // namespace

void ExploredLayerParams::load(const ConfigNode& node) {
  node.read("enabled", enabled);
  node.read("period_s", period_s, Bounds<double>{0.05, 600.0});
  node.read("max_cells_per_push", max_cells_per_push, Bounds<int>{1, 100000});
  node.read("max_cells", max_cells, Bounds<int>{1, 1000000});
  node.read("min_z_m", min_z_m, Bounds<double>{-kMaxAbsHeight_m, kMaxAbsHeight_m});
  node.read("max_z_m", max_z_m, Bounds<double>{-kMaxAbsHeight_m, kMaxAbsHeight_m});
  node.reject_unknown_keys();
  if (!(min_z_m < max_z_m)) {
    node.fail("min_z_m", "must be below max_z_m (" + metres(max_z_m) + "), got " + metres(min_z_m));
  }
}

void ExploredLayerParams::validate() const {
  if (!(period_s > 0.0) || max_cells_per_push < 1 || max_cells < 1) {
    throw ConfigError(
        "explored.period_s must be > 0, explored.max_cells_per_push and explored.max_cells >= 1");
  }
  if (!(std::isfinite(min_z_m) && std::isfinite(max_z_m) && min_z_m < max_z_m)) {
    throw ConfigError("explored.min_z_m (" + metres(min_z_m) +
                      ") must be below explored.max_z_m (" + metres(max_z_m) + ")");
  }
}

void ConsoleParams::load(const ConfigNode& node) {
  node.read("bind_address", bind_address);
  node.read("port", port, Bounds<int>{0, 65535});
  node.read("access_token", access_token);
  node.read("web_root", web_root);
  node.read("push_period_s", push_period_s, Bounds<double>{0.02, 10.0});
  node.read("trail_spacing_m", trail_spacing_m, Bounds<double>{0.01, 100.0});
  node.read("trail_points", trail_points, Bounds<int>{0, 100000});
  node.read("event_log_size", event_log_size, Bounds<int>{1, 100000});
  node.read("max_stream_clients", max_stream_clients, Bounds<int>{1, 256});
  node.read("command_margin_s", command_margin_s, Bounds<double>{0.0, 600.0});
  node.read("command_wait_s", command_wait_s, Bounds<double>{0.1, 600.0});
  node.read("link_window_s", link_window_s, Bounds<double>{0.5, 3600.0});
  if (const std::optional<ConfigNode> m = node.optional_child("monitor")) monitor.load(*m);
  if (const std::optional<ConfigNode> e = node.optional_child("explored")) explored.load(*e);
  node.reject_unknown_keys();
}

void ConsoleParams::validate() const {
  const std::optional<bool> loopback = is_loopback_ipv4(bind_address);
  if (!loopback) {
    throw ConfigError("bind_address '" + bind_address + "' is not a dotted-quad IPv4 address");
  }
  if (port < 0 || port > 65535) {
    throw ConfigError("port " + std::to_string(port) + " is outside [0, 65535]");
  }
  if (!access_token.empty()) {
    if (static_cast<int>(access_token.size()) < kMinTokenLength) {
      throw ConfigError("access_token has " + std::to_string(access_token.size()) +
                        " characters; at least " + std::to_string(kMinTokenLength) +
                        " are required");
    }
    if (!token_charset_ok(access_token)) {
      throw ConfigError("access_token may hold only the characters A-Z a-z 0-9 . _ ~ -");
    }
  } else if (!*loopback) {
    throw ConfigError("bind_address '" + bind_address +
                      "' is not loopback: the console sends commands to the swarm, so an "
                      "access_token (--token-file) is required to listen there");
  }
  if (web_root.empty()) throw ConfigError("web_root is not set");
  if (!std::filesystem::is_regular_file(std::filesystem::path(web_root) / "index.html")) {
    throw ConfigError("web_root '" + web_root + "' holds no index.html");
  }
  if (push_period_s <= 0.0 || trail_spacing_m <= 0.0 || trail_points < 0 || event_log_size < 1 ||
      max_stream_clients < 1 || !(link_window_s > 0.0)) {
    throw ConfigError(
        "push_period_s, trail_spacing_m and link_window_s must be > 0, trail_points >= 0, "
        "event_log_size and max_stream_clients >= 1");
  }
  monitor.validate();
  explored.validate();
}

}  // namespace swarm::console
