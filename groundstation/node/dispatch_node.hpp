// The ground station's DDS node: publishes the mission (transient-local),
// waits until every agent has it, sends EXECUTE, follows the swarm through
// heartbeats and simworld's events, and writes the mission report.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mission_config.hpp"
#include "swarm/common/mission.hpp"
#include "swarm/common/scenario.hpp"
#include "swarm/common/shutdown.hpp"
#include "swarm/common/swarm_link.hpp"
#include "swarm/dds/convert/mission.hpp"
#include "swarm/dds/entities.hpp"
#include "swarm/dds/log_sink.hpp"
#include "swarm/groundstation/command_sequence.hpp"
#include "swarm/groundstation/mission_tracker.hpp"

namespace swarm::groundstation {

// kRejected: a member reported that it cannot fly the mission (REJECTED
// with its reason) before take-off; EXECUTE was not sent.
enum class MissionOutcome { kCompleted, kIncomplete, kInterrupted, kNotStarted, kRejected };
const char* to_string(MissionOutcome o);

struct AgentStatus {
  MissionState state = MissionState::kBoot;
  uint32_t mission_id = 0;
  bool is_central = false;
  double takeoff_stamp = -1.0;  // s, agent clock of the first airborne heartbeat (-1: none)
  double last_stamp = -1.0;     // s, agent clock of the newest heartbeat after it
  Heartbeat last;               // the newest heartbeat
};

// The UAVs that fly: the fleet selection's members, or every agent of the
// scenario without a fleet; ascending ids.
std::vector<uint16_t> mission_members(const MissionConfig& mission, const Scenario& scenario);

class DispatchNode {
 public:
  // Plans the route (make_route) and wakes on the shutdown signal.
  DispatchNode(const Scenario& scenario, MissionConfig mission, DispatchParams params,
               uint32_t domain_id, ShutdownSignal& shutdown);
  // Flies a route planned before (the operator console's). With
  // `wake_on_signal` false the node leaves the signal's wake-up callback to
  // its owner (who set it for its own loop) and notices a shutdown within
  // one wait slice; request_stop() ends run() from another thread.
  DispatchNode(const Scenario& scenario, MissionConfig mission, DispatchParams params,
               uint32_t domain_id, ShutdownSignal& shutdown, TimedRoute route, bool wake_on_signal);
  // Thread-safe: run() returns (outcome interrupted) at its next wake-up.
  void request_stop();
  // Runs the mission to its end; returns the outcome (also in the report).
  MissionOutcome run(const std::string& report_path);
  // The node's DDS participant, for readers that run beside its loop (the
  // live explored map).
  const dds::Participant& participant() const { return participant_; }
  // What this process's DDS readers and writers moved (per topic).
  const dds::TrafficLedger& traffic() const { return participant_.traffic(); }
  // The samples this node's readers rejected (logged once per kind).
  const dds::RejectLog& rejects() const { return participant_.rejects(); }

 private:
  void take_inputs();
  void note_airborne(AgentStatus& a, const Heartbeat& hb) const;
  // Appends each member's flown time and outcome to the fleet database (when
  // the fleet source is one).
  void record_sorties(MissionOutcome outcome) const;
  void log_membership(const std::vector<MembershipChange>& changes) const;
  // The agent reported this mission and waits for EXECUTE.
  bool holds_mission(const AgentStatus& a) const;
  bool all_have_mission() const;
  // Some live member reported the mission and waits for EXECUTE.
  bool any_has_mission() const;
  bool all_done() const;
  // A restarted ground station finds its mission already flying (heartbeats
  // with its mission id in a flight state): it follows it instead of
  // sending EXECUTE again (docs/resilience.md).
  bool mission_in_progress() const;
  bool following() const { return tracker_.following(); }
  bool stopping() const { return shutdown_.requested() || stop_requested_.load(); }
  void send_command(MissionCommand command);
  // Restarted during the mission: republishes the members' EXECUTE (or
  // says that none reported one) and follows the mission.
  void resume_flying_mission();
  void print_progress();
  double prize_collected() const;
  void write_report(const std::string& path, MissionOutcome outcome) const;
  double wall_now() const;

  Scenario scenario_;
  MissionConfig mission_;
  DispatchParams params_;
  ShutdownSignal& shutdown_;
  std::atomic<bool> stop_requested_{false};
  std::vector<uint16_t> ids_;
  std::map<uint16_t, AgentStatus> agents_;   // the members
  std::map<uint16_t, AgentStatus> standby_;  // running, not selected

  dds::Participant participant_;
  // Cyclone's own warnings into the log; undeserializable samples counted.
  dds::CycloneLogSink cyclone_log_;
  dds::Topic<swarm_msgs_Mission> mission_topic_;
  dds::Topic<swarm_msgs_Command> command_topic_;
  dds::Topic<swarm_msgs_Heartbeat> heartbeat_topic_;
  dds::Topic<swarm_msgs_Clock> clock_topic_;
  dds::Topic<swarm_msgs_SimEvent> events_topic_;
  dds::Topic<swarm_msgs_Odometry> odometry_topic_;
  dds::Writer<swarm_msgs_Mission> mission_writer_;
  dds::Writer<swarm_msgs_Command> command_writer_;
  dds::Reader<swarm_msgs_Heartbeat> heartbeat_reader_;
  dds::Reader<swarm_msgs_Clock> clock_reader_;
  dds::Reader<swarm_msgs_SimEvent> events_reader_;
  dds::Reader<swarm_msgs_Odometry> odometry_reader_;
  // gs/command as every writer sends it (the console, `groundstation
  // command`): this node's EXECUTE continues above their seqs, and an ABORT
  // before it ends the mission unflown.
  dds::Reader<swarm_msgs_Command> command_reader_;
  dds::GuardCondition wake_;
  dds::WaitSet waitset_;

  // The route (names and prizes for the report, planned arrivals), the
  // mission built from it, its gs/mission sample (borrowing
  // sample_storage_, swarm/dds/convert/mission.hpp) and the tracker that
  // follows it; route_[i] is tracker_.pois()[i].
  TimedRoute route_;
  MissionPlan plan_;
  dds::MissionStorage sample_storage_;
  swarm_msgs_Mission sample_{};
  MissionTracker tracker_;
  std::chrono::steady_clock::time_point wall_origin_;
  double sim_time_ = 0.0;
  bool have_clock_ = false;
  bool sim_ended_ = false;
  CommandSequence command_seq_;
  // The seq of an ABORT of this mission seen before EXECUTE (0: none).
  uint32_t abort_before_execute_seq_ = 0;
  // DDS time at which run() published the mission.
  dds_time_t published_at_ = DDS_NEVER;
  uint64_t collisions_ = 0;
  double execute_sim_time_ = -1.0;
  std::vector<std::string> event_lines_;
  std::vector<std::string> rejections_;  // "agent N: reason", in arrival order
};

}  // namespace swarm::groundstation
