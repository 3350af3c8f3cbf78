#include "mission_config.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "swarm/groundstation/cost_tables.hpp"
#include "swarm/groundstation/poi_io.hpp"

namespace swarm::groundstation {

void MissionConfig::load_common(const ConfigNode& node, int swarm_size) {
  int id = static_cast<int>(mission_id);
  node.read("mission_id", id, Bounds<int>{1, 1 << 30});
  mission_id = static_cast<uint32_t>(id);
  node.read("cruise_speed_mps", cruise_speed_mps, Bounds<double>{0.1, 30.0});
  node.read("flight_time_budget_s", flight_time_budget_s, Bounds<double>{1.0, 1.0e5});
  node.read("takeoff_duration_s", takeoff_duration_s, Bounds<double>{1.0, 600.0});
  node.read("cruise_altitude_m", cruise_altitude_m, Bounds<double>{0.5, 500.0});
  node.read("planning_speed_fraction", planning_speed_fraction, Bounds<double>{0.1, 1.0});
  formation.uav_count = swarm_size;
  if (auto f = node.optional_child("formation")) {
    formation.load(*f);
    if (formation.uav_count != swarm_size) {
      f->fail("uav_count", "is " + std::to_string(formation.uav_count) + " but the swarm has " +
                               std::to_string(swarm_size) + " UAVs");
    }
  }
  formation.validate();
  if (auto p = node.optional_child("planner")) planner.load(*p);
  uint32_t next_id = 1;
  for (const ConfigNode& w : node.child_list("waypoints")) {
    RouteWaypoint rw;
    rw.poi_id = next_id++;
    w.require("position", rw.position, Bounds<double>{-1.0e4, 1.0e4});
    w.read("service_time_s", rw.service_time_s, Bounds<double>{0.0, 3600.0});
    w.read("window_open_s", rw.window_open_s, Bounds<double>{0.0, 1.0e6});
    w.read("window_close_s", rw.window_close_s, Bounds<double>{0.0, 1.0e6});
    w.reject_unknown_keys();
    if (rw.window_close_s < rw.window_open_s) w.fail("window_close_s", "is before window_open_s");
    waypoints.push_back(rw);
  }
}

void DispatchParams::load(const ConfigNode& node) {
  node.read("ready_timeout_s", ready_timeout_s, Bounds<double>{0.1, 3600.0});
  node.read("execute_margin_s", execute_margin_s, Bounds<double>{0.0, 600.0});
  node.read("progress_period_s", progress_period_s, Bounds<double>{0.1, 3600.0});
  node.read("end_wait_s", end_wait_s, Bounds<double>{0.0, 600.0});
  node.read("arrival_radius_m", arrival_radius_m, Bounds<double>{0.05, 50.0});
  node.reject_unknown_keys();
}

namespace {

MissionInput read_pois(const std::string& file) {
  const std::string ext = std::filesystem::path(file).extension().string();
  return (ext == ".yaml" || ext == ".yml") ? read_poi_yaml(file) : read_poi_csv(file);
}

}  // namespace

void select_fleet(MissionConfig& mission, const SwarmSpec& swarm) {
  if (!mission.fleet) return;
  const std::vector<Poi> pois =
      mission.poi_file.empty() ? std::vector<Poi>{} : read_pois(mission.poi_file).pois;
  FleetSelection selection =
      select_mission_swarm(read_fleet_state(*mission.fleet), pois, *mission.fleet);
  for (std::uint16_t id : selection.swarm.member_ids) {
    if (id < 1 || id > swarm.count) {
      throw ConfigError("fleet " + mission.fleet->source + ": the selection includes UAV " +
                        std::to_string(id) + ", but the scenario runs agents 1.." +
                        std::to_string(swarm.count) + " (swarm.count, --agents)");
    }
  }
  if (selection.swarm.central_uav_id != swarm.central_id) {
    throw ConfigError("fleet " + mission.fleet->source + ": the selection's central UAV is " +
                      std::to_string(selection.swarm.central_uav_id) +
                      ", but the scenario's swarm.central_id (the UAV that spawns at home) is " +
                      std::to_string(swarm.central_id));
  }
  mission.cruise_speed_mps = selection.swarm.cruise_speed_m_s;
  mission.flight_time_budget_s = selection.swarm.flight_time_budget_s;
  std::string members;
  for (const MemberChoice& m : selection.members) {
    spdlog::info("groundstation: selected UAV {}{}: {}", m.uav_id, m.central ? " (central)" : "",
                 m.reason);
    members += " " + std::to_string(m.uav_id);
  }
  for (const SkippedUav& u : selection.not_selected) {
    spdlog::info("groundstation: UAV {} not selected: {}", u.uav_id, u.reason);
  }
  for (const ExcludedPoi& p : selection.excluded_pois) {
    spdlog::warn("groundstation: POI {} not planned: {}", p.poi_id, p.reason);
  }
  spdlog::info(
      "groundstation: swarm of {} from {}:{}; cruise speed {:.3f} m/s, flight-time budget {:.1f} s",
      selection.members.size(), mission.fleet->source, members, mission.cruise_speed_mps,
      mission.flight_time_budget_s);
  mission.selection = std::move(selection);
}

std::vector<RouteWaypoint> make_route(const MissionConfig& mission, const Eigen::Vector3d& home) {
  if (mission.poi_file.empty()) return mission.waypoints;
  MissionInput input = read_pois(mission.poi_file);
  if (mission.selection) input.pois = plannable_pois(input.pois, *mission.selection);
  // The swarm leaves home when the central reference starts.
  input.home = home + Eigen::Vector3d(0.0, 0.0, mission.cruise_altitude_m);
  input.start_time_s = std::max(input.start_time_s, mission.takeoff_duration_s);
  const PlanningProblem problem =
      make_planning_problem(input, mission.planning_speed_fraction * mission.cruise_speed_mps,
                            mission.flight_time_budget_s);
  spdlog::info("groundstation: planning a tour of {} POIs from {} (time limit {} s)",
               input.pois.size(), mission.poi_file, mission.planner.time_limit_s);
  const PlanResult plan = plan_tour(problem, mission.planner);
  spdlog::info(
      "groundstation: tour of {} POIs, prize {} (bound {}, {}), travel {:.1f} s, {:.2f} s to solve",
      plan.tour_poi_ids.size(), plan.prize, plan.prize_bound,
      plan.optimal ? "optimal" : "not proven optimal", plan.travel_time_s, plan.seconds);
  std::vector<RouteWaypoint> route;
  for (std::size_t k = 0; k < plan.tour_poi_ids.size(); ++k) {
    for (const Poi& p : input.pois) {
      if (p.id != plan.tour_poi_ids[k]) continue;
      RouteWaypoint w;
      w.poi_id = p.id;
      w.position = p.position;
      w.service_time_s = p.service_s;
      w.window_open_s = p.window_open_s;
      w.window_close_s = p.window_close_s;
      w.planned_arrival_s = plan.service_start_s[k];
      w.prize = p.prize;
      w.name = p.name;
      route.push_back(w);
    }
  }
  if (route.empty())
    throw ConfigError(mission.poi_file + ": the planner found no feasible POI to visit");
  return route;
}

}  // namespace swarm::groundstation
