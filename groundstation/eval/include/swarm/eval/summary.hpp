// Mean ± standard deviation over the runs, per UAV (the paper's Tables I
// and II) and per run-level metric, and their text layout.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "swarm/eval/run_result.hpp"

namespace swarm::eval {

struct MeanStd {
  double mean = 0.0;    // NaN when n == 0
  double stddev = 0.0;  // sample standard deviation; NaN when n == 0
  std::size_t n = 0;
};

MeanStd mean_std(const std::vector<double>& values);
// "0.359 ± 0.021" (or "–" when n == 0); the ± part is left out for n == 1.
std::string format_mean_std(const MeanStd& v, int digits);

struct UavSummary {
  uint16_t id = 0;
  bool central = false;
  MeanStd formation_dev_mean_m, formation_dev_mean_pct, formation_dev_max_m;
  MeanStd traj_dev_mean_m, traj_dev_max_m, path_length_m, min_clearance_m;
  // Beside Table II: the paper's reading of Eq. 8 (executed plan vs initial
  // global reference) and the cross-track part (metrics::UavMetrics).
  MeanStd plan_dev_mean_m, plan_dev_max_m, cross_track_mean_m, cross_track_max_m;
  MeanStd longest_without_optimized_s;
};

// Counts over all runs; collisions and the worst clearance over the
// evaluated runs (partial logs of failed runs included: a collision is a
// collision); every mean ± std over the completed runs only.
struct EvaluationSummary {
  int runs = 0;
  int completed = 0;
  int evaluated = 0;
  int collisions_total = 0;
  int runs_with_collisions = 0;
  double worst_min_clearance_m = 0.0;  // smallest over the runs (+inf: nothing to hit)
  MeanStd min_clearance_m, coverage_efficiency, coverage_area_ratio, prize_collected, prize_planned,
      pois_in_window, pois_planned, completion_time_s, real_time_factor, sim_time_s,
      replan_median_ms, replan_p99_ms, replan_count,
      // Share of the planned trajectory samples (every replan's plan ahead,
      // all UAVs) in space the agent had no observation of, own or shared,
      // when it planned them [%] (tick_rules.hpp plan_coverage).
      plan_unobserved_pct;
  // Machine use per simulated second, over the completed runs with usage
  // files: CPU s of simworld, the ground station, an agent (mean over the
  // agents of a run, and the busiest one), all processes; DDS samples and
  // payload kB an agent receives (mean over the agents); samples written
  // and received by all processes per tick.
  MeanStd cpu_simworld, cpu_groundstation, cpu_agent_mean, cpu_agent_max, cpu_total,
      agent_samples_in, agent_kbytes_in, samples_out_per_tick, samples_in_per_tick;
  // Where the main loops' wall time goes, ms per tick per stage: simworld's
  // and an agent's (mean over the agents of a run), over the completed
  // runs with usage files; stages in the order the processes report them.
  std::vector<std::pair<std::string, MeanStd>> simworld_stage_ms, agent_stage_ms;
  std::vector<UavSummary> uavs;  // ascending id
};

EvaluationSummary summarize(const std::vector<RunResult>& runs);

// The report body (Markdown): Table I and Table II in the paper's layout
// (one column per UAV, mean ± std over the runs; with the paper's values
// beside them for a 5-UAV swarm), the run-level metrics and one line per run.
std::string render_report(const std::string& scenario_name, const EvaluationSummary& summary,
                          const std::vector<RunResult>& runs);

}  // namespace swarm::eval
