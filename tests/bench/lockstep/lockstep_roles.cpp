#include "lockstep_roles.hpp"

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "child_process.hpp"
#include "swarm/dds/entities.hpp"

namespace swarm::bench {
namespace {

// Control rate of the lockstep tick (simworld's default control_rate_hz).
constexpr int kControlRateHz = 100;
constexpr double kTickDt_s = 1.0 / kControlRateHz;
// Depth camera rate (simworld's camera.rate_hz) and frame size.
constexpr int kCameraRateHz = 15;
constexpr uint16_t kDepthWidth_px = 160;
constexpr uint16_t kDepthHeight_px = 120;
constexpr double kDepthFocal_px = 80.0;        // 90 degree horizontal field of view
constexpr uint16_t kDepthFreeSpace_mm = 8000;  // any plausible range
// Rotors of the benchmark vehicle and a hover speed (rad/s).
constexpr int kRotors = 4;
constexpr double kHoverRotorSpeed_rps = 450.0;
// Knot interval and degree of the published local B-spline (the planner's).
constexpr double kKnotInterval_s = 0.1;
constexpr uint8_t kSplineDegree = 3;
// Longest single waitset wait, as in the nodes: timeouts and signals are
// looked at least this often.
constexpr std::chrono::milliseconds kMaxWaitSlice{50};
// Agent heartbeat period, s wall (config/scenarios/default.yaml).
constexpr double kHeartbeatPeriod_s = 0.2;
// After SIM_END, how long the simulator waits for the agents to leave
// before it deletes its participant (so that SIM_END is delivered).
constexpr double kLeaveTimeout_s = 5.0;

// CLOCK_MONOTONIC, which every process on the host shares: agent and
// simulator timestamps can be subtracted.
int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
double now_s() { return static_cast<double>(now_ns()) * 1e-9; }

std::chrono::nanoseconds until(double deadline_s) {
  const double left = std::max(deadline_s - now_s(), 0.0);
  return std::min<std::chrono::nanoseconds>(
      kMaxWaitSlice, std::chrono::nanoseconds(static_cast<int64_t>(left * 1e9)));
}

// Depth frame n of a UAV is due at tick k when the camera's frame counter
// (frames at kCameraRateHz of simulated time) advances between k-1 and k.
bool depth_due(uint64_t tick) {
  return (tick * kCameraRateHz) / kControlRateHz != ((tick - 1) * kCameraRateHz) / kControlRateHz;
}

template <class T>
int32_t matched_writers(const dds::Reader<T>& reader) {
  dds_subscription_matched_status_t st;
  const dds_return_t rc = dds_get_subscription_matched_status(reader.handle(), &st);
  return rc < 0 ? rc : static_cast<int32_t>(st.current_count);
}

// The waitset of a role wakes on a signal through this guard condition.
// The callback keeps only the handle: a signal after the participant is
// gone makes Cyclone refuse a stale handle, nothing worse.
void wake_on_signal(ShutdownSignal& shutdown, const dds::GuardCondition& guard) {
  const dds_entity_t handle = guard.handle();
  shutdown.on_signal([handle] { dds_set_guardcondition(handle, true); });
}

swarm_msgs_SimState hover_state(uint16_t id, uint64_t tick, uint32_t depth_seq) {
  swarm_msgs_SimState m{};
  m.uav_id = id;
  m.tick = tick;
  m.stamp = static_cast<double>(tick) * kTickDt_s;
  m.position = {2.0 * id, 0.0, 2.0};
  m.orientation = {1.0, 0.0, 0.0, 0.0};
  m.specific_force = {0.0, 0.0, 9.81};
  m.depth_seq = depth_seq;
  return m;
}

std::string describe(const char* what, int32_t have, int32_t want) {
  return std::string(what) + " " + std::to_string(have) + "/" + std::to_string(want);
}

}  // namespace

const char* to_string(StateTo s) { return s == StateTo::kOwn ? "own" : "all"; }

SimResult run_simulator(const TrafficConfig& config, const RunLimits& limits, uint32_t domain_id,
                        const AgentProcesses& agents, ShutdownSignal& shutdown) {
  SimResult result;
  const int n = config.agents;
  const double run_deadline_s = now_s() + limits.max_wall_s;
  const dds::SampleLimits sample_limits = dds::swarm_limits(n);
  dds::Participant participant(domain_id);
  dds::Topic<swarm_msgs_Clock> clock_topic(participant);
  dds::Topic<swarm_msgs_SimState> state_topic(participant);
  dds::Topic<swarm_msgs_DepthImage> depth_topic(participant);
  dds::Topic<swarm_msgs_Actuators> actuators_topic(participant);
  dds::Topic<swarm_msgs_SimEvent> events_topic(participant);
  dds::Topic<swarm_msgs_Heartbeat> heartbeat_topic(participant);
  dds::Writer<swarm_msgs_Clock> clock_writer(participant, clock_topic);
  dds::Writer<swarm_msgs_SimEvent> events_writer(participant, events_topic);
  // One writer per UAV, in that UAV's partition, as simworld has them.
  std::vector<dds::Writer<swarm_msgs_SimState>> state_writers;
  std::vector<dds::Writer<swarm_msgs_DepthImage>> depth_writers;
  for (int i = 1; i <= n; ++i) {
    const dds::ForUav uav{static_cast<uint16_t>(i)};
    state_writers.emplace_back(participant, state_topic, uav, dds::QosProfile::kSimStateLockstep);
    if (config.depth)
      depth_writers.emplace_back(participant, depth_topic, uav, dds::QosProfile::kDepthLockstep);
  }
  dds::Reader<swarm_msgs_Actuators> actuators_reader(participant, actuators_topic, sample_limits);
  dds::Reader<swarm_msgs_Heartbeat> heartbeat_reader(participant, heartbeat_topic, sample_limits);
  dds::GuardCondition wake(participant);
  dds::WaitSet waitset(participant);
  waitset.attach(actuators_reader);
  waitset.attach(heartbeat_reader);
  waitset.attach(wake);
  wake_on_signal(shutdown, wake);

  auto fail = [&result](const std::string& what, dds_return_t rc) {
    result.error = what + ": " + dds::retcode_text(rc);
    return result;
  };

  // Start-up: every agent has announced itself (it does so once it matched
  // all its peers, see run_agent) and every endpoint pair is matched, so
  // that no reliable volatile sample of tick 1 is written before its reader
  // exists.
  const int32_t per_uav_readers = config.state_to == StateTo::kOwn ? 1 : n;
  std::set<uint16_t> joined;
  const double startup_deadline_s = now_s() + limits.startup_timeout_s;
  auto missing = [&]() -> std::string {
    std::string m;
    auto need = [&m](const char* what, int32_t have, int32_t want) {
      if (have < want) m += (m.empty() ? "" : ", ") + describe(what, have, want);
    };
    need("agents announced", static_cast<int32_t>(joined.size()), n);
    need("sim/actuators writers", matched_writers(actuators_reader), n);
    need("sim/clock readers", clock_writer.matched_readers(), n);
    need("sim/events readers", events_writer.matched_readers(), n);
    for (const auto& w : state_writers)
      need("sim/state readers", w.matched_readers(), per_uav_readers);
    for (const auto& w : depth_writers)
      need("sim/depth readers", w.matched_readers(), per_uav_readers);
    return m;
  };
  for (std::string m = missing(); !m.empty(); m = missing()) {
    if (shutdown.requested()) {
      result.error = "interrupted during start-up";
      return result;
    }
    if (now_s() > startup_deadline_s) {
      result.error = "start-up timeout: " + m;
      return result;
    }
    if (std::string f = agents.failure(); !f.empty()) {
      result.error = "during start-up " + f;
      return result;
    }
    if (const int wrc = waitset.wait(kMaxWaitSlice); wrc < 0) return fail("waitset wait", wrc);
    if (const int rc =
            heartbeat_reader.take([&](const swarm_msgs_Heartbeat& hb, const dds_sample_info_t&) {
              joined.insert(hb.uav_id);
            });
        rc < 0) {
      result.error = "take swarm/heartbeat: " + dds::retcode_text(rc);
      return result;
    }
  }

  std::vector<uint32_t> trajectory_seq(n + 1, 0);  // by UAV id: newest seq an answer reported
  std::vector<uint32_t> depth_seq(n + 1, 0);       // by UAV id: newest frame sent
  std::vector<uint16_t> depth_pixels(static_cast<std::size_t>(kDepthWidth_px) * kDepthHeight_px,
                                     kDepthFreeSpace_mm);
  std::vector<char> answered(n + 1, 0);
  swarm_msgs_TrajectoryMark marks[swarm_msgs_MAX_UAVS];
  result.ticks.reserve(limits.ticks - limits.warmup_ticks);
  double cpu_start_s = 0.0, agents_cpu_start_s = 0.0, wall_start_s = 0.0;
  auto agents_cpu = [&agents]() {
    double sum = 0.0;
    for (pid_t p : agents.pids) sum += process_cpu_s(p).value_or(0.0);
    return sum;
  };

  for (uint64_t k = 1; k <= limits.ticks; ++k) {
    if (k == limits.warmup_ticks + 1) {
      cpu_start_s = self_cpu_s().value_or(0.0);
      agents_cpu_start_s = agents_cpu();
      wall_start_s = now_s();
    }
    SimTickTiming t;
    t.start_ns = now_ns();
    // As simworld: depth first, so that a state announcing frame n is never
    // seen before frame n was sent.
    if (config.depth && depth_due(k)) {
      for (int i = 1; i <= n; ++i) {
        swarm_msgs_DepthImage d{};
        d.uav_id = static_cast<uint16_t>(i);
        d.seq = ++depth_seq[i];
        d.stamp = static_cast<double>(k) * kTickDt_s;
        d.width = kDepthWidth_px;
        d.height = kDepthHeight_px;
        d.fx = d.fy = kDepthFocal_px;
        d.cx = kDepthWidth_px / 2.0;
        d.cy = kDepthHeight_px / 2.0;
        d.camera_position = {2.0 * i, 0.0, 2.0};
        d.camera_orientation = {1.0, 0.0, 0.0, 0.0};
        d.depth_mm._buffer = depth_pixels.data();
        d.depth_mm._length = static_cast<uint32_t>(depth_pixels.size());
        d.depth_mm._maximum = d.depth_mm._length;
        d.depth_mm._release = false;
        if (const dds_return_t rc = depth_writers[i - 1].write(d); rc < 0)
          return fail("write sim/depth", rc);
      }
    }
    for (int i = 1; i <= n; ++i) {
      const swarm_msgs_SimState s = hover_state(static_cast<uint16_t>(i), k, depth_seq[i]);
      if (const dds_return_t rc = state_writers[i - 1].write(s); rc < 0)
        return fail("write sim/state", rc);
    }
    for (int i = 1; i <= n; ++i) marks[i - 1] = {static_cast<uint16_t>(i), trajectory_seq[i]};
    swarm_msgs_Clock c{};
    c.tick = k;
    c.sim_time = static_cast<double>(k) * kTickDt_s;
    c.dt = kTickDt_s;
    c.lockstep = true;
    c.live._buffer = marks;
    c.live._length = static_cast<uint32_t>(n);
    c.live._maximum = c.live._length;
    c.live._release = false;
    if (const dds_return_t rc = clock_writer.write(c); rc < 0) return fail("write sim/clock", rc);
    t.published_ns = now_ns();

    std::fill(answered.begin(), answered.end(), 0);
    int answers = 0;
    const double tick_deadline_s = std::min(now_s() + limits.answer_timeout_s, run_deadline_s);
    while (true) {
      const int rc =
          actuators_reader.take([&](const swarm_msgs_Actuators& a, const dds_sample_info_t&) {
            if (a.tick != k || a.uav_id < 1 || a.uav_id > n || answered[a.uav_id]) return;
            answered[a.uav_id] = 1;
            ++answers;
            trajectory_seq[a.uav_id] = a.trajectory_seq;
          });
      if (rc < 0) return fail("take sim/actuators", rc);
      if (answers == n) break;
      if (shutdown.requested()) {
        result.error = "interrupted at tick " + std::to_string(k);
        return result;
      }
      if (now_s() > tick_deadline_s) {
        std::string who;
        for (int i = 1; i <= n; ++i)
          if (!answered[i]) who += " " + std::to_string(i);
        result.error = "tick " + std::to_string(k) + ": no answer from agents" + who + " within " +
                       (now_s() > run_deadline_s ? "the wall-time limit" : "the answer timeout");
        return result;
      }
      const int woken = waitset.wait(until(tick_deadline_s));
      if (woken < 0) return fail("waitset wait", woken);
      if (woken == 0) {
        // Only on an idle slice: a dead agent shows as a missing answer.
        if (std::string f = agents.failure(); !f.empty()) {
          result.error = "tick " + std::to_string(k) + ": " + f;
          return result;
        }
      }
      // Agents' periodic heartbeats: taken so that their read condition
      // does not keep the waitset awake.
      if (const int hrc =
              heartbeat_reader.take([](const swarm_msgs_Heartbeat&, const dds_sample_info_t&) {});
          hrc < 0)
        return fail("take swarm/heartbeat", hrc);
    }
    t.done_ns = now_ns();
    if (k > limits.warmup_ticks) result.ticks.push_back(t);
  }
  result.wall_s = now_s() - wall_start_s;
  result.sim_cpu_s = self_cpu_s().value_or(0.0) - cpu_start_s;
  result.agents_cpu_s = agents_cpu() - agents_cpu_start_s;

  swarm_msgs_SimEvent end{};
  end.tick = limits.ticks;
  end.stamp = static_cast<double>(limits.ticks) * kTickDt_s;
  end.kind = swarm_msgs_EVENT_SIM_END;
  end.obstacle_index = -1;
  std::snprintf(end.detail, sizeof(end.detail), "%s", "benchmark done");
  if (const dds_return_t rc = events_writer.write(end); rc < 0) return fail("write sim/events", rc);
  // The agents leave on SIM_END; their readers unmatch as they go.
  const double leave_deadline_s = now_s() + kLeaveTimeout_s;
  while (events_writer.matched_readers() > 0 && now_s() < leave_deadline_s &&
         !shutdown.requested()) {
    if (const int wrc = waitset.wait(until(leave_deadline_s)); wrc < 0)
      return fail("waitset wait", wrc);
    // Whatever still arrives (late heartbeats) must not keep it awake.
    if (const int hrc =
            heartbeat_reader.take([](const swarm_msgs_Heartbeat&, const dds_sample_info_t&) {});
        hrc < 0)
      return fail("take swarm/heartbeat", hrc);
  }
  result.ok = true;
  return result;
}

std::vector<std::string> agent_args(const std::string& self_exe, const TrafficConfig& config,
                                    const RunLimits& limits, uint32_t domain_id, int id,
                                    const std::string& timing_file) {
  std::vector<std::string> a = {self_exe,
                                "--role",
                                "agent",
                                "--id",
                                std::to_string(id),
                                "--agents",
                                std::to_string(config.agents),
                                "--state-to",
                                to_string(config.state_to),
                                "--trajectory-period",
                                std::to_string(config.trajectory_period_ticks),
                                "--control-points",
                                std::to_string(config.control_points),
                                "--ticks",
                                std::to_string(limits.ticks),
                                "--max-wall",
                                std::to_string(limits.max_wall_s),
                                "--domain-id",
                                std::to_string(domain_id),
                                "--timing-file",
                                timing_file};
  if (config.peer_exchange) a.push_back("--peer-exchange");
  if (config.depth) a.push_back("--depth");
  return a;
}

int run_agent(const TrafficConfig& config, const RunLimits& limits, uint32_t domain_id,
              const AgentOptions& options, ShutdownSignal& shutdown) {
  const int n = config.agents;
  const uint16_t id = static_cast<uint16_t>(options.id);
  const dds::ForUav own{id};
  const bool own_only = config.state_to == StateTo::kOwn;
  const dds::SampleLimits sample_limits = dds::swarm_limits(n);
  const double run_deadline_s = now_s() + limits.max_wall_s;
  auto error = [id](const std::string& what) {
    std::cerr << "lockstep_bench agent " << id << ": " << what << "\n";
    return 1;
  };

  dds::Participant participant(domain_id);
  dds::Topic<swarm_msgs_Clock> clock_topic(participant);
  dds::Topic<swarm_msgs_SimState> state_topic(participant);
  dds::Topic<swarm_msgs_DepthImage> depth_topic(participant);
  dds::Topic<swarm_msgs_Trajectory> trajectory_topic(participant);
  dds::Topic<swarm_msgs_Odometry> odometry_topic(participant);
  dds::Topic<swarm_msgs_Actuators> actuators_topic(participant);
  dds::Topic<swarm_msgs_SimEvent> events_topic(participant);
  dds::Topic<swarm_msgs_Heartbeat> heartbeat_topic(participant);
  dds::Reader<swarm_msgs_Clock> clock_reader(participant, clock_topic, sample_limits);
  dds::Reader<swarm_msgs_SimEvent> events_reader(participant, events_topic, sample_limits);
  // own: the reader of this UAV's partition only; all: of every UAV's.
  auto state_reader =
      own_only ? dds::Reader<swarm_msgs_SimState>(participant, state_topic, own,
                                                  dds::QosProfile::kSimStateLockstep, sample_limits)
               : dds::Reader<swarm_msgs_SimState>(
                     participant, state_topic, dds::QosProfile::kSimStateLockstep, sample_limits);
  std::optional<dds::Reader<swarm_msgs_DepthImage>> depth_reader;
  if (config.depth) {
    if (own_only)
      depth_reader.emplace(participant, depth_topic, own, dds::QosProfile::kDepthLockstep,
                           sample_limits);
    else
      depth_reader.emplace(participant, depth_topic, dds::QosProfile::kDepthLockstep,
                           sample_limits);
  }
  std::optional<dds::Reader<swarm_msgs_Trajectory>> trajectory_reader;
  std::optional<dds::Writer<swarm_msgs_Trajectory>> trajectory_writer;
  if (config.peer_exchange) {
    trajectory_reader.emplace(participant, trajectory_topic, sample_limits);
    trajectory_writer.emplace(participant, trajectory_topic, own);
  }
  dds::Writer<swarm_msgs_Actuators> actuators_writer(participant, actuators_topic, own);
  dds::Writer<swarm_msgs_Odometry> odometry_writer(participant, odometry_topic, own);
  dds::Writer<swarm_msgs_Heartbeat> heartbeat_writer(participant, heartbeat_topic, own);
  dds::GuardCondition wake(participant);
  dds::WaitSet waitset(participant);
  waitset.attach(clock_reader);
  waitset.attach(events_reader);
  waitset.attach(state_reader);
  if (depth_reader) waitset.attach(*depth_reader);
  if (trajectory_reader) waitset.attach(*trajectory_reader);
  waitset.attach(wake);
  wake_on_signal(shutdown, wake);

  // Matched with the simulator and with every peer (a participant's own
  // trajectory writer and reader match too: n each) before announcing.
  const int32_t per_uav_writers = own_only ? 1 : n;
  auto missing = [&]() {
    std::string m;
    auto need = [&m](const char* what, int32_t have, int32_t want) {
      if (have < want) m += (m.empty() ? "" : ", ") + describe(what, have, want);
    };
    need("sim/clock writers", matched_writers(clock_reader), 1);
    need("sim/events writers", matched_writers(events_reader), 1);
    need("sim/state writers", matched_writers(state_reader), per_uav_writers);
    if (depth_reader) need("sim/depth writers", matched_writers(*depth_reader), per_uav_writers);
    if (trajectory_reader) {
      need("swarm/trajectory writers", matched_writers(*trajectory_reader), n);
      need("swarm/trajectory readers", trajectory_writer->matched_readers(), n);
    }
    need("sim/actuators readers", actuators_writer.matched_readers(), 1);
    need("swarm/heartbeat readers", heartbeat_writer.matched_readers(), 1);
    return m;
  };
  const double startup_deadline_s = now_s() + limits.startup_timeout_s;
  for (std::string m = missing(); !m.empty(); m = missing()) {
    if (shutdown.requested()) return error("interrupted during start-up");
    if (now_s() > startup_deadline_s) return error("start-up timeout: " + m);
    if (const int wrc = waitset.wait(kMaxWaitSlice); wrc < 0)
      return error("waitset wait: " + dds::retcode_text(wrc));
  }

  uint32_t heartbeat_seq = 0;
  double next_heartbeat_s = 0.0;
  auto heartbeat = [&]() {
    swarm_msgs_Heartbeat hb{};
    hb.uav_id = id;
    hb.seq = ++heartbeat_seq;
    hb.state = swarm_msgs_AGENT_READY;
    return heartbeat_writer.write(hb);
  };

  struct PendingTick {
    uint64_t tick = 0;
    std::vector<swarm_msgs_TrajectoryMark> live;
  };
  std::optional<PendingTick> pending;
  uint64_t answered_tick = 0;
  uint64_t state_tick = 0;
  uint32_t state_depth_seq = 0;
  uint32_t newest_depth_seq = 0;
  swarm_msgs_SimState state{};
  std::vector<uint32_t> peer_seq(n + 1, 0);  // by UAV id: newest trajectory seq held
  uint32_t trajectory_seq = 0;
  std::vector<swarm_msgs_Vec3> control_points(static_cast<std::size_t>(config.control_points));
  for (std::size_t j = 0; j < control_points.size(); ++j)
    control_points[j] = {2.0 * id + 0.1 * static_cast<double>(j), 0.0, 2.0};
  double rotor_speeds[kRotors];
  std::fill(std::begin(rotor_speeds), std::end(rotor_speeds), kHoverRotorSpeed_rps);
  std::vector<AgentTickTiming> timings;
  timings.reserve(limits.ticks);
  bool sim_ended = false;
  // The simulator answers every tick within its answer timeout or fails
  // the run: a silent clock for the start-up timeout means it is gone.
  double last_clock_s = now_s();

  while (!sim_ended && !shutdown.requested()) {
    const double now = now_s();
    if (now > run_deadline_s) return error("wall-time limit reached");
    if (now - last_clock_s > limits.startup_timeout_s) return error("no sim/clock for too long");
    if (now >= next_heartbeat_s) {
      if (const dds_return_t rc = heartbeat(); rc < 0)
        return error("write swarm/heartbeat: " + dds::retcode_text(rc));
      next_heartbeat_s = now + kHeartbeatPeriod_s;
    }
    if (const int wrc = waitset.wait(until(next_heartbeat_s)); wrc < 0)
      return error("waitset wait: " + dds::retcode_text(wrc));

    // take_inputs, as the agent node: every reader, every wake-up.
    int rc = state_reader.take([&](const swarm_msgs_SimState& s, const dds_sample_info_t&) {
      if (s.uav_id != id || s.tick < state_tick) return;  // all: the other UAVs' are dropped
      state = s;
      state_tick = s.tick;
      state_depth_seq = s.depth_seq;
    });
    if (rc < 0) return error("take sim/state: " + dds::retcode_text(rc));
    if (depth_reader) {
      rc = depth_reader->take([&](const swarm_msgs_DepthImage& d, const dds_sample_info_t&) {
        if (d.uav_id == id) newest_depth_seq = std::max(newest_depth_seq, d.seq);
      });
      if (rc < 0) return error("take sim/depth: " + dds::retcode_text(rc));
    }
    if (trajectory_reader) {
      rc = trajectory_reader->take([&](const swarm_msgs_Trajectory& t, const dds_sample_info_t&) {
        if (t.uav_id != id && t.uav_id <= n)
          peer_seq[t.uav_id] = std::max(peer_seq[t.uav_id], t.seq);
      });
      if (rc < 0) return error("take swarm/trajectory: " + dds::retcode_text(rc));
    }
    rc = events_reader.take([&](const swarm_msgs_SimEvent& e, const dds_sample_info_t&) {
      if (e.kind == swarm_msgs_EVENT_SIM_END) sim_ended = true;
    });
    if (rc < 0) return error("take sim/events: " + dds::retcode_text(rc));
    rc = clock_reader.take([&](const swarm_msgs_Clock& c, const dds_sample_info_t&) {
      last_clock_s = now_s();
      if (c.tick <= answered_tick || (pending && c.tick <= pending->tick)) return;
      pending = PendingTick{c.tick, {c.live._buffer, c.live._buffer + c.live._length}};
    });
    if (rc < 0) return error("take sim/clock: " + dds::retcode_text(rc));
    if (!pending) continue;

    // tick_ready, as the agent core: own state of this tick, the depth frame
    // it announces, every live peer's trajectory as of the previous tick.
    const uint64_t k = pending->tick;
    if (state_tick < k || newest_depth_seq < state_depth_seq) continue;
    bool peers_ready = true;
    for (const swarm_msgs_TrajectoryMark& m : pending->live) {
      if (m.uav_id == id || m.seq == 0 || m.uav_id > n) continue;
      if (peer_seq[m.uav_id] < m.seq) peers_ready = false;
    }
    if (!peers_ready) continue;
    AgentTickTiming timing;
    timing.tick = k;
    timing.ready_ns = now_ns();

    // run_tick without the computation: trajectory (when it "replanned"),
    // odometry, then the answer.
    const double sim_time = static_cast<double>(k) * kTickDt_s;
    if (trajectory_writer && (k - 1) % static_cast<uint64_t>(config.trajectory_period_ticks) == 0) {
      swarm_msgs_Trajectory t{};
      t.uav_id = id;
      t.seq = ++trajectory_seq;
      t.start_time = sim_time;
      t.knot_interval = kKnotInterval_s;
      t.degree = kSplineDegree;
      t.control_points._buffer = control_points.data();
      t.control_points._length = static_cast<uint32_t>(control_points.size());
      t.control_points._maximum = t.control_points._length;
      t.control_points._release = false;
      if (const dds_return_t wrc = trajectory_writer->write(t); wrc < 0)
        return error("write swarm/trajectory: " + dds::retcode_text(wrc));
    }
    swarm_msgs_Odometry o{};
    o.uav_id = id;
    o.stamp = state.stamp;
    o.position = state.position;
    o.velocity = state.velocity;
    o.orientation = state.orientation;
    o.angular_velocity = state.angular_velocity;
    if (const dds_return_t wrc = odometry_writer.write(o); wrc < 0)
      return error("write swarm/odometry: " + dds::retcode_text(wrc));
    swarm_msgs_Actuators a{};
    a.uav_id = id;
    a.tick = k;
    a.trajectory_seq = trajectory_seq;
    a.rotor_speeds._buffer = rotor_speeds;
    a.rotor_speeds._length = kRotors;
    a.rotor_speeds._maximum = kRotors;
    a.rotor_speeds._release = false;
    if (const dds_return_t wrc = actuators_writer.write(a); wrc < 0)
      return error("write sim/actuators: " + dds::retcode_text(wrc));
    timing.answered_ns = now_ns();
    timings.push_back(timing);
    answered_tick = k;
    pending.reset();
  }

  std::ofstream out(options.timing_file);
  for (const AgentTickTiming& t : timings)
    out << t.tick << ' ' << t.ready_ns << ' ' << t.answered_ns << '\n';
  if (!out) return error("cannot write the timing file " + options.timing_file);
  return shutdown.requested() ? 1 : 0;
}

std::vector<AgentTickTiming> read_agent_timings(const std::string& file) {
  std::vector<AgentTickTiming> out;
  std::ifstream in(file);
  AgentTickTiming t;
  while (in >> t.tick >> t.ready_ns >> t.answered_ns) out.push_back(t);
  return out;
}

}  // namespace swarm::bench
