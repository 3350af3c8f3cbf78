#include "swarm/console/params.hpp"

#include <filesystem>

#include "swarm/console/access.hpp"

namespace swarm::console {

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
}

}  // namespace swarm::console
