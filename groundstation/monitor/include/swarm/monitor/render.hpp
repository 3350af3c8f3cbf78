// The monitor's two outputs: one JSON object per refresh (schema in
// docs/monitor.md, "swarm-monitor/1") and a plain-text table for a terminal.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "swarm/monitor/snapshot.hpp"

namespace swarm::monitor {

// Identifies the JSON layout; bumped when a field changes meaning.
inline constexpr const char* kJsonSchema = "swarm-monitor/1";

nlohmann::json to_json(const Snapshot& snapshot);

// The terminal view: swarm line, one row per UAV, DDS participants, alerts.
// `clear_screen` prefixes the ANSI "home + clear" sequence.
std::string render_table(const Snapshot& snapshot, bool clear_screen);

}  // namespace swarm::monitor
