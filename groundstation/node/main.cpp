// groundstation: plans the mission, dispatches it to the swarm over DDS,
// follows it and reports.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <vector>

#include "command_cli.hpp"
#include "dispatch_node.hpp"
#include "live_map_node.hpp"
#include "swarm/commands/commands.hpp"
#include "swarm/common/logging.hpp"
#include "swarm/exploredmap/compare.hpp"
#include "swarm/exploredmap/merge.hpp"

namespace {

// Exit code when a member rejected the mission before take-off.
constexpr int kExitRejected = 3;

// The command line's fleet options over the scenario's 'mission.fleet'.
void apply_fleet_options(swarm::groundstation::MissionConfig& mission,
                         const swarm::Scenario& scenario, const std::string& source,
                         std::optional<int> formation_size,
                         const std::vector<std::string>& sensors) {
  using swarm::ConfigError;
  const bool any = !source.empty() || formation_size || !sensors.empty();
  if (!any) return;
  if (!mission.fleet) {
    if (source.empty()) {
      throw ConfigError(
          "--formation-size and --sensors need a fleet: --fleet FILE or a 'mission.fleet' "
          "section in " +
          scenario.path());
    }
    mission.fleet.emplace();
    mission.fleet->formation_size = mission.formation.uav_count;
    spdlog::info(
        "groundstation: selecting the swarm from {}; the scenario's cruise_speed_mps and "
        "flight_time_budget_s give way to the selection's",
        source);
  }
  if (!source.empty()) mission.fleet->source = std::filesystem::absolute(source).string();
  if (formation_size) {
    mission.fleet->formation_size = *formation_size;
    mission.formation.uav_count = *formation_size;
    mission.formation.validate();
  }
  if (!sensors.empty()) {
    mission.fleet->required_sensors.clear();
    for (const std::string& s : sensors) {
      for (const std::string& name : swarm::groundstation::parse_sensor_list(s, "--sensors"))
        mission.fleet->required_sensors.insert(name);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  // First, before any thread exists (see shutdown.hpp). SIGUSR1 asks for
  // the live explored map (--explored-map) to be written now.
  swarm::ShutdownSignal shutdown(swarm::ShutdownSignal::kUserRequests);
  const auto started = std::chrono::steady_clock::now();

  CLI::App app{
      "groundstation: publishes the scenario's mission to the swarm (transient-local, so late "
      "joiners get it), waits until every agent has it, sends EXECUTE, follows heartbeats and "
      "simworld events, and writes a mission report. Exits when every live agent has landed or "
      "the simulation ends."};
  std::string config = "config/scenarios/default.yaml";
  std::optional<int> agents;
  unsigned domain_id = 0;
  std::string report;
  swarm::LoggingOptions log;
  log.process_name = "groundstation";
  app.add_option(
         "-c,--config", config,
         "Scenario YAML file (its 'mission' and 'groundstation' sections configure this process)")
      ->capture_default_str();
  app.add_option("--agents", agents, "Number of UAVs (overrides swarm.count of the scenario)")
      ->check(CLI::Range(1, 64));
  app.add_option("--domain-id", domain_id, "DDS domain id")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  app.add_option("--report", report, "Write the mission report (Markdown) to this file");
  std::string fleet_source;
  app.add_option("--fleet", fleet_source,
                 "Select the swarm from this fleet (CSV, or SQLite database .sqlite/.db whose "
                 "sorties are then recorded) instead of the scenario's 'mission.fleet.file'; "
                 "without a 'mission.fleet' section every agent flies")
      ->check(CLI::ExistingFile);
  std::optional<int> formation_size;
  app.add_option("--formation-size", formation_size,
                 "UAVs to select from the fleet (overrides mission.fleet.formation_size)")
      ->check(CLI::Range(1, 64));
  std::vector<std::string> required_sensors;
  app.add_option("--sensors", required_sensors,
                 "Sensors the mission requires, comma-separated (overrides "
                 "mission.fleet.required_sensors)")
      ->delimiter(',');
  std::string explored_map;
  app.add_option("--explored-map", explored_map,
                 "Keep the live explored map of the swarm's swarm/map_update samples and write it "
                 "(OctoMap .bt) to this file at the end of the mission and on SIGUSR1");
  std::string usage_file;
  app.add_option(
      "--usage-file", usage_file,
      "At the end of a mission, write CPU time and DDS samples per topic to this YAML file");
  app.add_option("--log-level", log.level, std::string("Log level: ") + swarm::log_level_names())
      ->capture_default_str();
  app.add_option("--log-file", log.file, "Also write the log to this file");
  // Subcommands without DDS: plan (PC-TSP-TW on a POI file), fleet (capabilities database).
  int command_exit_code = 0;
  swarm::groundstation::add_plan_command(app, command_exit_code);
  swarm::groundstation::add_fleet_command(app, command_exit_code);
  // merge-maps: the swarm's explored-area maps into one (collective perception).
  std::vector<std::string> map_inputs;
  std::string map_output;
  double map_resolution = swarm::exploredmap::ExploredMapParams{}.resolution_m;
  CLI::App* merge = app.add_subcommand(
      "merge-maps", "Merge the agents' explored-area maps (OctoMap .bt) into one map of the area");
  merge->add_option("inputs", map_inputs, "Input .bt files (one per agent)")
      ->required()
      ->check(CLI::ExistingFile);
  merge->add_option("-o,--output", map_output, "Merged .bt file to write")->required();
  merge->add_option("--resolution", map_resolution, "Leaf size of the merged map, m")
      ->check(CLI::Range(0.01, 10.0))
      ->capture_default_str();
  merge->callback([&] {
    try {
      swarm::exploredmap::ExploredMapParams p;
      p.resolution_m = map_resolution;
      const auto stats = swarm::exploredmap::merge_explored_map_files(map_inputs, map_output, p);
      std::printf("merged %zu maps (%zu leaves) into %s (%zu leaves)\n", stats.input_maps,
                  stats.input_leaves, map_output.c_str(), stats.output_leaves);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: merge-maps: %s\n", e.what());
      command_exit_code = 1;
    }
  });
  // map-query: what a (merged) explored map says about given points.
  std::string query_map;
  std::vector<double> query_points;
  CLI::App* query = app.add_subcommand(
      "map-query", "Print occupied, free or unknown for each point of an explored map (.bt)");
  query->add_option("map", query_map, "Explored map (.bt)")->required()->check(CLI::ExistingFile);
  query->add_option("--points", query_points, "Points as x y z triples, m (world)")->required();
  query->callback([&] {
    if (query_points.size() % 3 != 0) {
      std::fprintf(stderr, "error: map-query: --points needs x y z triples, got %zu numbers\n",
                   query_points.size());
      command_exit_code = 1;
      return;
    }
    try {
      const auto tree = swarm::exploredmap::read_explored_map(query_map);
      for (std::size_t i = 0; i < query_points.size(); i += 3) {
        const octomap::OcTreeNode* n =
            tree->search(query_points[i], query_points[i + 1], query_points[i + 2]);
        std::printf("%s\n", n == nullptr              ? "unknown"
                            : tree->isNodeOccupied(n) ? "occupied"
                                                      : "free");
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: map-query: %s\n", e.what());
      command_exit_code = 1;
    }
  });
  // map-diff: two explored maps leaf by leaf (e.g. the live map against merge-maps).
  std::string diff_a;
  std::string diff_b;
  swarm::exploredmap::CompareOptions diff_options;
  CLI::App* diff = app.add_subcommand(
      "map-diff",
      "Compare two explored maps (OctoMap .bt, same leaf size) leaf by leaf; prints JSON");
  diff->add_option("a", diff_a, "First map (.bt)")->required()->check(CLI::ExistingFile);
  diff->add_option("b", diff_b, "Second map (.bt)")->required()->check(CLI::ExistingFile);
  diff->add_option("--near", diff_options.near_leaves,
                   "Count occupied leaves with an occupied leaf of the other map within this many "
                   "leaves along every axis")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  diff->add_option("--min-z", diff_options.min_z_m,
                   "Count only leaves whose centre lies above this height, m (e.g. above the "
                   "ground's leaf layer)");
  diff->callback([&] {
    try {
      const auto a = swarm::exploredmap::read_explored_map(diff_a);
      const auto b = swarm::exploredmap::read_explored_map(diff_b);
      const swarm::exploredmap::MapComparison c =
          swarm::exploredmap::compare_explored_maps(*a, *b, diff_options);
      const nlohmann::ordered_json out = {{"resolution_m", c.resolution_m},
                                          {"occupied_a", c.occupied_a()},
                                          {"occupied_b", c.occupied_b()},
                                          {"occupied_both", c.occupied_both},
                                          {"occupied_a_free_b", c.occupied_a_free_b},
                                          {"occupied_a_unknown_b", c.occupied_a_unknown_b},
                                          {"free_a_occupied_b", c.free_a_occupied_b},
                                          {"unknown_a_occupied_b", c.unknown_a_occupied_b},
                                          {"free_both", c.free_both},
                                          {"free_a_unknown_b", c.free_a_unknown_b},
                                          {"unknown_a_free_b", c.unknown_a_free_b},
                                          {"near_leaves", c.near_leaves},
                                          {"occupied_a_near_b", c.occupied_a_near_b},
                                          {"occupied_b_near_a", c.occupied_b_near_a}};
      std::printf("%s\n", out.dump().c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: map-diff: %s\n", e.what());
      command_exit_code = 1;
    }
  });
  swarm::groundstation::add_command_subcommand(app, command_exit_code);
  app.require_subcommand(0, 1);
  CLI11_PARSE(app, argc, argv);
  if (!app.get_subcommands().empty()) return command_exit_code;

  try {
    swarm::setup_logging(log);
    const swarm::Scenario scenario = swarm::Scenario::load(config, agents);
    swarm::groundstation::MissionConfig mission =
        swarm::groundstation::load_mission_config(scenario);
    apply_fleet_options(mission, scenario, fleet_source, formation_size, required_sensors);
    swarm::groundstation::select_fleet(mission, scenario.swarm());
    const swarm::groundstation::DispatchParams params =
        swarm::groundstation::load_dispatch_params(scenario);
    swarm::groundstation::MissionOutcome outcome;
    {
      swarm::groundstation::DispatchNode node(scenario, mission, params, domain_id, shutdown);
      std::optional<swarm::groundstation::LiveMapNode> live_map;
      // Destroyed before live_map: no SIGUSR1 reaches a map that is gone.
      struct ClearUserRequest {
        swarm::ShutdownSignal& signal;
        ~ClearUserRequest() { signal.on_user_request({}); }
      } clear_user_request{shutdown};
      if (!explored_map.empty() && !params.map_share_enabled) {
        spdlog::info(
            "groundstation: agent.map_share is off in {}: no map updates, no live explored map",
            scenario.path());
      } else if (!explored_map.empty()) {
        // Every agent of the scenario: the standby ones map from the ground,
        // and their explored-<id>.bt are merged after the run too.
        const std::vector<uint16_t> ids = scenario.swarm().ids();
        live_map.emplace(node.participant(), std::set<uint16_t>(ids.begin(), ids.end()),
                         swarm::dds::swarm_limits(scenario.swarm().count), params.explored_map,
                         params.live_map, explored_map);
        shutdown.on_user_request([&live_map] { live_map->request_write(); });
      }
      outcome = node.run(report);
      if (live_map) live_map->finish();
      node.rejects().log_summary();
      if (!usage_file.empty())
        swarm::dds::write_usage_report(usage_file, "groundstation", started, node.traffic());
    }  // participant deleted here
    spdlog::shutdown();
    // A mission that did not complete is reported, not a process failure;
    // the launcher's exit code reflects crashed processes. A mission a
    // member rejected before take-off did not fly at all: exit code 3.
    return outcome == swarm::groundstation::MissionOutcome::kRejected ? kExitRejected : 0;
  } catch (const std::exception& e) {
    spdlog::critical("groundstation: {}", e.what());
    spdlog::shutdown();
    return 2;
  }
}
