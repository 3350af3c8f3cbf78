// lockstep_bench: the per-tick messaging overhead of the lockstep clock,
// measured against Cyclone's own ddsperf ping-pong on the same machine.
//
// Per configuration it starts N agent stand-ins (this binary with the hidden
// `--role agent`, each its own process and DDS participant: Cyclone
// short-cuts in-process delivery, which would not measure the real path),
// runs the simulator stand-in in this process for --ticks ticks and prints
// the tick round trip (first write of tick k to the last sim/actuators(k)
// taken), ticks per second and CPU per tick. See lockstep_roles.hpp for what
// each side does, docs/performance.md for results.
#include <limits.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "child_process.hpp"
#include "lockstep_roles.hpp"
#include "swarm/common/shutdown.hpp"
#include "swarm/dds/error.hpp"

namespace swarm::bench {
namespace {

// ddsperf's sample size (NOTES.md measured 256-byte ping-pong here).
constexpr int kDdsperfSampleBytes = 256;
// How long ddsperf's ping waits for its pong to be discovered, s.
constexpr int kDdsperfInitWait_s = 5;
// Extra time, beyond its own duration, ddsperf is given before it is killed.
constexpr std::chrono::seconds kDdsperfSlack{5};
// Time the agents get to leave after the simulator is done.
constexpr std::chrono::milliseconds kAgentExitTimeout{10000};
constexpr std::chrono::milliseconds kTerminateGrace{2000};

struct DdsperfOutcome {
  std::optional<DdsperfRoundTrip> result;
  std::string note;  // why there is no result, if there is none
};

// ddsperf ping/pong in two processes on `domain_id`, waitset triggered
// like the nodes.
DdsperfOutcome run_ddsperf(uint32_t domain_id, int seconds) {
  DdsperfOutcome out;
  if (!in_path("ddsperf")) {
    out.note = "ddsperf not found in PATH (Debian package cyclonedds-tools): no ratio";
    return out;
  }
  const std::string domain = std::to_string(domain_id);
  // -D counts from the start, discovery included.
  const int ping_s = seconds + 1;
  try {
    ChildProcess pong({"ddsperf", "-i", domain, "-D",
                       std::to_string(ping_s + kDdsperfInitWait_s + 2), "pong", "waitset"},
                      true);
    ChildProcess ping({"ddsperf", "-i", domain, "-D", std::to_string(ping_s), "-Qminmatch:1",
                       "-Qinitwait:" + std::to_string(kDdsperfInitWait_s), "ping", "size",
                       std::to_string(kDdsperfSampleBytes), "waitset"},
                      true);
    const std::string text =
        ping.read_stdout(std::chrono::seconds(ping_s + kDdsperfInitWait_s) + kDdsperfSlack);
    const std::optional<int> ping_status = ping.wait_for(kTerminateGrace);
    pong.terminate(kTerminateGrace);
    out.result = parse_ddsperf_ping(text);
    if (!out.result) {
      out.note = "ddsperf ping printed no round-trip line (exit status " +
                 (ping_status ? std::to_string(*ping_status) : std::string("none")) + ")";
    }
  } catch (const std::exception& e) {
    out.note = std::string("ddsperf failed: ") + e.what();
  }
  return out;
}

struct ConfigRow {
  TrafficConfig config;
  bool ok = false;
  std::string error;
  Percentiles round_trip_us;
  double ticks_per_s = 0.0;
  double sim_cpu_us_per_tick = 0.0;
  double agents_cpu_us_per_tick = 0.0;
  Percentiles publish_us;    // first write .. sim/clock written
  Percentiles inputs_us;     // first write .. the last agent has all its inputs
  Percentiles answer_in_us;  // the last answer written .. taken by the simulator
};

std::string self_exe() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  return std::string(buf, static_cast<std::size_t>(n));
}

// Per-tick breakdown from the simulator's and the agents' timestamps.
void breakdown(const SimResult& sim, uint64_t first_tick,
               const std::vector<std::vector<AgentTickTiming>>& agents, ConfigRow& row) {
  struct Latest {
    int64_t ready_ns = 0, answered_ns = 0;
    int agents = 0;
  };
  std::map<uint64_t, Latest> latest;
  for (const auto& timings : agents) {
    for (const AgentTickTiming& t : timings) {
      Latest& l = latest[t.tick];
      l.ready_ns = std::max(l.ready_ns, t.ready_ns);
      l.answered_ns = std::max(l.answered_ns, t.answered_ns);
      ++l.agents;
    }
  }
  std::vector<double> publish, inputs, answer_in;
  for (std::size_t i = 0; i < sim.ticks.size(); ++i) {
    const SimTickTiming& s = sim.ticks[i];
    publish.push_back(static_cast<double>(s.published_ns - s.start_ns) * 1e-3);
    auto it = latest.find(first_tick + i);
    if (it == latest.end() || it->second.agents != row.config.agents) continue;
    inputs.push_back(static_cast<double>(it->second.ready_ns - s.start_ns) * 1e-3);
    answer_in.push_back(static_cast<double>(s.done_ns - it->second.answered_ns) * 1e-3);
  }
  row.publish_us = percentiles(publish);
  row.inputs_us = percentiles(inputs);
  row.answer_in_us = percentiles(answer_in);
}

ConfigRow run_config(const TrafficConfig& config, const RunLimits& limits, uint32_t domain_id,
                     ShutdownSignal& shutdown) {
  ConfigRow row;
  row.config = config;
  std::string dir_template = (std::filesystem::temp_directory_path() / "lockstep-bench-XXXXXX");
  if (mkdtemp(dir_template.data()) == nullptr) {
    row.error = "cannot create a temporary directory";
    return row;
  }
  const std::filesystem::path dir(dir_template);
  std::vector<std::string> timing_files;
  std::vector<ChildProcess> agents;  // terminated and reaped by their destructors
  SimResult sim;
  try {
    const std::string exe = self_exe();
    agents.reserve(static_cast<std::size_t>(config.agents));
    for (int i = 1; i <= config.agents; ++i) {
      timing_files.push_back(dir / ("agent-" + std::to_string(i) + ".txt"));
      agents.emplace_back(agent_args(exe, config, limits, domain_id, i, timing_files.back()),
                          false);
    }
    AgentProcesses view;
    for (const ChildProcess& a : agents) view.pids.push_back(a.pid());
    view.failure = [&agents]() -> std::string {
      for (std::size_t i = 0; i < agents.size(); ++i) {
        if (const std::optional<int> st = agents[i].poll())
          return "agent " + std::to_string(i + 1) + " ended with status " + std::to_string(*st);
      }
      return "";
    };
    sim = run_simulator(config, limits, domain_id, view, shutdown);
  } catch (const std::exception& e) {
    sim.ok = false;
    sim.error = e.what();
  }
  // The agents leave on SIM_END; any still there after the timeout (or
  // after a failure) are terminated.
  const auto deadline = std::chrono::steady_clock::now() + kAgentExitTimeout;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    std::optional<int> st =
        sim.ok ? agents[i].wait_for(std::max(left, std::chrono::milliseconds(0))) : std::nullopt;
    const int status = st ? *st : agents[i].terminate(kTerminateGrace);
    if (sim.ok && status != 0 && row.error.empty())
      row.error = "agent " + std::to_string(i + 1) + " ended with status " + std::to_string(status);
  }
  if (!sim.ok) row.error = sim.error;
  row.ok = sim.ok && row.error.empty();
  if (row.ok) {
    std::vector<double> rtt;
    for (const SimTickTiming& t : sim.ticks)
      rtt.push_back(static_cast<double>(t.done_ns - t.start_ns) * 1e-3);
    row.round_trip_us = percentiles(rtt);
    const double n = static_cast<double>(sim.ticks.size());
    row.ticks_per_s = sim.wall_s > 0 ? n / sim.wall_s : 0.0;
    row.sim_cpu_us_per_tick = n > 0 ? sim.sim_cpu_s / n * 1e6 : 0.0;
    row.agents_cpu_us_per_tick = n > 0 ? sim.agents_cpu_s / n * 1e6 : 0.0;
    std::vector<std::vector<AgentTickTiming>> timings;
    for (const std::string& f : timing_files) timings.push_back(read_agent_timings(f));
    breakdown(sim, limits.warmup_ticks + 1, timings, row);
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return row;
}

void print_header() {
  std::printf(
      "| agents | state to | peer exchange | depth | ticks | round trip median µs | p90 µs | p99 "
      "µs "
      "| ticks/s | sim CPU µs/tick | agents CPU µs/tick | median / ddsperf | publish µs | "
      "inputs in µs | answer in µs |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
}

void print_row(const ConfigRow& r, const std::optional<DdsperfRoundTrip>& ddsperf) {
  const TrafficConfig& c = r.config;
  const std::string peer =
      c.peer_exchange ? "every " + std::to_string(c.trajectory_period_ticks) + " ticks" : "no";
  if (!r.ok) {
    std::printf("| %d | %s | %s | %s | FAILED: %s |\n", c.agents, to_string(c.state_to),
                peer.c_str(), c.depth ? "yes" : "no", r.error.c_str());
    std::fflush(stdout);
    return;
  }
  char ratio[32] = "n/a";
  if (ddsperf && ddsperf->round_trip_us.median > 0)
    std::snprintf(ratio, sizeof(ratio), "%.1f",
                  r.round_trip_us.median / ddsperf->round_trip_us.median);
  std::printf(
      "| %d | %s | %s | %s | %zu | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %s | %.0f | %.0f | "
      "%.0f |\n",
      c.agents, to_string(c.state_to), peer.c_str(), c.depth ? "yes" : "no", r.round_trip_us.count,
      r.round_trip_us.median, r.round_trip_us.p90, r.round_trip_us.p99, r.ticks_per_s,
      r.sim_cpu_us_per_tick, r.agents_cpu_us_per_tick, ratio, r.publish_us.median,
      r.inputs_us.median, r.answer_in_us.median);
  std::fflush(stdout);
}

}  // namespace
}  // namespace swarm::bench

