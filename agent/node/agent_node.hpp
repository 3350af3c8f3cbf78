// The agent's DDS node: one per UAV. It takes simworld's clock, states and
// depth frames, the peers' trajectories and heartbeats and the ground
// station's mission and commands, converts them into AgentCore's inputs,
// runs the core's tick and writes what it returns (sim/actuators,
// swarm/trajectory, swarm/odometry, swarm/heartbeat, the log files). With
// agent.map_share.enabled it also reads and writes swarm/map_update.
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "swarm/common/scenario.hpp"
#include "swarm/common/shutdown.hpp"
#include "swarm/common/stage_clock.hpp"
#include "swarm/dds/entities.hpp"
#include "swarm/dds/log_sink.hpp"
#include "swarm/dds/status_listener.hpp"
#include "swarm/runtime/agent_core.hpp"
#include "swarm/runtime/agent_params.hpp"

namespace swarm::agent {

// Files the agent writes for evaluation (docs/logs.md); empty: not written.
struct AgentOutputFiles {
  std::string reference_log;  // CSV, the per-tick references
  std::string planner_log;    // CSV, one row per replan
  std::string explored_map;   // OctoMap .bt, written at the end of the run
  std::string map_log;        // CSV, first occupied time per voxel by source (sharing on)
};

class AgentNode {
 public:
  AgentNode(uint16_t uav_id, const Scenario& scenario, AgentParams params, bool lockstep,
            uint32_t domain_id, ShutdownSignal& shutdown, AgentOutputFiles files);
  // Runs until shutdown or the simulation ends; returns the process exit code.
  int run();
  // What this process's DDS readers and writers moved (per topic).
  const dds::TrafficLedger& traffic() const { return participant_.traffic(); }
  // The samples this node's readers rejected (logged once per kind).
  const dds::RejectLog& rejects() const { return participant_.rejects(); }
  // Wall time of the main loop per stage (the stage names of AgentStage).
  std::vector<StageUsage> stage_times() const { return stages_.totals(); }

 private:
  // Where the main loop's wall time goes (usage report): waiting on the
  // waitset, taking inputs, depth into the local map, the local planner,
  // the rest of the flight step (estimation, peer prediction, control,
  // state machine), writing outputs and logs, everything else.
  enum AgentStage : std::size_t {
    kStageOther,
    kStageWait,
    kStageInputs,
    kStagePerception,
    kStagePlanning,
    kStageFlight,
    kStageOutput
  };
  // The core's tick stages onto stages_.
  class TickStages final : public TickStageListener {
   public:
    explicit TickStages(StageClock& clock) : clock_(clock) {}
    void enter(TickStage stage) override { clock_.enter(index(stage)); }
    void attribute(TickStage stage, double seconds) override {
      clock_.attribute(index(stage), seconds);
    }

   private:
    static std::size_t index(TickStage stage);
    StageClock& clock_;
  };

  void take_inputs();
  // The heartbeat readers' samples and DDS status into the core.
  void take_heartbeats();
  void run_tick();
  void write_logs(const TickOutputs& out);
  void publish_trajectory(const PlanBroadcast& plan);
  void publish_odometry(const Odometry& odometry);
  void publish_heartbeat(const Heartbeat& heartbeat);
  void publish_map_update(const mapshare::MapUpdate& update);
  double wall_now() const;

  uint16_t id_;
  bool lockstep_;
  ShutdownSignal& shutdown_;
  vehicle::VehicleParams vehicle_;
  AgentCore core_;

  // Declared before the participant: Cyclone may call it until the reader
  // it is attached to is deleted with the participant.
  dds::StatusListener heartbeat_status_;
  dds::Participant participant_;
  // Cyclone's own warnings into the log; undeserializable samples counted.
  dds::CycloneLogSink cyclone_log_;
  dds::Topic<swarm_msgs_Clock> clock_topic_;
  dds::Topic<swarm_msgs_SimState> state_topic_;
  dds::Topic<swarm_msgs_DepthImage> depth_topic_;
  dds::Topic<swarm_msgs_Actuators> actuators_topic_;
  dds::Topic<swarm_msgs_SimEvent> events_topic_;
  dds::Topic<swarm_msgs_Odometry> odometry_topic_;
  dds::Topic<swarm_msgs_Trajectory> trajectory_topic_;
  dds::Topic<swarm_msgs_Heartbeat> heartbeat_topic_;
  dds::Topic<swarm_msgs_Mission> mission_topic_;
  dds::Topic<swarm_msgs_Command> command_topic_;
  dds::Reader<swarm_msgs_Clock> clock_reader_;
  dds::Reader<swarm_msgs_SimState> state_reader_;
  dds::Reader<swarm_msgs_DepthImage> depth_reader_;
  dds::Reader<swarm_msgs_SimEvent> events_reader_;
  dds::Reader<swarm_msgs_Trajectory> trajectory_reader_;
  dds::Reader<swarm_msgs_Mission> mission_reader_;
  dds::Reader<swarm_msgs_Command> command_reader_;
  dds::Reader<swarm_msgs_Heartbeat> heartbeat_reader_;
  dds::Writer<swarm_msgs_Actuators> actuators_writer_;
  dds::Writer<swarm_msgs_Odometry> odometry_writer_;
  dds::Writer<swarm_msgs_Trajectory> trajectory_writer_;
  dds::Writer<swarm_msgs_Heartbeat> heartbeat_writer_;
  // Only with sharing on: sharing off creates no entity, so the DDS graph is
  // what it was without collective perception.
  std::optional<dds::Topic<swarm_msgs_MapUpdate>> map_topic_;
  std::optional<dds::Reader<swarm_msgs_MapUpdate>> map_reader_;
  std::optional<dds::Writer<swarm_msgs_MapUpdate>> map_writer_;
  dds::GuardCondition wake_;
  dds::WaitSet waitset_;

  std::chrono::steady_clock::time_point wall_origin_;
  StageClock stages_{{"other", "wait", "inputs", "perception", "planning", "flight", "output"}};
  TickStages tick_stages_{stages_};
  // Peers' heartbeat writers and instances (DDS handles -> UAV id).
  std::map<dds_instance_handle_t, uint16_t> heartbeat_writer_uav_;
  std::map<dds_instance_handle_t, uint16_t> heartbeat_instance_uav_;
  std::ofstream reference_log_;
  std::ofstream planner_log_;
  std::string explored_map_file_;
  std::string map_log_file_;
};

}  // namespace swarm::agent
