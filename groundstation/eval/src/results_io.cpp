#include "swarm/eval/results_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swarm::eval {
namespace {

// null for NaN and infinities (JSON has neither).
nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json mean_std_json(const MeanStd& m) {
  return {{"mean", number_or_null(m.mean)}, {"std", number_or_null(m.stddev)}, {"n", m.n}};
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char b[48];
  std::snprintf(b, sizeof(b), "%.6g", v);
  return b;
}

bool write_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

nlohmann::json stages_json(const std::vector<StageUsage>& stages) {
  nlohmann::json j = nlohmann::json::object();
  for (const StageUsage& st : stages) j[st.stage] = st.wall_s;
  return j;
}

}  // namespace

nlohmann::json run_to_json(const RunResult& r) {
  nlohmann::json j;
  j["index"] = r.index;
  j["seed"] = r.seed;
  j["completed"] = r.completed;
  j["evaluated"] = r.evaluated;
  j["failure"] = r.failure;
  j["run_dir"] = r.run_dir;
  j["world_file"] = r.world_file;
  j["domain_id"] = r.domain_id;
  j["launcher_exit_code"] = r.launch.exit_code;
  j["timed_out"] = r.launch.timed_out;
  j["wall_time_s"] = r.launch.wall_s;
  j["warnings"] = r.warnings;
  const bool ok = r.evaluated;
  auto metric = [&](double v) { return ok ? number_or_null(v) : nlohmann::json(); };
  j["collisions"] = ok ? nlohmann::json(r.collisions) : nlohmann::json();
  j["collisions_obstacle"] = ok ? nlohmann::json(r.collisions_obstacle) : nlohmann::json();
  j["collisions_uav"] = ok ? nlohmann::json(r.collisions_uav) : nlohmann::json();
  j["collisions_ground"] = ok ? nlohmann::json(r.collisions_ground) : nlohmann::json();
  j["min_clearance_m"] = metric(r.min_clearance_m);
  j["min_obstacle_clearance_m"] = metric(r.min_obstacle_clearance_m);
  j["min_uav_clearance_m"] = metric(r.min_uav_clearance_m);
  if (ok) {
    j["min_obstacle_clearance_at"] = {{"time_s", r.min_obstacle_time_s},
                                      {"uav_id", r.min_obstacle_uav_id},
                                      {"obstacle_index", r.min_obstacle_index}};
    j["min_uav_clearance_at"] = {{"time_s", r.min_uav_time_s},
                                 {"uav_ids", {r.min_uav_pair_first, r.min_uav_pair_second}}};
  }
  j["coverage_efficiency"] = metric(r.coverage_efficiency);
  j["coverage_area_ratio"] = metric(r.coverage_area_ratio);
  j["real_time_factor"] = metric(r.real_time_factor);
  j["sim_time_s"] = metric(r.sim_time_s);
  j["mission_outcome"] = r.mission_outcome;
  j["prize_collected"] = metric(r.prize_collected);
  j["prize_planned"] = metric(r.prize_planned);
  j["pois_in_window"] = ok ? nlohmann::json(r.pois_in_window) : nlohmann::json();
  j["pois_planned"] = ok ? nlohmann::json(r.pois_planned) : nlohmann::json();
  j["completion_time_s"] =
      ok && r.completion_time_s ? number_or_null(*r.completion_time_s) : nlohmann::json();
  j["schedule"] = nlohmann::json::array();
  for (const RunResult::PoiSchedule& p : r.schedule) {
    j["schedule"].push_back({{"poi_id", p.poi_id},
                             {"planned_s", p.planned_s},
                             {"flown_s", p.flown_s ? number_or_null(*p.flown_s) : nlohmann::json()},
                             {"difference_s", p.flown_s ? number_or_null(*p.flown_s - p.planned_s)
                                                        : nlohmann::json()}});
  }
  j["max_arrival_difference_s"] =
      r.max_arrival_difference_s ? number_or_null(*r.max_arrival_difference_s) : nlohmann::json();
  j["selection"] = r.selection;
  j["route_start_s"] = metric(r.route_start_s);
  j["route_end_s"] = metric(r.route_end_s);
  j["replan_ms"] = {{"median", metric(r.replan.median_ms)},
                    {"p99", metric(r.replan.p99_ms)},
                    {"max", metric(r.replan.max_ms)},
                    {"mean", metric(r.replan.mean_ms)},
                    {"count", r.replan.count},
                    {"logs", r.replan.logs},
                    {"plan_samples", r.replan.plan_samples},
                    {"plan_unobserved", r.replan.plan_unobserved},
                    {"by_status", r.replan.by_status}};
  j["ticks_per_sim_s"] = metric(r.ticks_per_sim_s);
  j["processes"] = nlohmann::json::array();
  for (const ProcessLoad& p : r.processes) {
    j["processes"].push_back({{"process", p.process},
                              {"cpu_s_per_sim_s", p.cpu_s},
                              {"samples_in_per_sim_s", p.samples_in},
                              {"samples_out_per_sim_s", p.samples_out},
                              {"bytes_in_per_sim_s", p.bytes_in},
                              {"bytes_out_per_sim_s", p.bytes_out},
                              {"stage_wall_s_per_sim_s", stages_json(p.stages)}});
  }
  j["uavs"] = nlohmann::json::array();
  for (const UavResult& u : r.uavs) {
    const metrics::UavMetrics& d = u.deviation;
    j["uavs"].push_back(
        {{"id", d.uav_id},
         {"central", d.central},
         {"desired_distance_m", d.desired_distance_m},
         {"formation_dev_mean_m", d.formation_dev_mean_m},
         {"formation_dev_mean_pct", d.formation_dev_mean_pct},
         {"formation_dev_max_m", d.formation_dev_max_m},
         {"traj_dev_mean_m", d.traj_dev_mean_m},
         {"traj_dev_max_m", d.traj_dev_max_m},
         {"plan_dev_mean_m", d.plan_dev_mean_m},
         {"plan_dev_max_m", d.plan_dev_max_m},
         {"cross_track_mean_m", d.cross_track_mean_m},
         {"cross_track_max_m", d.cross_track_max_m},
         {"longest_without_optimized_s", number_or_null(u.longest_without_optimized_s)},
         {"path_length_m", d.path_length_m},
         {"min_clearance_m", number_or_null(u.min_clearance_m)},
         {"route_samples", d.route_samples}});
  }
  return j;
}