int main(int argc, char** argv) {
  using namespace swarm::bench;
  // First, before any thread exists (see shutdown.hpp).
  swarm::ShutdownSignal shutdown;

  CLI::App app{
      "lockstep_bench: the lockstep round trip without computation (simulator stand-in -> N "
      "agent processes -> simulator) with the real topics, types, QoS and waitset pattern, "
      "and the ratio to Cyclone's ddsperf ping-pong. Not a test: it prints a table."};
  std::vector<int> agent_counts{5};
  std::string state_to = "own";
  TrafficConfig base;
  bool sweep = false;
  RunLimits limits;
  int repeat = 1;
  unsigned domain_id = 225;
  int ddsperf_s = 5;
  // Hidden: the agent stand-in's own command line (agent_args).
  std::string role = "bench";
  int id = 0;
  std::string timing_file;
  app.add_option("--agents", agent_counts, "Agents per configuration, a list: 1,5,25")
      ->delimiter(',')
      ->check(CLI::Range(1, 64));
  app.add_option("--state-to", state_to,
                 "Readers of sim/state and sim/depth: own (each agent its UAV's partition), all "
                 "(every agent every UAV's: the old broadcast), both")
      ->check(CLI::IsMember({"own", "all", "both"}))
      ->capture_default_str();
  app.add_flag("--peer-exchange", base.peer_exchange,
               "Agents publish swarm/trajectory and wait for every peer's announced one");
  app.add_option("--trajectory-period", base.trajectory_period_ticks,
                 "Ticks between an agent's trajectories (10: a replan every 0.1 s at 100 Hz)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--control-points", base.control_points, "Control points per trajectory")
      ->check(CLI::Range(4, 64))
      ->capture_default_str();
  app.add_flag("--depth", base.depth, "A 160x120 depth frame per UAV at 15 Hz (every 6.67 ticks)");
  app.add_flag("--sweep", sweep,
               "Run each agent count and state-to with no exchange, peer exchange, and peer "
               "exchange plus depth (ignores --peer-exchange and --depth)");
  app.add_option("--ticks", limits.ticks, "Ticks per configuration")
      ->check(CLI::Range(10, 100000))
      ->capture_default_str();
  app.add_option("--repeat", repeat, "Runs of each configuration")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  app.add_option("--max-wall", limits.max_wall_s, "Wall-time limit of one configuration, s")
      ->check(CLI::Range(5.0, 3600.0))
      ->capture_default_str();
  app.add_option("--domain-id", domain_id,
                 "DDS domain id of the benchmark; ddsperf runs on the next one")
      ->check(CLI::Range(0, 229))
      ->capture_default_str();
  app.add_option("--ddsperf-seconds", ddsperf_s, "Duration of the ddsperf ping-pong, 0 = skip it")
      ->check(CLI::Range(0, 60))
      ->capture_default_str();
  app.add_option("--role", role)->group("")->check(CLI::IsMember({"bench", "agent"}));
  app.add_option("--id", id)->group("")->check(CLI::Range(1, 64));
  app.add_option("--timing-file", timing_file)->group("");
  CLI11_PARSE(app, argc, argv);

  // As every process of the project: never Cyclone unconfigured (it would
  // use a non-loopback interface), and ddsperf inherits the same URI.
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri == nullptr || *uri == '\0') {
    std::cerr << "lockstep_bench: CYCLONEDDS_URI is not set; refusing to run Cyclone DDS or "
                 "ddsperf unconfigured. Use the loopback configuration: "
                 "CYCLONEDDS_URI=file://$PWD/deploy/cyclonedds/local.xml\n";
    return 2;
  }
  // Ticks measured after the warm-up: a fifth of the run, at most 100.
  constexpr uint64_t kMaxWarmupTicks = 100;
  limits.warmup_ticks = std::min<uint64_t>(kMaxWarmupTicks, limits.ticks / 5);

  try {
    if (role == "agent") {
      TrafficConfig c = base;
      c.agents = agent_counts.front();
      c.state_to = state_to == "all" ? StateTo::kAll : StateTo::kOwn;
      if (id < 1 || id > c.agents || timing_file.empty()) {
        std::cerr << "lockstep_bench: --role agent needs --id 1..N and --timing-file\n";
        return 2;
      }
      return run_agent(c, limits, domain_id, AgentOptions{id, timing_file}, shutdown);
    }

    std::vector<TrafficConfig> configs;
    std::vector<StateTo> targets;
    if (state_to != "all") targets.push_back(StateTo::kOwn);
    if (state_to != "own") targets.push_back(StateTo::kAll);
    std::vector<std::pair<bool, bool>> traffic;  // peer exchange, depth
    if (sweep)
      traffic = {{false, false}, {true, false}, {true, true}};
    else
      traffic = {{base.peer_exchange, base.depth}};
    for (int n : agent_counts)
      for (auto [peer, depth] : traffic)
        for (StateTo t : targets)
          for (int r = 0; r < repeat; ++r) {
            TrafficConfig c = base;
            c.agents = n;
            c.state_to = t;
            c.peer_exchange = peer;
            c.depth = depth;
            configs.push_back(c);
          }

    std::string command;
    for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
    std::printf("lockstep_bench: %s\nCYCLONEDDS_URI=%s\n", command.c_str(), uri);
    std::printf("%zu configuration(s), %llu ticks each (first %llu not measured), domain %u\n",
                configs.size(), static_cast<unsigned long long>(limits.ticks),
                static_cast<unsigned long long>(limits.warmup_ticks), domain_id);
    std::optional<DdsperfRoundTrip> ddsperf;
    if (ddsperf_s > 0) {
      const DdsperfOutcome d = run_ddsperf(domain_id + 1, ddsperf_s);
      ddsperf = d.result;
      if (ddsperf) {
        std::printf(
            "ddsperf ping-pong (%d-byte samples, waitset, two processes, %d s): round trip median "
            "%.1f µs, p90 %.1f µs, p99 %.1f µs (%lld round trips)\n",
            kDdsperfSampleBytes, ddsperf->seconds, ddsperf->round_trip_us.median,
            ddsperf->round_trip_us.p90, ddsperf->round_trip_us.p99, ddsperf->round_trips);
      } else {
        std::printf("ddsperf: %s\n", d.note.c_str());
      }
    } else {
      std::printf("ddsperf: skipped (--ddsperf-seconds 0): no ratio\n");
    }
    std::printf("\n");
    print_header();
    int failed = 0;
    for (const TrafficConfig& c : configs) {
      if (shutdown.requested()) break;
      const ConfigRow row = run_config(c, limits, domain_id, shutdown);
      if (!row.ok) ++failed;
      print_row(row, ddsperf);
    }
    std::printf(
        "\nround trip: first write of tick k to the last sim/actuators(k) taken; publish: the "
        "simulator's writes of a tick; inputs in: until the slowest agent holds all its inputs; "
        "answer in: from the last answer written until the simulator took it (medians).\n");
    if (shutdown.requested()) {
      std::printf("interrupted\n");
      return 130;
    }
    return failed == 0 ? 0 : 1;
  } catch (const swarm::dds::DdsError& e) {
    std::cerr << "lockstep_bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lockstep_bench: " << e.what() << "\n";
    return 2;
  }
}
