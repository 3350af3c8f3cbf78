#include "swarm/eval/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "swarm/metrics/statistics.hpp"

namespace swarm::eval {
namespace {

// The paper's Table I and II (UAV 1..5), for the 5-UAV reference scenario.
constexpr double kPaperFormationMean_m[5] = {0.000, 0.359, 0.423, 0.327, 0.363};
constexpr double kPaperFormationMean_pct[5] = {0.0, 12.7, 14.9, 11.6, 12.8};
constexpr double kPaperFormationMax_m[5] = {0.000, 2.558, 3.294, 1.590, 2.053};
constexpr double kPaperTrajectoryMean_m[5] = {0.121, 0.188, 0.157, 0.153, 0.134};
constexpr double kPaperTrajectoryMax_m[5] = {1.427, 1.364, 1.333, 1.127, 1.074};
constexpr std::size_t kPaperSwarmSize = 5;

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return std::isinf(v) ? "inf" : "–";
  char b[48];
  std::snprintf(b, sizeof(b), "%.*f", digits, v);
  return b;
}

// One run's process loads into the summary's samples (nothing when the run
// has no usage files).
void add_process_loads(const RunResult& r, std::vector<double>& cpu_sim,
                       std::vector<double>& cpu_gs, std::vector<double>& cpu_agent,
                       std::vector<double>& cpu_agent_max, std::vector<double>& cpu_total,
                       std::vector<double>& agent_in, std::vector<double>& agent_kb_in,
                       std::vector<double>& out_per_tick, std::vector<double>& in_per_tick) {
  if (r.processes.empty()) return;
  double total = 0.0, agents = 0.0, agent_cpu = 0.0, agent_max = 0.0, in = 0.0, kb = 0.0;
  double written = 0.0, received = 0.0;
  for (const ProcessLoad& p : r.processes) {
    total += p.cpu_s;
    written += p.samples_out;
    received += p.samples_in;
    if (p.process == "simworld") cpu_sim.push_back(p.cpu_s);
    if (p.process == "groundstation") cpu_gs.push_back(p.cpu_s);
    if (p.process.rfind("agent-", 0) == 0) {
      agents += 1.0;
      agent_cpu += p.cpu_s;
      agent_max = std::max(agent_max, p.cpu_s);
      in += p.samples_in;
      kb += p.bytes_in / 1000.0;
    }
  }
  cpu_total.push_back(total);
  if (agents > 0.0) {
    cpu_agent.push_back(agent_cpu / agents);
    cpu_agent_max.push_back(agent_max);
    agent_in.push_back(in / agents);
    agent_kb_in.push_back(kb / agents);
  }
  if (r.ticks_per_sim_s > 0.0) {
    out_per_tick.push_back(written / r.ticks_per_sim_s);
    in_per_tick.push_back(received / r.ticks_per_sim_s);
  }
}

// Stage name -> ms per tick of one run, simworld's and the agents' mean.
void add_stage_times(const RunResult& r,
                     std::vector<std::pair<std::string, std::vector<double>>>& simworld,
                     std::vector<std::pair<std::string, std::vector<double>>>& agent) {
  if (r.ticks_per_sim_s <= 0.0) return;
  auto slot = [](std::vector<std::pair<std::string, std::vector<double>>>& v,
                 const std::string& name) -> std::vector<double>& {
    for (auto& [n, values] : v)
      if (n == name) return values;
    return v.emplace_back(name, std::vector<double>{}).second;
  };
  const double ms_per_tick = 1000.0 / r.ticks_per_sim_s;  // (wall s / sim s) -> ms / tick
  std::vector<std::pair<std::string, double>> agent_sum;
  int agents = 0;
  for (const ProcessLoad& p : r.processes) {
    if (p.stages.empty()) continue;
    if (p.process == "simworld") {
      for (const StageUsage& st : p.stages)
        slot(simworld, st.stage).push_back(st.wall_s * ms_per_tick);
    } else if (p.process.rfind("agent-", 0) == 0) {
      ++agents;
      for (const StageUsage& st : p.stages) {
        auto it = std::find_if(agent_sum.begin(), agent_sum.end(),
                               [&](const auto& e) { return e.first == st.stage; });
        if (it == agent_sum.end()) it = agent_sum.insert(agent_sum.end(), {st.stage, 0.0});
        it->second += st.wall_s * ms_per_tick;
      }
    }
  }
  for (const auto& [name, total] : agent_sum) slot(agent, name).push_back(total / agents);
}

}  // namespace

