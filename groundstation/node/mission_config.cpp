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

std::vector<RouteWaypoint> make_route(const MissionConfig& mission, const Eigen::Vector3d& home) {
  if (mission.poi_file.empty()) return mission.waypoints;
  const std::string ext = std::filesystem::path(mission.poi_file).extension().string();
  MissionInput input = (ext == ".yaml" || ext == ".yml") ? read_poi_yaml(mission.poi_file)
                                                         : read_poi_csv(mission.poi_file);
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
