// The evaluation's output files in the --out folder, rewritten after every
// run (write to a temporary name, then rename), so a crash or Ctrl-C never
// leaves a half-written file and never loses a finished run:
//   results.json  {"scenario", "runs": [per run: seed, completed, collisions,
//                  min_clearance_m, coverage_efficiency, real_time_factor,
//                  replan_ms {median, p99}, uavs [id, formation_dev_mean_m,
//                  formation_dev_mean_pct, formation_dev_max_m,
//                  traj_dev_mean_m, traj_dev_max_m, path_length_m], extras],
//                  "summary"}; metrics of a run that was not evaluated, and
//                  undefined values (no replans, nothing to collide with),
//                  are null;
//   results.csv   one row per run and UAV;
//   report.md     render_report().
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "swarm/eval/run_result.hpp"
#include "swarm/eval/summary.hpp"

namespace swarm::eval {

struct EvaluationInfo {
  std::string scenario_name;
  std::string scenario_file;
  int runs_requested = 0;
  unsigned seed0 = 0;
  std::string world_generator;  // empty: the world is not varied
};

nlohmann::json run_to_json(const RunResult& run);
nlohmann::json summary_to_json(const EvaluationSummary& summary);
nlohmann::json results_json(const EvaluationInfo& info, const std::vector<RunResult>& runs);
std::string results_csv(const std::vector<RunResult>& runs);

// Writes results.json, results.csv and report.md into `out_dir`; returns
// false (and leaves the previous files) when a file cannot be written.
bool write_results(const std::string& out_dir, const EvaluationInfo& info,
                   const std::vector<RunResult>& runs);

}  // namespace swarm::eval