MeanStd mean_std(const std::vector<double>& values) {
  MeanStd m;
  m.n = values.size();
  m.mean = metrics::mean(values);
  m.stddev = metrics::sample_stddev(values);
  return m;
}

std::string format_mean_std(const MeanStd& v, int digits) {
  if (v.n == 0) return "–";
  if (v.n == 1) return fixed(v.mean, digits);
  return fixed(v.mean, digits) + " ± " + fixed(v.stddev, digits);
}

EvaluationSummary summarize(const std::vector<RunResult>& runs) {
  EvaluationSummary s;
  s.worst_min_clearance_m = std::numeric_limits<double>::infinity();
  std::vector<double> clearance, coverage, ratio, prize, prize_planned, pois, pois_planned,
      completion, rtf, sim, replan_median, replan_p99, replan_count, unobserved, cpu_sim, cpu_gs,
      cpu_agent, cpu_agent_max, cpu_total, agent_in, agent_kb_in, out_per_tick, in_per_tick;
  struct PerUav {
    bool central = false;
    std::vector<double> fm, fp, fx, tm, tx, pl, mc, pm, px, cm, cx, lw;
  };
  std::map<uint16_t, PerUav> per_uav;
  std::vector<std::pair<std::string, std::vector<double>>> sim_stages, agent_stages;
  for (const RunResult& r : runs) {
    ++s.runs;
    s.completed += r.completed ? 1 : 0;
    if (!r.evaluated) continue;
    ++s.evaluated;
    s.collisions_total += r.collisions;
    s.runs_with_collisions += r.collisions > 0 ? 1 : 0;
    s.worst_min_clearance_m = std::min(s.worst_min_clearance_m, r.min_clearance_m);
    // Means over the completed runs only: a timed-out or crashed run's
    // partial logs would bias the tables (its row in "Runs" still shows it).
    if (!r.completed) continue;
    if (std::isfinite(r.min_clearance_m)) clearance.push_back(r.min_clearance_m);
    coverage.push_back(r.coverage_efficiency);
    ratio.push_back(r.coverage_area_ratio);
    prize.push_back(r.prize_collected);
    prize_planned.push_back(r.prize_planned);
    pois.push_back(r.pois_in_window);
    pois_planned.push_back(r.pois_planned);
    if (r.completion_time_s) completion.push_back(*r.completion_time_s);
    rtf.push_back(r.real_time_factor);
    sim.push_back(r.sim_time_s);
    replan_count.push_back(static_cast<double>(r.replan.count));
    if (r.replan.plan_samples > 0) {
      unobserved.push_back(100.0 * static_cast<double>(r.replan.plan_unobserved) /
                           static_cast<double>(r.replan.plan_samples));
    }
    if (r.replan.count > 0) {
      replan_median.push_back(r.replan.median_ms);
      replan_p99.push_back(r.replan.p99_ms);
    }
    add_process_loads(r, cpu_sim, cpu_gs, cpu_agent, cpu_agent_max, cpu_total, agent_in,
                      agent_kb_in, out_per_tick, in_per_tick);
    add_stage_times(r, sim_stages, agent_stages);
    for (const UavResult& u : r.uavs) {
      PerUav& p = per_uav[u.deviation.uav_id];
      p.central = u.deviation.central;
      p.fm.push_back(u.deviation.formation_dev_mean_m);
      p.fp.push_back(u.deviation.formation_dev_mean_pct);
      p.fx.push_back(u.deviation.formation_dev_max_m);
      p.tm.push_back(u.deviation.traj_dev_mean_m);
      p.tx.push_back(u.deviation.traj_dev_max_m);
      p.pl.push_back(u.deviation.path_length_m);
      if (std::isfinite(u.min_clearance_m)) p.mc.push_back(u.min_clearance_m);
      p.pm.push_back(u.deviation.plan_dev_mean_m);
      p.px.push_back(u.deviation.plan_dev_max_m);
      p.cm.push_back(u.deviation.cross_track_mean_m);
      p.cx.push_back(u.deviation.cross_track_max_m);
      if (std::isfinite(u.longest_without_optimized_s))
        p.lw.push_back(u.longest_without_optimized_s);
    }
  }
  s.min_clearance_m = mean_std(clearance);
  s.coverage_efficiency = mean_std(coverage);
  s.coverage_area_ratio = mean_std(ratio);
  s.prize_collected = mean_std(prize);
  s.prize_planned = mean_std(prize_planned);
  s.pois_in_window = mean_std(pois);
  s.pois_planned = mean_std(pois_planned);
  s.completion_time_s = mean_std(completion);
  s.real_time_factor = mean_std(rtf);
  s.sim_time_s = mean_std(sim);
  s.replan_median_ms = mean_std(replan_median);
  s.replan_p99_ms = mean_std(replan_p99);
  s.replan_count = mean_std(replan_count);
  s.plan_unobserved_pct = mean_std(unobserved);
  s.cpu_simworld = mean_std(cpu_sim);
  s.cpu_groundstation = mean_std(cpu_gs);
  s.cpu_agent_mean = mean_std(cpu_agent);
  s.cpu_agent_max = mean_std(cpu_agent_max);
  s.cpu_total = mean_std(cpu_total);
  s.agent_samples_in = mean_std(agent_in);
  s.agent_kbytes_in = mean_std(agent_kb_in);
  s.samples_out_per_tick = mean_std(out_per_tick);
  s.samples_in_per_tick = mean_std(in_per_tick);
  for (const auto& [name, v] : sim_stages) s.simworld_stage_ms.emplace_back(name, mean_std(v));
  for (const auto& [name, v] : agent_stages) s.agent_stage_ms.emplace_back(name, mean_std(v));
  for (const auto& [id, p] : per_uav) {
    UavSummary u;
    u.id = id;
    u.central = p.central;
    u.formation_dev_mean_m = mean_std(p.fm);
    u.formation_dev_mean_pct = mean_std(p.fp);
    u.formation_dev_max_m = mean_std(p.fx);
    u.traj_dev_mean_m = mean_std(p.tm);
    u.traj_dev_max_m = mean_std(p.tx);
    u.path_length_m = mean_std(p.pl);
    u.min_clearance_m = mean_std(p.mc);
    u.plan_dev_mean_m = mean_std(p.pm);
    u.plan_dev_max_m = mean_std(p.px);
    u.cross_track_mean_m = mean_std(p.cm);
    u.cross_track_max_m = mean_std(p.cx);
    u.longest_without_optimized_s = mean_std(p.lw);
    s.uavs.push_back(u);
  }
  return s;
}

