// spdlog set-up shared by every executable: one console sink (stderr) and an
// optional file sink, a pattern with the process name, flush on warnings.
#pragma once

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace swarm {

struct LoggingOptions {
  std::string process_name;   // e.g. "agent-3"
  std::string level = "info"; // trace, debug, info, warn, error, critical, off
  std::string file;           // empty: console only
};

// Creates the logger, makes it spdlog's default and returns it. Throws
// ConfigError on an unknown level or an unwritable file.
std::shared_ptr<spdlog::logger> setup_logging(const LoggingOptions& options);

// The valid names for LoggingOptions::level, for --help texts.
const char* log_level_names();

}  // namespace swarm
