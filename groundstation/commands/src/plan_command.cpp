#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "swarm/commands/commands.hpp"
#include "swarm/common/logging.hpp"
#include "swarm/groundstation/benchmark_io.hpp"
#include "swarm/groundstation/cost_tables.hpp"
#include "swarm/groundstation/fleet_database.hpp"
#include "swarm/groundstation/poi_io.hpp"

namespace swarm::groundstation {
namespace {

constexpr double kMaxTimeLimitS = 24.0 * 3600.0;  // one day [s]

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string format_from_extension(const std::string& file) {
  const std::string ext = std::filesystem::path(file).extension().string();
  if (ext == ".csv") return "csv";
  if (ext == ".yaml" || ext == ".yml") return "yaml";
  if (ext == ".dzn") return "tsptw-dzn";
  return "toptw";
}

PlanningProblem load_problem(const PlanCommandOptions& o, const std::string& format,
                             std::ostream& out) {
  if (format == "toptw" || format == "tsptw-dzn") {
    if (o.envelope_given || !o.fleet_db.empty()) {
      throw ConfigError(o.file + ": format '" + format +
                        "' carries its own travel times and budget; --cruise-speed, --budget "
                        "and --fleet-db do not apply");
    }
    return format == "toptw" ? read_toptw(o.file) : read_tsptw_dzn(o.file);
  }
  const MissionInput mission = format == "csv" ? read_poi_csv(o.file) : read_poi_yaml(o.file);
  double speed = o.cruise_speed_m_s;
  double budget = o.flight_time_budget_s;
  if (!o.fleet_db.empty()) {
    if (o.envelope_given) {
      throw ConfigError("give either --fleet-db or --cruise-speed/--budget, not both");
    }
    SwarmRequirements req;
    req.formation_size = o.formation_size;
    for (const auto& s : o.sensors) {
      for (const auto& name : parse_sensor_list(s, "--sensors")) req.required_sensors.insert(name);
    }
    const SelectedSwarm swarm = select_swarm(FleetDatabase(o.fleet_db).list(), req, {});
    speed = swarm.cruise_speed_m_s;
    budget = swarm.flight_time_budget_s;
    if (!o.json) {
      out << "swarm: central " << swarm.central_uav_id << ", members";
      for (auto id : swarm.member_ids) out << " " << id;
      out << ", cruise " << swarm.cruise_speed_m_s << " m/s, budget " << swarm.flight_time_budget_s
          << " s\n";
    }
  }
  if (o.print_tables && !o.json) out << format_cost_tables(make_cost_tables(mission, speed));
  return make_planning_problem(mission, speed, budget);
}

void print_text(const PlanResult& r, std::ostream& out) {
  char buf[160];
  out << "tour: home";
  for (auto id : r.tour_poi_ids) out << " -> " << id;
  out << " -> home\n";
  for (std::size_t i = 0; i < r.tour_poi_ids.size(); ++i) {
    std::snprintf(buf, sizeof buf, "  poi %6u  arrival %10.2f s  service start %10.2f s\n",
                  r.tour_poi_ids[i], r.arrival_s[i], r.service_start_s[i]);
    out << buf;
  }
  std::snprintf(buf, sizeof buf,
                "prize: %.6g\ntravel_time: %.6g s\nreturn_time: %.6g s\nbound: %.6g\n"
                "gap: %.4g %%\noptimal: %s\nseconds: %.3f\n",
                r.prize, r.travel_time_s, r.return_time_s, r.prize_bound, 100.0 * r.relative_gap,
                r.optimal ? "yes" : (r.prize_optimal ? "prize only" : "no"), r.seconds);
  out << buf << "method: " << r.method << "\n";
  // One sentence for the operator: is the prize proven maximal, and if not,
  // how far it may be from the best possible.
  if (r.prize_optimal) {
    out << "result: prize proven optimal"
        << (r.optimal ? "" : " (travel time among max-prize tours not proven minimal)") << "\n";
  } else {
    std::snprintf(buf, sizeof buf,
                  "result: not proven optimal; the prize is within %.4g %% of the bound %.6g\n",
                  100.0 * r.relative_gap, r.prize_bound);
    out << buf;
  }
}

}  // namespace

std::string plan_result_json(const PlanResult& r) {
  std::ostringstream s;
  s << "{\"prize\": " << json_number(r.prize)
    << ", \"travel_time\": " << json_number(r.travel_time_s) << ", \"tour\": [";
  for (std::size_t i = 0; i < r.tour_poi_ids.size(); ++i) {
    s << (i ? ", " : "") << r.tour_poi_ids[i];
  }
  s << "], \"optimal\": " << (r.optimal ? "true" : "false")
    << ", \"prize_optimal\": " << (r.prize_optimal ? "true" : "false")
    << ", \"bound\": " << json_number(r.prize_bound) << ", \"gap\": " << json_number(r.relative_gap)
    << ", \"seconds\": " << json_number(r.seconds) << "}";
  return s.str();
}

int run_plan(const PlanCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const std::string format = o.format.empty() ? format_from_extension(o.file) : o.format;
    if (format != "csv" && format != "yaml" && format != "toptw" && format != "tsptw-dzn") {
      throw ConfigError("unknown --format '" + format + "' (csv, yaml, toptw, tsptw-dzn)");
    }
    if (!(o.time_limit_s > 0.0) || o.time_limit_s > kMaxTimeLimitS) {
      throw ConfigError("--time-limit must be in (0, 86400] s");
    }
    if (!(o.relative_gap >= 0.0 && o.relative_gap <= 1.0)) {
      throw ConfigError("--gap must be in [0, 1]");
    }
    PlannerParams params;
    params.time_limit_s = o.time_limit_s;
    params.relative_gap = o.relative_gap;
    params.minimize_travel_time = !o.prize_only;
    params.method = parse_planning_method(o.method, "--method");
    params.exact_threshold_pois = o.exact_threshold_pois;
    params.validate();
    const PlanningProblem problem = load_problem(o, format, out);
    const PlanResult result = plan_tour(problem, params);
    if (o.json) {
      out << plan_result_json(result) << "\n";
    } else {
      print_text(result, out);
    }
    return kExitOk;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitError;
  }
}

