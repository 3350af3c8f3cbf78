#include "mission_config.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "swarm/groundstation/cost_tables.hpp"
#include "swarm/groundstation/poi_io.hpp"
#include "swarm/groundstation/tour_timing.hpp"
#include "swarm/mapshare/share_params.hpp"

namespace swarm::groundstation {

void MissionConfig::load_common(const ConfigNode& node, int swarm_size) {
  int id = static_cast<int>(mission_id);
  node.read("mission_id", id, Bounds<int>{1, 1 << 30});
  mission_id = static_cast<uint32_t>(id);
  node.read("cruise_speed_mps", cruise_speed_mps, Bounds<double>{0.1, 30.0});
  node.read("flight_time_budget_s", flight_time_budget_s, Bounds<double>{1.0, 1.0e5});
  node.read("takeoff_duration_s", takeoff_duration_s, Bounds<double>{1.0, 600.0});
  node.read("cruise_altitude_m", cruise_altitude_m, Bounds<double>{0.5, 500.0});
  node.read("timing_attempts", timing_attempts, Bounds<int>{1, 20});
  node.read("timing_leg_factor_step", timing_leg_factor_step, Bounds<double>{0.0, 1.0});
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
  if (auto c = node.optional_child("live_map")) live_map.load(*c);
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

namespace {

// "no window" (SampleLimits::max_time_s of the gs/mission validator).
constexpr double kOpenEnded = 1.0e6;  // s

// The reference's positions are judged every simulation tick (s), the rate
// of the central UAV's state in lockstep.
constexpr double kEntrySamplePeriodS = 0.01;

// Times `route` with the central reference; an empty string when it can be
// flown (windows met, home within the flight-time budget), else why not.
std::string time_route(const MissionConfig& mission, const Eigen::Vector3d& home,
                       double arrival_radius_m, TimedRoute& route) {
  const MissionPlan plan = route_plan(mission, home, route);
  const TourTiming timing =
      time_tour(plan, mission.reference_timing, arrival_radius_m, kEntrySamplePeriodS);
  if (!timing.ok) {
    const int k = timing.offending_waypoint;
    const bool poi = k > 0 && k + 1 < static_cast<int>(plan.waypoints.size());
    return (poi ? "POI " + std::to_string(plan.waypoints[k].poi_id) + ": " : std::string()) +
           timing.message;
  }
  const double deadline = mission.takeoff_duration_s + mission.flight_time_budget_s;
  if (timing.arrival_s.back() > deadline) {
    return "the reference is back home at " + std::to_string(timing.arrival_s.back()) +
           " s, after the flight-time budget ends (" + std::to_string(deadline) + " s)";
  }
  for (std::size_t k = 0; k < route.waypoints.size(); ++k) {
    route.waypoints[k].planned_arrival_s = timing.arrival_s[k + 1];
    route.waypoints[k].planned_entry_s = timing.radius_entry_s[k + 1];
  }
  route.planned_return_s = timing.arrival_s.back();
  return {};
}

}  // namespace

MissionPlan route_plan(const MissionConfig& mission, const Eigen::Vector3d& home,
                       const TimedRoute& route) {
  MissionPlan plan;
  plan.takeoff_duration = mission.takeoff_duration_s;
  plan.cruise_altitude = mission.cruise_altitude_m;
  plan.cruise_speed = mission.cruise_speed_mps;
  auto add = [&](uint32_t poi, const Eigen::Vector3d& p, double service, double open, double close,
                 double planned) {
    MissionWaypoint w;
    w.poi_id = poi;
    w.position = p;
    w.service_time = service;
    w.window_open = open;
    w.window_close = close;
    w.planned_arrival = planned;
    plan.waypoints.push_back(w);
  };
  add(0, home, 0.0, 0.0, kOpenEnded, 0.0);
  for (const RouteWaypoint& w : route.waypoints) {
    add(w.poi_id, w.position, w.service_time_s, w.window_open_s, w.window_close_s,
        w.planned_arrival_s);
  }
  add(0, home, 0.0, 0.0, kOpenEnded, route.planned_return_s);
  return plan;
}

TimedRoute make_route(const MissionConfig& mission, const Eigen::Vector3d& home,
                      double arrival_radius_m) {
  TimedRoute route;
  if (mission.poi_file.empty()) {
    route.waypoints = mission.waypoints;
    if (std::string why = time_route(mission, home, arrival_radius_m, route); !why.empty()) {
      throw ConfigError("the scenario's waypoints cannot be flown: " + why);
    }
    return route;
  }
  return make_route(mission, read_pois(mission.poi_file), home, arrival_radius_m);
}

TimedRoute make_route(const MissionConfig& mission, MissionInput input, const Eigen::Vector3d& home,
                      double arrival_radius_m) {
  TimedRoute route;
  if (mission.selection) input.pois = plannable_pois(input.pois, *mission.selection);
  // The swarm leaves home when the central reference starts.
  input.home = home + Eigen::Vector3d(0.0, 0.0, mission.cruise_altitude_m);
  input.start_time_s = std::max(input.start_time_s, mission.takeoff_duration_s);
  PlanningProblem problem =
      make_planning_problem(input, mission.cruise_speed_mps, mission.flight_time_budget_s);
  std::vector<Eigen::Vector3d> nodes{input.home};
  for (const Poi& p : input.pois) nodes.push_back(p.position);
  std::string why;
  for (int attempt = 0; attempt < mission.timing_attempts; ++attempt) {
    const double factor = 1.0 + attempt * mission.timing_leg_factor_step;
    problem.travel_s =
        stop_to_stop_travel_s(nodes, mission.reference_timing, mission.cruise_speed_mps, factor);
    spdlog::info(
        "groundstation: planning a tour of {} POIs from {} (legs at {:.2f} x the reference's "
        "stop-to-stop time, time limit {} s)",
        input.pois.size(), input.source, factor, mission.planner.time_limit_s);
    const PlanResult plan = plan_tour(problem, mission.planner);
    spdlog::info(
        "groundstation: tour of {} POIs, prize {} (bound {}, {}), travel {:.1f} s, {:.2f} s to "
        "solve",
        plan.tour_poi_ids.size(), plan.prize, plan.prize_bound,
        plan.optimal ? "optimal" : "not proven optimal", plan.travel_time_s, plan.seconds);
    route.waypoints.clear();
    std::vector<double> estimate;
    for (std::size_t k = 0; k < plan.tour_poi_ids.size(); ++k) {
      for (const Poi& p : input.pois) {
        if (p.id != plan.tour_poi_ids[k]) continue;
        RouteWaypoint w;
        w.poi_id = p.id;
        w.position = p.position;
        w.service_time_s = p.service_s;
        w.window_open_s = p.window_open_s;
        w.window_close_s = p.window_close_s;
        w.prize = p.prize;
        w.name = p.name;
        route.waypoints.push_back(w);
        estimate.push_back(plan.service_start_s[k]);
      }
    }
    if (route.waypoints.empty())
      throw ConfigError(input.source + ": the planner found no feasible POI to visit");
    why = time_route(mission, home, arrival_radius_m, route);
    if (why.empty()) {
      for (std::size_t k = 0; k < route.waypoints.size(); ++k) {
        const RouteWaypoint& w = route.waypoints[k];
        spdlog::info(
            "groundstation: POI {} planned at {:.1f} s (within {} m at {:.1f} s; the tour "
            "estimate was {:.1f} s)",
            w.poi_id, w.planned_arrival_s, arrival_radius_m, w.planned_entry_s, estimate[k]);
      }
      route.plan = plan;
      return route;
    }
    spdlog::warn("groundstation: the tour cannot be flown as planned: {}", why);
  }
  throw ConfigError("no tour found in " + std::to_string(mission.timing_attempts) +
                    " attempts can be flown by the central reference; the last: " + why);
}

MissionConfig load_mission_config(const Scenario& scenario) {
  MissionConfig mission;
  mission.load(scenario.section("mission"), scenario.swarm().count,
               [&](const std::string& p) { return scenario.resolve(p); });
  if (auto f = scenario.section("agent").optional_child("flight")) {
    if (auto t = f->optional_child("time_allocation")) mission.reference_timing.load(*t);
  }
  mission.reference_timing.validate();
  return mission;
}

DispatchParams load_dispatch_params(const Scenario& scenario) {
  DispatchParams params;
  params.load(scenario.section("groundstation"));
  if (auto m = scenario.section("agent").optional_child("membership")) params.membership.load(*m);
  if (auto m = scenario.section("agent").optional_child("explored_map")) {
    params.explored_map.load(*m);
  }
  if (auto m = scenario.section("agent").optional_child("map_share")) {
    mapshare::MapShareParams share;
    share.load(*m);
    params.map_share_enabled = share.enabled;
  }
  return params;
}

}  // namespace swarm::groundstation