nlohmann::json summary_to_json(const EvaluationSummary& s) {
  auto stage_ms = [](const std::vector<std::pair<std::string, MeanStd>>& stages) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [name, v] : stages) j[name] = mean_std_json(v);
    return j;
  };
  nlohmann::json j;
  j["runs"] = s.runs;
  j["completed"] = s.completed;
  j["evaluated"] = s.evaluated;
  j["collisions_total"] = s.collisions_total;
  j["runs_with_collisions"] = s.runs_with_collisions;
  j["worst_min_clearance_m"] = number_or_null(s.worst_min_clearance_m);
  j["min_clearance_m"] = mean_std_json(s.min_clearance_m);
  j["coverage_efficiency"] = mean_std_json(s.coverage_efficiency);
  j["coverage_area_ratio"] = mean_std_json(s.coverage_area_ratio);
  j["prize_collected"] = mean_std_json(s.prize_collected);
  j["pois_in_window"] = mean_std_json(s.pois_in_window);
  j["completion_time_s"] = mean_std_json(s.completion_time_s);
  j["real_time_factor"] = mean_std_json(s.real_time_factor);
  j["replan_median_ms"] = mean_std_json(s.replan_median_ms);
  j["replan_p99_ms"] = mean_std_json(s.replan_p99_ms);
  j["plan_unobserved_pct"] = mean_std_json(s.plan_unobserved_pct);
  j["cpu_s_per_sim_s"] = {{"simworld", mean_std_json(s.cpu_simworld)},
                          {"groundstation", mean_std_json(s.cpu_groundstation)},
                          {"agent_mean", mean_std_json(s.cpu_agent_mean)},
                          {"agent_max", mean_std_json(s.cpu_agent_max)},
                          {"total", mean_std_json(s.cpu_total)}};
  j["agent_samples_in_per_sim_s"] = mean_std_json(s.agent_samples_in);
  j["agent_kbytes_in_per_sim_s"] = mean_std_json(s.agent_kbytes_in);
  j["samples_out_per_tick"] = mean_std_json(s.samples_out_per_tick);
  j["samples_in_per_tick"] = mean_std_json(s.samples_in_per_tick);
  j["stage_ms_per_tick"] = {{"simworld", stage_ms(s.simworld_stage_ms)},
                            {"agent_mean", stage_ms(s.agent_stage_ms)}};
  j["uavs"] = nlohmann::json::array();
  for (const UavSummary& u : s.uavs) {
    j["uavs"].push_back(
        {{"id", u.id},
         {"central", u.central},
         {"formation_dev_mean_m", mean_std_json(u.formation_dev_mean_m)},
         {"formation_dev_mean_pct", mean_std_json(u.formation_dev_mean_pct)},
         {"formation_dev_max_m", mean_std_json(u.formation_dev_max_m)},
         {"traj_dev_mean_m", mean_std_json(u.traj_dev_mean_m)},
         {"traj_dev_max_m", mean_std_json(u.traj_dev_max_m)},
         {"plan_dev_mean_m", mean_std_json(u.plan_dev_mean_m)},
         {"plan_dev_max_m", mean_std_json(u.plan_dev_max_m)},
         {"cross_track_mean_m", mean_std_json(u.cross_track_mean_m)},
         {"cross_track_max_m", mean_std_json(u.cross_track_max_m)},
         {"longest_without_optimized_s", mean_std_json(u.longest_without_optimized_s)},
         {"path_length_m", mean_std_json(u.path_length_m)}});
  }
  return j;
}