void add_plan_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PlanCommandOptions>();
  CLI::App* plan = app.add_subcommand("plan", "Plan a tour from a POI or benchmark file (no DDS)");
  plan->add_option("file", options->file, "POI file (csv, yaml) or benchmark instance")->required();
  plan->add_option("--format", options->format, "csv|yaml|toptw|tsptw-dzn (default: extension)");
  plan->add_option("--time-limit", options->time_limit_s, "solver time limit [s]");
  plan->add_option("--gap", options->relative_gap, "accepted relative prize gap [0, 1]");
  plan->add_flag("--json", options->json, "print one JSON object");
  plan->add_flag("--tables", options->print_tables, "print the two cost tables");
  plan->add_flag("--prize-only", options->prize_only, "skip travel-time minimization");
  plan->add_option("--method", options->method,
                   "auto|exact|heuristic|hierarchical (auto: heuristic above --threshold POIs)")
      ->capture_default_str();
  plan->add_option("--threshold", options->exact_threshold_pois,
                   "POI count above which auto uses the heuristic method")
      ->capture_default_str();
  auto log_level = std::make_shared<std::string>("info");
  plan->add_option("--log-level", *log_level,
                   std::string("planner progress on stderr: ") + log_level_names())
      ->capture_default_str();
  auto* speed = plan->add_option("--cruise-speed", options->cruise_speed_m_s,
                                 "swarm cruise speed [m/s] (csv/yaml)");
  auto* budget = plan->add_option("--budget", options->flight_time_budget_s,
                                  "flight-time budget [s] (csv/yaml)");
  plan->add_option("--fleet-db", options->fleet_db, "select the swarm from this fleet database");
  plan->add_option("--formation-size", options->formation_size, "UAVs in the formation");
  plan->add_option("--sensors", options->sensors, "sensors the mission needs")->delimiter(',');
  plan->callback([options, speed, budget, log_level, &exit_code] {
    options->envelope_given = speed->count() > 0 || budget->count() > 0;
    try {
      LoggingOptions logging;
      logging.process_name = "groundstation-plan";
      logging.level = *log_level;
      setup_logging(logging);
    } catch (const std::exception& e) {
      std::cerr << "error: --log-level: " << e.what() << "\n";
      exit_code = kExitError;
      return;
    }
    exit_code = run_plan(*options, std::cout, std::cerr);
  });
}

}  // namespace swarm::groundstation
