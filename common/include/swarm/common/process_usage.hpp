// What one process used over its run: CPU time, peak memory and the DDS
// samples it wrote and received per topic. Each process writes it at the
// end of its run (`--usage-file`); swarm-eval reads it to report CPU seconds
// and messages per simulated second per process.
//
// File format (YAML, one file per process):
//   process: agent-3
//   wall_s: 71.2          # s, from process start to the report
//   cpu_user_s: 20.1      # s, all threads (getrusage RUSAGE_SELF)
//   cpu_sys_s: 9.7        # s
//   max_rss_kb: 81234     # peak resident set, KiB
//   topics:
//     - {topic: sim/state, direction: in, samples: 20011, bytes: 2881584}
//   stages:               # optional: wall s of the main loop per stage
//     - {stage: wait, wall_s: 40.2}
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace swarm {

// One topic's samples in one direction ("out" written, "in" received).
struct TopicUsage {
  std::string topic;
  std::string direction;
  uint64_t samples = 0;
  uint64_t bytes = 0;
};

// Wall time the process's main loop spent in one stage (stage_clock.hpp).
struct StageUsage {
  std::string stage;
  double wall_s = 0.0;
};

struct ProcessUsage {
  std::string process;
  double wall_s = 0.0;
  double cpu_user_s = 0.0;
  double cpu_sys_s = 0.0;
  uint64_t max_rss_kb = 0;
  std::vector<TopicUsage> topics;
  std::vector<StageUsage> stages;  // empty: the process does not time its stages

  double cpu_s() const { return cpu_user_s + cpu_sys_s; }
  // Sums over topics (both directions).
  uint64_t samples(const std::string& direction) const;
  uint64_t bytes(const std::string& direction) const;
};

// This process's CPU time and peak memory so far (all threads), with
// wall_s measured from `started`.
ProcessUsage measure_process_usage(const std::string& process,
                                   std::chrono::steady_clock::time_point started);

// Writes `usage` to `path` (atomically: a temporary file renamed); returns
// false and sets *error on failure. Called at the end of a run, so it
// reports rather than throws.
bool write_process_usage(const std::string& path, const ProcessUsage& usage, std::string* error);
// Reads a file written by write_process_usage; throws ConfigError naming
// the file, key and line for anything malformed.
ProcessUsage read_process_usage(const std::string& path);

}  // namespace swarm