namespace {

// "Where the wall time goes": one table per process kind, ms per tick.
std::string stage_table(const EvaluationSummary& s) {
  std::ostringstream out;
  for (const auto& [title, stages] : {std::pair{"simworld", &s.simworld_stage_ms},
                                      std::pair{"agent (mean)", &s.agent_stage_ms}}) {
    if (stages->empty()) continue;
    double total = 0.0;
    for (const auto& [name, v] : *stages) total += v.mean;
    out << "\n## Where the wall time goes: " << title
        << " (ms per tick)\n\n| stage | ms | % |\n|---|---|---|\n";
    for (const auto& [name, v] : *stages) {
      out << "| " << name << " | " << format_mean_std(v, 3) << " | "
          << fixed(total > 0.0 ? 100.0 * v.mean / total : 0.0, 1) << " |\n";
    }
    out << "| total | " << fixed(total, 3) << " | 100.0 |\n";
  }
  return out.str();
}

// Planned vs flown arrival per POI (DESIGN.md "Planned vs flown
// schedule") for every run, with the largest difference; then the swarm
// selection of run 0 as the ground station reported it.
std::string schedule_table(const std::vector<RunResult>& runs) {
  std::ostringstream out;
  out << "\n## Planned vs flown arrival (mission time, s)\n\n"
         "| run | POI | planned | flown | flown - planned |\n|---|---|---|---|---|\n";
  for (const RunResult& r : runs) {
    for (const RunResult::PoiSchedule& p : r.schedule) {
      out << "| " << r.index << " | " << p.poi_id << " | " << fixed(p.planned_s, 1) << " | "
          << (p.flown_s ? fixed(*p.flown_s, 1) : std::string("not reached")) << " | "
          << (p.flown_s ? fixed(*p.flown_s - p.planned_s, 1) : std::string("–")) << " |\n";
    }
  }
  for (const RunResult& r : runs) {
    out << "\n- run " << r.index << ": largest |flown - planned| "
        << (r.max_arrival_difference_s ? fixed(*r.max_arrival_difference_s, 1) + " s"
                                       : std::string("– (no POI reached)"));
  }
  out << "\n";
  if (!runs.empty() && !runs.front().selection.empty()) {
    out << "\n";
    for (const std::string& line : runs.front().selection) {
      const bool heading = line.rfind("## ", 0) == 0;
      out << (heading ? line + " (run 0)" : line) << "\n";
      if (heading) out << "\n";
    }
  }
  return out.str();
}

}  // namespace

