// The outcome of one evaluated run: what results.json / results.csv hold
// per run, and how a run that could not be flown or evaluated is recorded.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "swarm/common/process_usage.hpp"
#include "swarm/eval/evaluation_params.hpp"
#include "swarm/metrics/mission_metrics.hpp"
#include "swarm/metrics/replan_log.hpp"

namespace swarm::eval {

// How the launcher process ended (filled by the swarm-eval executable).
struct LaunchOutcome {
  bool started = false;    // the launcher (and the world generator) could be started
  int exit_code = -1;      // launcher exit code; -1 when killed or not started
  bool timed_out = false;  // killed after EvaluationParams::run_timeout_s()
  double wall_s = 0.0;     // s wall from start to exit
  std::string error;       // why it did not start or was killed
};

struct UavResult {
  metrics::UavMetrics deviation;  // Table I / II, path length
  double min_clearance_m = 0.0;   // smallest obstacle or UAV clearance of this UAV
  // Longest time [s] without an accepted optimized plan
  // (metrics::longest_without_optimized_plan_s, to the end of the run);
  // NaN without a replan log.
  double longest_without_optimized_s = std::numeric_limits<double>::quiet_NaN();
};

// One process's use of the machine over a run, per simulated second (its
// usage-<name>.yaml, process_usage.hpp).
struct ProcessLoad {
  std::string process;       // "simworld", "groundstation", "agent-3"
  double cpu_s = 0.0;        // CPU s (user + system, all threads) per simulated s
  double samples_in = 0.0;   // DDS samples received per simulated s
  double samples_out = 0.0;  // DDS samples written per simulated s
  double bytes_in = 0.0;     // payload bytes received per simulated s
  double bytes_out = 0.0;    // payload bytes written per simulated s
  // Wall s of the main loop per simulated s, per stage (agents and
  // simworld time their loops; stage_clock.hpp).
  std::vector<StageUsage> stages;
};

struct RunResult {
  int index = 0;
  unsigned seed = 0;
  int domain_id = 0;
  std::string run_dir;
  std::string world_file;
  // The launcher exited 0, the ground station reported "completed", and the
  // logs could be evaluated.
  bool completed = false;
  bool evaluated = false;             // metrics below are meaningful
  std::string failure;                // empty when completed
  std::vector<std::string> warnings;  // unreadable optional files
  LaunchOutcome launch;

  std::string mission_outcome;    // the ground station's word ("completed", ...); empty: no report
  double sim_time_s = 0.0;        // s simulated (last truth record)
  double real_time_factor = 0.0;  // simulated s per wall s
  int collisions = 0;             // all collision events (contact episodes)
  int collisions_obstacle = 0;
  int collisions_uav = 0;
  int collisions_ground = 0;
  double min_clearance_m = 0.0;  // min of the two below (+inf: nothing to hit)
  double min_obstacle_clearance_m = 0.0;
  double min_uav_clearance_m = 0.0;
  // Where and when the minima happened (for the post-mortem of a collision).
  double min_obstacle_time_s = 0.0;
  int min_obstacle_uav_id = 0;
  int min_obstacle_index = -1;  // world file order: cylinders, then boxes
  double min_uav_time_s = 0.0;
  int min_uav_pair_first = 0;
  int min_uav_pair_second = 0;
  double coverage_efficiency = 0.0;  // |flown ∩ reference| / |reference|
  double coverage_area_ratio = 0.0;  // |flown| / |reference|
  double prize_collected = 0.0;
  double prize_planned = 0.0;
  int pois_in_window = 0;
  int pois_planned = 0;
  // DESIGN.md's planned vs flown schedule: per POI of the tour (report
  // order) the planned and the flown arrival (central UAV within the
  // arrival radius), mission time; and the largest |difference|.
  struct PoiSchedule {
    unsigned poi_id = 0;
    double planned_s = 0.0;
    std::optional<double> flown_s;  // nullopt: not reached
  };
  std::vector<PoiSchedule> schedule;
  std::optional<double> max_arrival_difference_s;
  std::vector<std::string> selection;       // the report's swarm selection (Markdown lines)
  std::optional<double> completion_time_s;  // last landing; nullopt: not every UAV landed
  double route_start_s = 0.0;
  double route_end_s = 0.0;
  metrics::ReplanStats replan;
  std::vector<UavResult> uavs;  // ascending id
  // The processes that wrote a usage file (simworld, groundstation, agents
  // by id); empty when none did (e.g. every process was killed).
  std::vector<ProcessLoad> processes;
  double ticks_per_sim_s = 0.0;  // sim/clock samples simworld wrote per simulated s
};

// Evaluates a finished (or failed) run directory; never throws: a run whose
// logs cannot be read comes back with evaluated = false and the reason in
// `failure`.
RunResult evaluate_run(int index, unsigned seed, const std::string& run_dir,
                       const std::string& scenario_file, const LaunchOutcome& launch,
                       const EvaluationParams& params);

}  // namespace swarm::eval
