// swarm-report: the paper's tables for one finished run (formation deviation,
// Table I; trajectory deviation, Table II; path length; collisions), from the
// run directory the launcher wrote.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>

#include "swarm/common/scenario.hpp"
#include "swarm/metrics/central_timeline.hpp"
#include "swarm/metrics/mission_metrics.hpp"
#include "swarm/truthlog/truth_log.hpp"

namespace {

nlohmann::json to_json(const swarm::metrics::MissionMetrics& m) {
  nlohmann::json out;
  out["collisions"] = m.collisions;
  out["route_start_s"] = m.route_start_s;
  out["route_end_s"] = m.route_end_s;
  out["central_spans"] = nlohmann::json::array();
  for (const auto& c : m.central_spans)
    out["central_spans"].push_back({{"from_s", c.from_s}, {"central_id", c.central_id}});
  out["uavs"] = nlohmann::json::array();
  for (const auto& u : m.uavs) {
    out["uavs"].push_back({{"id", u.uav_id},
                           {"central", u.central},
                           {"desired_distance_m", u.desired_distance_m},
                           {"formation_dev_mean_m", u.formation_dev_mean_m},
                           {"formation_dev_mean_pct", u.formation_dev_mean_pct},
                           {"formation_dev_max_m", u.formation_dev_max_m},
                           {"formation_samples", u.formation_samples},
                           {"traj_dev_mean_m", u.traj_dev_mean_m},
                           {"traj_dev_max_m", u.traj_dev_max_m},
                           {"plan_dev_mean_m", u.plan_dev_mean_m},
                           {"plan_dev_max_m", u.plan_dev_max_m},
                           {"cross_track_mean_m", u.cross_track_mean_m},
                           {"cross_track_max_m", u.cross_track_max_m},
                           {"path_length_m", u.path_length_m},
                           {"route_samples", u.route_samples}});
  }
  return out;
}

void print_tables(const swarm::metrics::MissionMetrics& m) {
  auto row = [&](const char* label, auto value) {
    std::printf("| %-10s |", label);
    for (const auto& u : m.uavs) std::printf(" %7s |", value(u).c_str());
    std::printf("\n");
  };
  auto fmt = [](double v, int digits) {
    char b[32];
    std::snprintf(b, sizeof(b), "%.*f", digits, v);
    return std::string(b);
  };
  std::printf("Formation deviation (paper Table I), route t=%.1f..%.1f s\n", m.route_start_s,
              m.route_end_s);
  row("UAV", [](const auto& u) { return "UAV " + std::to_string(u.uav_id); });
  row("Mean (m)", [&](const auto& u) { return fmt(u.formation_dev_mean_m, 3); });
  row("Mean (%)", [&](const auto& u) { return fmt(u.formation_dev_mean_pct, 1); });
  row("Max (m)", [&](const auto& u) { return fmt(u.formation_dev_max_m, 3); });
  row("Samples", [](const auto& u) { return std::to_string(u.formation_samples); });
  std::printf("Against the central UAV of the moment:");
  for (std::size_t i = 0; i < m.central_spans.size(); ++i) {
    const double from = i == 0 ? m.route_start_s : m.central_spans[i].from_s;
    const double to =
        i + 1 < m.central_spans.size() ? m.central_spans[i + 1].from_s : m.route_end_s;
    std::printf("%s UAV %u t=%.1f..%.1f s", i ? "," : "",
                static_cast<unsigned>(m.central_spans[i].central_id), from, to);
  }
  std::printf("\n\nTrajectory deviation (paper Table II)\n");
  row("UAV", [](const auto& u) { return "UAV " + std::to_string(u.uav_id); });
  row("Mean (m)", [&](const auto& u) { return fmt(u.traj_dev_mean_m, 3); });
  row("Max (m)", [&](const auto& u) { return fmt(u.traj_dev_max_m, 3); });
  row("Plan mean", [&](const auto& u) { return fmt(u.plan_dev_mean_m, 3); });
  row("Plan max", [&](const auto& u) { return fmt(u.plan_dev_max_m, 3); });
  row("Cross mean", [&](const auto& u) { return fmt(u.cross_track_mean_m, 3); });
  row("Cross max", [&](const auto& u) { return fmt(u.cross_track_max_m, 3); });
  row("Path (m)", [&](const auto& u) { return fmt(u.path_length_m, 1); });
  std::printf(
      "Mean/Max: flown position vs initial global reference at the same time (DESIGN.md).\n"
      "Plan: executed local plan vs initial global reference (the paper's reading of Eq. 8).\n"
      "Cross: flown position vs nearest point of the initial global path (no time index).\n");
  std::printf("\nCollisions: %d\n", m.collisions);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-report: formation and trajectory deviation (DESIGN.md, paper Tables I and II), path "
      "lengths and collisions of one run, from the run directory of deploy/launch_local.sh "
      "(truth/ and reference-<id>.csv)."};
  std::string run_dir;
  std::string config = "config/scenarios/default.yaml";
  bool json = false;
  app.add_option("run_dir", run_dir, "Run directory written by the launcher")->required();
  app.add_option("-c,--config", config, "Scenario of the run (for the central UAV's id)")
      ->capture_default_str();
  app.add_flag("--json", json, "Print one JSON object instead of the tables");
  CLI11_PARSE(app, argc, argv);
  try {
    const swarm::Scenario scenario = swarm::Scenario::load(config);
    const auto truth = swarm::truthlog::read_truth_log(run_dir + "/truth");
    std::map<uint16_t, std::vector<swarm::metrics::ReferenceSample>> refs;
    const std::regex name(R"(reference-(\d+)\.csv)");
    for (const auto& entry : std::filesystem::directory_iterator(run_dir)) {
      std::smatch m;
      const std::string file = entry.path().filename().string();
      if (std::regex_match(file, m, name)) {
        refs[static_cast<uint16_t>(std::stoi(m[1]))] =
            swarm::metrics::read_reference_log(entry.path().string());
      }
    }
    if (refs.empty()) throw std::runtime_error(run_dir + ": no reference-<id>.csv files");
    // The formation as the ground station reads it (mission.formation, the
    // swarm's count): the central election depends on the slots.
    swarm::formation::FormationSpec formation;
    formation.uav_count = scenario.swarm().count;
    if (auto f = scenario.section("mission").optional_child("formation")) formation.load(*f);
    formation.validate();
    std::vector<uint16_t> ids;
    for (int id = 1; id <= scenario.swarm().count; ++id) ids.push_back(static_cast<uint16_t>(id));
    const uint16_t first_central = static_cast<uint16_t>(scenario.swarm().central_id);
    const auto central = swarm::metrics::central_timeline(
        truth, swarm::metrics::formation_members(formation, ids, first_central), first_central);
    const auto metrics = swarm::metrics::compute_metrics(truth, refs, central);
    if (json) {
      std::cout << to_json(metrics).dump(2) << std::endl;
    } else {
      print_tables(metrics);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "swarm-report: " << e.what() << std::endl;
    return 2;
  }
}
