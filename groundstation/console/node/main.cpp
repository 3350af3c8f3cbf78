// swarm-console: the operator's web page on a running swarm. A DDS
// participant that observes the swarm through the monitor's readers (it
// writes nothing until the operator confirms a command), and an HTTP server
// for the page, its event stream and the command API. docs/console.md
// describes the page, the API and the access rule.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <vector>

#include "command_sender.hpp"
#include "http_server.hpp"
#include "mission_config.hpp"
#include "monitor_node.hpp"
#include "swarm/common/shutdown.hpp"
#include "swarm/console/console_model.hpp"

namespace {

// The page's files next to the executable: build/bin/swarm-console serves
// build/share/swarm-console/web (copied there at build time).
std::string default_web_root() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  return (exe.parent_path().parent_path() / "share" / "swarm-console" / "web").string();
}

// The token file's first line, without the line end. Throws naming the file.
std::string read_token_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw swarm::ConfigError("cannot read the token file '" + path + "'");
  std::string token;
  std::getline(in, token);
  if (!token.empty() && token.back() == '\r') token.pop_back();
  if (token.empty()) throw swarm::ConfigError("the token file '" + path + "' is empty");
  return token;
}

}  // namespace

int main(int argc, char** argv) {
  // First, before any thread exists (see shutdown.hpp).
  swarm::ShutdownSignal shutdown;
  CLI::App app{
      "swarm-console: the operator console. Observes the swarm on DDS like swarm-monitor and "
      "serves a web page (map, UAVs, mission, event log) with a live event stream and "
      "ABORT / RETURN_HOME / LAND commands behind a confirmation (docs/console.md)."};
  std::string config_path;
  unsigned domain_id = 0;
  std::optional<std::string> bind;
  std::optional<int> port;
  std::string token_file;
  std::optional<std::string> web_root;
  std::string port_file;
  std::string world_file;
  double duration_s = 0.0;
  std::string scenario_file;
  std::optional<int> agents;
  std::string run_dir;
  app.add_option("--config", config_path, "Console parameters, YAML (docs/console.md)");
  app.add_option("--domain-id", domain_id, "DDS domain id")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  app.add_option("--bind", bind, "IPv4 address to listen on (bind_address; default 127.0.0.1)");
  app.add_option("--port", port, "TCP port (port; 0 = any free one; default 8620)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--token-file", token_file,
                 "File whose first line is the access token (access_token); required to bind "
                 "off loopback")
      ->check(CLI::ExistingFile);
  app.add_option("--web-root", web_root, "Folder of the page's files (web_root)");
  app.add_option("--port-file", port_file, "Write the port listened on to this file");
  app.add_option("--world", world_file,
                 "World file whose obstacles the map shows, labelled as the simulation's world")
      ->check(CLI::ExistingFile);
  app.add_option("--duration", duration_s, "Stop after this many seconds (0: until Ctrl-C)")
      ->check(CLI::Range(0.0, 1.0e6))
      ->capture_default_str();
  app.add_option("--scenario", scenario_file,
                 "Scenario whose mission the page plans (its POI file first) and dispatches, "
                 "with the ground station's planner and parameters")
      ->check(CLI::ExistingFile);
  app.add_option("--agents", agents, "Number of UAVs (overrides swarm.count of the scenario)")
      ->check(CLI::Range(1, 64));
  app.add_option("--run-dir", run_dir,
                 "Directory (created if missing) where each dispatched mission's report goes: "
                 "report.md, as the ground station writes it (report-mission-ID.md when one is "
                 "there already)");
  CLI11_PARSE(app, argc, argv);
  try {
    swarm::console::ConsoleParams params;
    params.web_root = default_web_root();
    if (!config_path.empty()) params.load(swarm::ConfigNode::load_file(config_path));
    if (bind) params.bind_address = *bind;
    if (port) params.port = *port;
    if (!token_file.empty()) params.access_token = read_token_file(token_file);
    if (web_root) params.web_root = *web_root;
    params.validate();
    if (!run_dir.empty()) {
      if (scenario_file.empty()) throw swarm::ConfigError("--run-dir needs --scenario");
      std::error_code ec;
      std::filesystem::create_directories(run_dir, ec);
      if (ec || !std::filesystem::is_directory(run_dir))
        throw swarm::ConfigError("--run-dir: cannot create the directory '" + run_dir +
                                 "': " + ec.message());
    }
    std::optional<swarm::world::WorldSpec> world;
    if (!world_file.empty()) world = swarm::world::WorldSpec::load_file(world_file);

    // The mission the page edits: the scenario's, selected and timed as the
    // ground station does.
    std::optional<swarm::console::MissionEditor> editor;
    std::optional<swarm::Scenario> scenario;
    if (!scenario_file.empty()) {
      scenario = swarm::Scenario::load(scenario_file, agents);
      swarm::groundstation::MissionConfig mission =
          swarm::groundstation::load_mission_config(*scenario);
      swarm::groundstation::select_fleet(mission, scenario->swarm());
      editor.emplace(std::move(mission), scenario->home(),
                     swarm::groundstation::load_dispatch_params(*scenario).arrival_radius_m);
      const swarm::console::EditorAnswer first = editor->plan_scenario_file();
      std::cout << "swarm-console: " << scenario_file << ": "
                << (first.body.value("ok", false)
                        ? "planned the POI file"
                        : "no plan yet: " + first.body.value("error", std::string()))
                << std::endl;
    }
    swarm::monitor::MonitorNode node(domain_id, params.monitor, shutdown);
    swarm::console::ConsoleModel model(params);
    if (world) model.set_world(*world, "world file (simulation): " + world->name);
    // The prizes of missions the console did not dispatch: the scenario's
    // POI file, which the ground station flies (prize_book.hpp).
    if (editor && !editor->mission().poi_file.empty()) {
      const std::string& file = editor->mission().poi_file;
      try {
        model.set_prize_book(
            {"the scenario's POI file " + file, swarm::console::read_poi_file(file).pois});
      } catch (const std::exception& e) {
        std::cout << "swarm-console: no prizes for observed missions: " << e.what() << std::endl;
      }
    }
    // The explored layer: the map updates of the scenario's UAVs at its
    // agents' leaf edge and the ground station's live-map bounds, as
    // `groundstation --explored-map` fuses them; without a scenario, of
    // every UAV id the monitor accepts, at the default leaf edge.
    if (params.explored.enabled) {
      std::set<uint16_t> ids;
      swarm::exploredmap::ExploredMapParams leaf;
      swarm::groundstation::LiveMapParams live;
      std::string note;
      if (scenario) {
        const std::vector<uint16_t> v = scenario->swarm().ids();
        ids.insert(v.begin(), v.end());
        const swarm::groundstation::DispatchParams dispatch =
            swarm::groundstation::load_dispatch_params(*scenario);
        leaf = dispatch.explored_map;
        live = dispatch.live_map;
        if (!dispatch.map_share_enabled) {
          note = "agent.map_share is off in the scenario: its agents send no map updates";
        }
      } else {
        for (int id = 1; id <= params.monitor.max_uav_id; ++id) {
          ids.insert(static_cast<uint16_t>(id));
        }
      }
      model.set_explored(
          swarm::console::ExploredLayer(params.explored, std::move(ids), leaf, live, note));
    }
    node.set_observer(&model);
    swarm::console::StateChannel channel;
    std::optional<swarm::console::Dispatcher> dispatcher;
    if (scenario) {
      dispatcher.emplace(*scenario, swarm::groundstation::load_dispatch_params(*scenario),
                         domain_id, shutdown, channel, run_dir);
    }
    swarm::console::HttpServer server(
        params, domain_id, channel, &swarm::groundstation::send_command,
        editor ? &*editor : nullptr, dispatcher ? &*dispatcher : nullptr);
    if (!port_file.empty()) {
      std::ofstream(port_file) << server.port() << "\n";
    }
    std::cout << "swarm-console: http://" << params.bind_address << ":" << server.port()
              << "/ (domain " << domain_id << ", "
              << (params.access_token.empty() ? "no token" : "token required") << ")" << std::endl;
    double next_s = 0.0;
    while (!shutdown.requested()) {
      next_s = std::max(next_s + params.push_period_s, node.now_s());
      if (duration_s > 0.0) next_s = std::min(next_s, duration_s);
      node.collect_until(next_s);
      for (const std::string& note : channel.take_notes()) model.note(note, node.now_s());
      const swarm::monitor::Snapshot snap = node.snapshot();
      const auto rendered = model.update(snap, node.view().mission(), node.view().progress());
      channel.publish(rendered.full.dump(), rendered.delta.dump(),
                      {snap.swarm.mission_id, snap.swarm.last_command_seq});
      if (duration_s > 0.0 && node.now_s() >= duration_s) break;
    }
    node.set_observer(nullptr);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "swarm-console: " << e.what() << std::endl;
    return 2;
  }
}
