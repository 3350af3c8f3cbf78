// The two roles of the lockstep benchmark, with the real topics, message
// types, QoS profiles and waitset pattern of simworld and the agent
// (simworld/node/simworld_node.cpp, agent/node/agent_node.cpp), without any
// computation:
// - the simulator stand-in publishes, per tick, sim/depth where due, one
//   sim/state per UAV and sim/clock (with each live agent's newest
//   swarm/trajectory seq), then waits for every sim/actuators answer;
// - an agent stand-in waits for its clock, its own state (and the depth
//   frame that state announces) and, with peer exchange, for every peer's
//   trajectory the clock announces (as AgentCore::tick_ready does), then
//   publishes its trajectory when due, its odometry, and answers.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "swarm/common/shutdown.hpp"

namespace swarm::bench {

// Who reads a UAV's sim/state and sim/depth.
enum class StateTo {
  kOwn,  // each agent a reader of its own UAV's partition only (dds::ForUav)
  kAll,  // each agent reads every UAV's ("uav*") and drops the others: the old broadcast
};
const char* to_string(StateTo s);

// The messaging of one configuration.
struct TrafficConfig {
  int agents = 5;
  StateTo state_to = StateTo::kOwn;
  // Each agent publishes swarm/trajectory every `trajectory_period_ticks`
  // (real agents replan about every 0.1 s, 10 ticks at 100 Hz) and waits
  // for every peer's announced trajectory before answering.
  bool peer_exchange = false;
  int trajectory_period_ticks = 10;
  int control_points = 25;  // per trajectory (real local plans: 20-30)
  // A 160 x 120 depth frame per UAV at 15 Hz of simulated time (every
  // 6.67 ticks), which the agent waits for when its state announces it.
  bool depth = false;
};

// What bounds one configuration's run.
struct RunLimits {
  uint64_t ticks = 2000;
  uint64_t warmup_ticks = 100;  // first ticks, not measured (discovery, caches)
  double max_wall_s = 120.0;    // whole configuration, start-up included
  double startup_timeout_s = 30.0;
  double answer_timeout_s = 5.0;  // one tick's answers; longer means a lost agent
};

// Per measured tick, on CLOCK_MONOTONIC (shared by all processes), in ns.
struct SimTickTiming {
  int64_t start_ns = 0;      // before the first write of the tick
  int64_t published_ns = 0;  // after sim/clock was written
  int64_t done_ns = 0;       // after the last answer was taken
};
struct AgentTickTiming {
  uint64_t tick = 0;
  int64_t ready_ns = 0;     // every input of the tick present
  int64_t answered_ns = 0;  // sim/actuators written
};

struct SimResult {
  bool ok = false;
  std::string error;                 // when !ok
  std::vector<SimTickTiming> ticks;  // measured ticks only
  double sim_cpu_s = 0.0;            // simulator stand-in, measured ticks
  double agents_cpu_s = 0.0;         // all agents together, measured ticks
  double wall_s = 0.0;               // measured ticks
};

// What the simulator stand-in knows of the agent processes.
struct AgentProcesses {
  std::vector<pid_t> pids;  // for their CPU time
  // "" while every agent runs, else which one ended and how.
  std::function<std::string()> failure;
};

// Runs the simulator stand-in for the agents already started with
// agent_args(); measures ticks warmup+1..ticks. Run-time failures are in
// the result; DDS start-up errors throw dds::DdsError.
SimResult run_simulator(const TrafficConfig& config, const RunLimits& limits, uint32_t domain_id,
                        const AgentProcesses& agents, ShutdownSignal& shutdown);

// The hidden command line of agent stand-in `id` (1-based).
std::vector<std::string> agent_args(const std::string& self_exe, const TrafficConfig& config,
                                    const RunLimits& limits, uint32_t domain_id, int id,
                                    const std::string& timing_file);

struct AgentOptions {
  int id = 1;
  std::string timing_file;  // per-tick timings written here at exit
};
// Runs an agent stand-in until simworld's SIM_END, a signal, or the limits;
// returns the process exit code.
int run_agent(const TrafficConfig& config, const RunLimits& limits, uint32_t domain_id,
              const AgentOptions& options, ShutdownSignal& shutdown);

// Reads what run_agent wrote to `file`; empty if it cannot.
std::vector<AgentTickTiming> read_agent_timings(const std::string& file);

}  // namespace swarm::bench
