// The ground station's DDS node: publishes the mission (transient-local),
// waits until every agent has it, sends EXECUTE, follows the swarm through
// heartbeats and simworld's events, and writes the mission report.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mission_config.hpp"
#include "swarm/common/scenario.hpp"
#include "swarm/common/shutdown.hpp"
#include "swarm/dds/entities.hpp"
#include "swarm/metrics/poi_arrivals.hpp"

namespace swarm::groundstation {

enum class MissionOutcome { kCompleted, kIncomplete, kInterrupted, kNotStarted };
const char* to_string(MissionOutcome o);

struct AgentStatus {
  swarm_msgs_AgentState state = swarm_msgs_AGENT_BOOT;
  uint32_t mission_id = 0;
  bool is_central = false;
  double last_heartbeat_wall = -1.0;
  bool failed = false;  // declared failed by simworld or heartbeat lost
};

class DispatchNode {
 public:
  DispatchNode(const Scenario& scenario, MissionConfig mission, DispatchParams params,
               uint32_t domain_id, ShutdownSignal& shutdown);
  // Runs the mission to its end; returns the outcome (also in the report).
  MissionOutcome run(const std::string& report_path);
  // What this process's DDS readers and writers moved (per topic).
  const dds::TrafficLedger& traffic() const { return participant_.traffic(); }

 private:
  void build_mission_sample();
  void take_inputs();
  bool all_have_mission() const;
  bool all_done() const;
  // The central UAV as the heartbeats report it (issue 9: re-elected when
  // the central is lost).
  uint16_t current_central() const;
  double slot_offset_norm(uint16_t id) const;  // m, 0 when not slotted
  // A restarted ground station finds its mission already flying (heartbeats
  // with its mission id in a flight state): it follows it instead of
  // sending EXECUTE again (docs/resilience.md).
  bool mission_in_progress() const;
  bool following() const { return execute_sim_time_ >= 0 || recovered_; }
  void send_command(swarm_msgs_CommandKind kind);
  void print_progress();
  void write_report(const std::string& path, MissionOutcome outcome) const;
  double wall_now() const;

  Scenario scenario_;
  MissionConfig mission_;
  DispatchParams params_;
  ShutdownSignal& shutdown_;
  std::vector<uint16_t> ids_;
  std::map<uint16_t, AgentStatus> agents_;

  dds::Participant participant_;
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
  dds::GuardCondition wake_;
  dds::WaitSet waitset_;

  std::vector<swarm_msgs_Waypoint> waypoints_;
  // Progress along the route, from the central UAV's odometry.
  struct PoiProgress {
    RouteWaypoint waypoint;
    double arrival_s = -1.0;  // mission time of the first arrival, -1: not yet
    // s (sim) of an arrival seen by a restarted ground station, which does
    // not know mission time zero (-1: none).
    double arrival_sim_s = -1.0;
    bool in_window() const {
      return arrival_s >= 0 && arrival_s >= waypoint.window_open_s - 1e-6 &&
             arrival_s <= waypoint.window_close_s + 1e-6;
    }
  };
  std::vector<PoiProgress> progress_;
  // Which POIs the central has reached (swarm/metrics/poi_arrivals.hpp), in
  // mission time; after a restart in simulated time, windows not judged.
  metrics::PoiArrivals arrivals_{{}};
  double route_end_planned_s_ = 0.0;
  double prize_collected() const;
  // The route's POIs for arrivals_; without judge_windows every time is
  // inside the window (a restarted ground station lacks mission time).
  std::vector<metrics::PoiTarget> poi_targets(bool judge_windows) const;
  std::vector<swarm_msgs_FormationSlot> slots_;
  swarm_msgs_Mission sample_{};
  std::chrono::steady_clock::time_point wall_origin_;
  double sim_time_ = 0.0;
  bool have_clock_ = false;
  bool sim_ended_ = false;
  uint32_t command_seq_ = 0;
  uint64_t collisions_ = 0;
  double execute_sim_time_ = -1.0;
  bool recovered_ = false;  // restarted during the mission: following it
  double recovered_wall_ = 0.0;
  std::vector<std::string> event_lines_;
};

}  // namespace swarm::groundstation