nlohmann::json results_json(const EvaluationInfo& info, const std::vector<RunResult>& runs) {
  nlohmann::json j;
  j["scenario"] = info.scenario_name;
  j["scenario_file"] = info.scenario_file;
  j["runs_requested"] = info.runs_requested;
  j["seed0"] = info.seed0;
  j["world_generator"] = info.world_generator;
  j["runs"] = nlohmann::json::array();
  for (const RunResult& r : runs) j["runs"].push_back(run_to_json(r));
  j["summary"] = summary_to_json(summarize(runs));
  return j;
}

std::string results_csv(const std::vector<RunResult>& runs) {
  std::ostringstream out;
  out << "run,seed,completed,collisions,min_clearance_m,coverage_efficiency,real_time_factor,"
         "replan_median_ms,replan_p99_ms,sim_time_s,prize_collected,pois_in_window,completion_time_"
         "s,"
         "uav_id,central,formation_dev_mean_m,formation_dev_mean_pct,formation_dev_max_m,traj_dev_"
         "mean_m,"
         "traj_dev_max_m,path_length_m,uav_min_clearance_m,plan_dev_mean_m,plan_dev_max_m,"
         "cross_track_mean_m,cross_track_max_m,longest_without_optimized_s\n";
  for (const RunResult& r : runs) {
    std::ostringstream head;
    head << r.index << "," << r.seed << "," << (r.completed ? 1 : 0) << ",";
    if (r.evaluated) {
      head << r.collisions << "," << csv_number(r.min_clearance_m) << ","
           << csv_number(r.coverage_efficiency) << "," << csv_number(r.real_time_factor) << ","
           << csv_number(r.replan.median_ms) << "," << csv_number(r.replan.p99_ms) << ","
           << csv_number(r.sim_time_s) << "," << csv_number(r.prize_collected) << ","
           << r.pois_in_window << ","
           << (r.completion_time_s ? csv_number(*r.completion_time_s) : "") << ",";
    } else {
      head << ",,,,,,,,,,";
    }
    if (r.uavs.empty()) {
      out << head.str() << ",,,,,,,,,,,,,\n";
      continue;
    }
    for (const UavResult& u : r.uavs) {
      const metrics::UavMetrics& d = u.deviation;
      out << head.str() << d.uav_id << "," << (d.central ? 1 : 0) << ","
          << csv_number(d.formation_dev_mean_m) << "," << csv_number(d.formation_dev_mean_pct)
          << "," << csv_number(d.formation_dev_max_m) << "," << csv_number(d.traj_dev_mean_m) << ","
          << csv_number(d.traj_dev_max_m) << "," << csv_number(d.path_length_m) << ","
          << csv_number(u.min_clearance_m) << "," << csv_number(d.plan_dev_mean_m) << ","
          << csv_number(d.plan_dev_max_m) << "," << csv_number(d.cross_track_mean_m) << ","
          << csv_number(d.cross_track_max_m) << "," << csv_number(u.longest_without_optimized_s)
          << "\n";
    }
  }
  return out.str();
}

bool write_results(const std::string& out_dir, const EvaluationInfo& info,
                   const std::vector<RunResult>& runs) {
  const std::filesystem::path dir(out_dir);
  bool ok = write_atomically(dir / "results.json", results_json(info, runs).dump(2) + "\n");
  ok = write_atomically(dir / "results.csv", results_csv(runs)) && ok;
  ok = write_atomically(dir / "report.md",
                        render_report(info.scenario_name, summarize(runs), runs)) &&
       ok;
  return ok;
}

}  // namespace swarm::eval
