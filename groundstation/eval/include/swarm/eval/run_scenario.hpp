// The per-run copy of a scenario: the evaluation never edits the scenario
// file (config/scenarios/ belongs to its authors); each run gets its own
// <run_dir>/scenario.yaml with
//   - every file path made absolute (world, vehicle, mission.poi_file,
//     evaluation.world_generator), so the copy works from any folder;
//   - `world` replaced by the run's generated world, when there is one;
//   - simworld.simulation.seed set to the run's seed (noise and gust streams);
//   - agent.map_share.enabled set when the evaluation overrides it
//     (swarm-eval --map-share on|off: collective perception on or off).
#pragma once

#include <optional>
#include <string>

namespace swarm::eval {

// Throws ConfigError when the source cannot be read or the copy not written.
void write_run_scenario(const std::string& source_scenario, const std::string& world_file,
                        unsigned seed, const std::string& out_path,
                        std::optional<bool> map_share = std::nullopt);

}  // namespace swarm::eval