std::string render_report(const std::string& scenario_name, const EvaluationSummary& s,
                          const std::vector<RunResult>& runs) {
  std::ostringstream out;
  const bool paper = s.uavs.size() == kPaperSwarmSize;
  auto header = [&]() {
    out << "| Drone |";
    for (const UavSummary& u : s.uavs)
      out << " UAV " << u.id << (u.central ? " (central)" : "") << " |";
    out << "\n|---|";
    for (std::size_t i = 0; i < s.uavs.size(); ++i) out << "---|";
    out << "\n";
  };
  auto row = [&](const char* label, auto field, int digits) {
    out << "| " << label << " |";
    for (const UavSummary& u : s.uavs) out << " " << format_mean_std(field(u), digits) << " |";
    out << "\n";
  };
  auto paper_row = [&](const char* label, const double(&values)[5], int digits) {
    if (!paper) return;
    out << "| " << label << " |";
    for (std::size_t i = 0; i < kPaperSwarmSize; ++i)
      out << " " << fixed(values[i], digits) << " |";
    out << "\n";
  };
  out << "# swarm-eval: scenario " << scenario_name << "\n\n";
  out << "Runs: " << s.runs << ", completed: " << s.completed << ", evaluated: " << s.evaluated
      << ". Tables: mean ± std over the " << s.completed
      << " completed runs; collisions and the worst clearance over every evaluated run.\n\n";
  out << "## Table I: formation deviation (paper Eq. 7)\n\n";
  header();
  row(
      "Mean (m)", [](const UavSummary& u) { return u.formation_dev_mean_m; }, 3);
  row(
      "Mean (%)", [](const UavSummary& u) { return u.formation_dev_mean_pct; }, 1);
  row(
      "Max (m)", [](const UavSummary& u) { return u.formation_dev_max_m; }, 3);
  paper_row("Paper mean (m)", kPaperFormationMean_m, 3);
  paper_row("Paper mean (%)", kPaperFormationMean_pct, 1);
  paper_row("Paper max (m)", kPaperFormationMax_m, 3);
  out << "\n## Table II: trajectory deviation (paper Eq. 8)\n\n";
  header();
  row(
      "Mean (m)", [](const UavSummary& u) { return u.traj_dev_mean_m; }, 3);
  row(
      "Max (m)", [](const UavSummary& u) { return u.traj_dev_max_m; }, 3);
  paper_row("Paper mean (m)", kPaperTrajectoryMean_m, 3);
  paper_row("Paper max (m)", kPaperTrajectoryMax_m, 3);
  // The headline above is the strict definition (flown truth vs initial
  // global reference, DESIGN.md); these read Eq. 8 as the paper may have.
  row(
      "Executed plan vs global, mean (m)", [](const UavSummary& u) { return u.plan_dev_mean_m; },
      3);
  row(
      "Executed plan vs global, max (m)", [](const UavSummary& u) { return u.plan_dev_max_m; }, 3);
  row(
      "Cross-track, mean (m)", [](const UavSummary& u) { return u.cross_track_mean_m; }, 3);
  row(
      "Cross-track, max (m)", [](const UavSummary& u) { return u.cross_track_max_m; }, 3);
  out << "\n## Per UAV\n\n";
  header();
  row(
      "Path length (m)", [](const UavSummary& u) { return u.path_length_m; }, 1);
  row(
      "Min clearance (m)", [](const UavSummary& u) { return u.min_clearance_m; }, 3);
  row(
      "Longest without an optimized plan (s)",
      [](const UavSummary& u) { return u.longest_without_optimized_s; }, 1);
  out << "\n## Mission\n\n| metric | mean ± std |\n|---|---|\n";
  out << "| collisions (total over runs) | " << s.collisions_total << " (in "
      << s.runs_with_collisions << " runs) |\n";
  out << "| min clearance, worst run (m) | " << fixed(s.worst_min_clearance_m, 3) << " |\n";
  out << "| min clearance (m) | " << format_mean_std(s.min_clearance_m, 3) << " |\n";
  out << "| coverage efficiency (%) | "
      << format_mean_std({100.0 * s.coverage_efficiency.mean, 100.0 * s.coverage_efficiency.stddev,
                          s.coverage_efficiency.n},
                         1)
      << " |\n";
  out << "| covered area / straight-line area | " << format_mean_std(s.coverage_area_ratio, 3)
      << " |\n";
  out << "| prize collected (of planned) | " << format_mean_std(s.prize_collected, 1) << " (of "
      << format_mean_std(s.prize_planned, 1) << ") |\n";
  out << "| POIs in window (of planned) | " << format_mean_std(s.pois_in_window, 1) << " (of "
      << format_mean_std(s.pois_planned, 1) << ") |\n";
  out << "| completion time (s) | " << format_mean_std(s.completion_time_s, 1) << " |\n";
  out << "| simulated time (s) | " << format_mean_std(s.sim_time_s, 1) << " |\n";
  out << "| real-time factor (sim s / wall s) | " << format_mean_std(s.real_time_factor, 2)
      << " |\n";
  out << "| CPU s per simulated s: simworld | " << format_mean_std(s.cpu_simworld, 3) << " |\n";
  out << "| CPU s per simulated s: ground station | " << format_mean_std(s.cpu_groundstation, 3)
      << " |\n";
  out << "| CPU s per simulated s: agent (mean; busiest) | " << format_mean_std(s.cpu_agent_mean, 3)
      << "; " << format_mean_std(s.cpu_agent_max, 3) << " |\n";
  out << "| CPU s per simulated s: all processes | " << format_mean_std(s.cpu_total, 3) << " |\n";
  out << "| DDS samples received per simulated s, per agent | "
      << format_mean_std(s.agent_samples_in, 0) << " |\n";
  out << "| DDS payload kB received per simulated s, per agent | "
      << format_mean_std(s.agent_kbytes_in, 1) << " |\n";
  out << "| DDS samples per tick, all processes (written; received) | "
      << format_mean_std(s.samples_out_per_tick, 1) << "; "
      << format_mean_std(s.samples_in_per_tick, 1) << " |\n";
  out << "| replans per run | " << format_mean_std(s.replan_count, 0) << " |\n";
  out << "| replan median (ms) | " << format_mean_std(s.replan_median_ms, 2) << " |\n";
  out << "| replan p99 (ms) | " << format_mean_std(s.replan_p99_ms, 2) << " |\n";
  out << "| planned samples in unobserved space (%) | " << format_mean_std(s.plan_unobserved_pct, 2)
      << " |\n";
  out << stage_table(s);
  out << schedule_table(runs);
  out << "\n## Runs\n\n| run | seed | completed | collisions | min clearance (m) | coverage (%) | "
         "prize | sim s | RTF | note |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RunResult& r : runs) {
    out << "| " << r.index << " | " << r.seed << " | " << (r.completed ? "yes" : "NO") << " | ";
    if (r.evaluated) {
      out << r.collisions << " | " << fixed(r.min_clearance_m, 3) << " | "
          << fixed(100.0 * r.coverage_efficiency, 1) << " | " << fixed(r.prize_collected, 1)
          << " | " << fixed(r.sim_time_s, 1) << " | " << fixed(r.real_time_factor, 2) << " | ";
    } else {
      out << "– | – | – | – | – | – | ";
    }
    out << r.failure << " |\n";
  }
  return out.str();
}

}  // namespace swarm::eval
