// The agents' replan logs, planner-<id>.csv (docs/logs.md): header
// `time,solve_ms,status,iterations,trigger,plan_samples,plan_unobserved`
// (logs without the last two columns are read too), one row per local
// replan; solve_ms is the wall-clock time of one replan in milliseconds.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace swarm::metrics {

struct ReplanSample {
  double time = 0.0;      // s, simulation time of the replan
  double solve_ms = 0.0;  // ms wall clock
  std::string status;
  int iterations = 0;
  std::string trigger;
  // The plan the replan broadcast: its samples ahead and those in space the
  // agent had no observation of (own or shared); nullopt: no plan (or an
  // older log).
  std::optional<int> plan_samples;
  std::optional<int> plan_unobserved;
};

struct ReplanLog {
  std::vector<ReplanSample> samples;
  // Rows that could not be read (wrong field count, not a number): a process
  // killed mid-write leaves a torn last line; they are counted, not fatal.
  std::size_t malformed_rows = 0;
};

// nullopt when the file does not exist ("no data"); throws
// std::runtime_error naming the file when it exists but its header is not
// the documented one.
std::optional<ReplanLog> read_replan_log(const std::string& path);

struct ReplanStats {
  std::size_t count = 0;   // replans over all UAVs
  double median_ms = 0.0;  // NaN when count == 0
  double p99_ms = 0.0;     // NaN when count == 0
  double max_ms = 0.0;     // NaN when count == 0
  double mean_ms = 0.0;    // NaN when count == 0
  std::map<std::string, std::size_t> by_status;
  std::size_t logs = 0;            // files that existed
  std::size_t malformed_rows = 0;  // summed over the files
  // Planned samples and the unobserved ones among them, over all plans.
  std::size_t plan_samples = 0;
  std::size_t plan_unobserved = 0;
};

// Statistics of all the logs' solve times together.
ReplanStats replan_stats(const std::vector<ReplanLog>& logs);

// The status of a replan whose optimized plan was accepted (the others are
// fallbacks: a brake, an emergency stop, invalid input).
inline constexpr const char* kOptimizedStatus = "optimized";

// Longest stretch of simulation time [s] in which one UAV's replans gave no
// optimized plan: from a replan that did not end "optimized" to the next
// one that did, or to end_s when none followed. 0 when every replan was
// optimized. Rows in log order (ascending time).
double longest_without_optimized_plan_s(const ReplanLog& log, double end_s);

}  // namespace swarm::metrics
