// agent: the software of one UAV (state, mission state machine, flight
// control, swarm link), over DDS.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <optional>

#include "agent_node.hpp"
#include "swarm/common/logging.hpp"

int main(int argc, char** argv) {
  // First, before any thread exists (see shutdown.hpp).
  swarm::ShutdownSignal shutdown;
  const auto started = std::chrono::steady_clock::now();

  CLI::App app{
      "agent: runs one UAV of the swarm. It answers simworld's clock with rotor commands, "
      "publishes odometry, its local trajectory and heartbeats keyed by its UAV id, and follows "
      "the ground station's mission and commands."};
  int id = 0;
  std::string config = "config/scenarios/default.yaml";
  std::string mode = "lockstep";
  std::optional<int> agents;
  unsigned domain_id = 0;
  swarm::LoggingOptions log;
  swarm::agent::AgentOutputFiles files;
  app.add_option("-i,--id", id, "UAV id of this agent (1..swarm.count of the scenario)")
      ->required()
      ->check(CLI::Range(1, 64));
  app.add_option("-c,--config", config,
                 "Scenario YAML file (its 'agent' section configures this process)")
      ->capture_default_str();
  app.add_option("--agents", agents,
                 "Number of UAVs in the swarm (overrides swarm.count of the scenario)")
      ->check(CLI::Range(1, 64));
  app.add_option("--mode", mode,
                 "Clock mode of the simulation: lockstep or realtime (must match simworld)")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  app.add_option("--domain-id", domain_id, "DDS domain id")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  app.add_option("--reference-log", files.reference_log,
                 "Write per-tick references and estimates to this CSV file (docs/logs.md)");
  app.add_option(
      "--planner-log", files.planner_log,
      "Write one row per local replan (time, solve time, status) to this CSV file (docs/logs.md)");
  app.add_option("--explored-map", files.explored_map,
                 "Write the explored-area map (OctoMap .bt) to this file at the end of the run");
  app.add_option("--map-log", files.map_log,
                 "With agent.map_share on: write, at the end, when each voxel of the local map "
                 "first turned occupied by a peer's update and by the own camera (CSV, "
                 "docs/logs.md)");
  std::string usage_file;
  app.add_option("--usage-file", usage_file,
                 "At the end, write CPU time and DDS samples per topic to this YAML file");
  app.add_option("--log-level", log.level, std::string("Log level: ") + swarm::log_level_names())
      ->capture_default_str();
  app.add_option("--log-file", log.file, "Also write the log to this file");
  CLI11_PARSE(app, argc, argv);

  log.process_name = "agent-" + std::to_string(id);
  try {
    swarm::setup_logging(log);
    const swarm::Scenario scenario = swarm::Scenario::load(config, agents);
    swarm::agent::AgentParams params;
    params.load(scenario.section("agent"));
    int code = 0;
    {
      swarm::agent::AgentNode node(static_cast<uint16_t>(id), scenario, params, mode == "lockstep",
                                   domain_id, shutdown, files);
      code = node.run();
      node.rejects().log_summary();
      if (!usage_file.empty())
        swarm::dds::write_usage_report(usage_file, log.process_name, started, node.traffic(),
                                       node.stage_times());
    }  // participant deleted here
    spdlog::shutdown();
    return code;
  } catch (const std::exception& e) {
    spdlog::critical("agent {}: {}", id, e.what());
    spdlog::shutdown();
    return 2;
  }
}
