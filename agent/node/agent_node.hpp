// The agent's DDS node: one per UAV. It answers simworld's clock ticks with
// rotor commands, publishes odometry, trajectory and heartbeats, and feeds
// the mission and commands to the state machine. Everything it computes comes
// from the agent's core libraries; this file only moves samples.
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <future>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "swarm/agent/flight_manager.hpp"
#include "swarm/agent/flight_params.hpp"
#include "swarm/agent/mission_state.hpp"
#include "swarm/agent/navigation_ekf.hpp"
#include "swarm/bspline/trajectory_message.hpp"
#include "swarm/common/clock.hpp"
#include "swarm/common/mission.hpp"
#include "swarm/common/scenario.hpp"
#include "swarm/common/shutdown.hpp"
#include "swarm/common/stage_clock.hpp"
#include "swarm/dds/entities.hpp"
#include "swarm/dds/status_listener.hpp"
#include "swarm/exploredmap/background_inserter.hpp"
#include "swarm/exploredmap/explored_map.hpp"
#include "swarm/membership/swarm_membership.hpp"
#include "swarm/perception/local_map.hpp"
#include "swarm/planner/esdf_distance_field.hpp"
#include "swarm/planner/planner_params.hpp"
#include "swarm/vehicle/vehicle_params.hpp"

namespace swarm::agent {

struct AgentNodeParams {
  // s (wall): heartbeat period; well inside the 1 s liveliness lease.
  double heartbeat_period_s = 0.2;
  // s (wall): no clock or own state for this long while flying -> FAILSAFE.
  // simworld republishes the current tick at least every 0.25 s while a
  // lockstep tick waits for a slow or failed agent
  // (simworld.lockstep.keepalive_period_s), so this measures simworld's
  // silence, not a lockstep wait; hence the lower bound of 0.5 s.
  double input_timeout_s = 2.0;
  // s (wall): how long to wait for the peers' trajectories that a lockstep
  // tick announces before planning without them (and logging it).
  double peer_sync_timeout_s = 0.5;
  // s (simulated): swarm/odometry period. Only observers read it (the
  // ground station judges POI arrivals on the central UAV's, the monitor
  // shows it); the peers use each other's trajectories. 0.05 s = 20 Hz
  // places an arrival within 0.1 m at the paper's 2 m/s cruise, at a fifth
  // of the control rate's messages. 0 publishes every tick.
  double odometry_period_s = 0.05;
  // s: flight-time estimate at start (the fleet database refines it later).
  double endurance_s = 1200.0;
  // m: depth pixels this close to a peer's planned position are dropped
  // (peers are avoided through their trajectories, not mapped): body radius
  // 0.3 m plus tracking error and stereo noise.
  double peer_mask_radius_m = 0.6;
  // Where the state estimate comes from: "direct" uses sim/state as it is
  // (ground truth when simworld's noise is off), "ekf" fuses its GPS-like
  // position/velocity/attitude and IMU-like readings (issue 4).
  enum class Estimation { kDirect, kEkf } estimation = Estimation::kDirect;
  AgentFlightParams flight;  // controller, time allocation, formation frame, EKF
  FlightManagerParams flight_manager;
  perception::LocalMapParams local_map;         // ESDF window for the planner (issue 5)
  planner::PlannerParams planner;               // local replanning (issue 6)
  exploredmap::ExploredMapParams explored_map;  // coarse map of the whole mission
  MembershipParams membership;                  // failure detection, central election (issue 9)

  void load(const ConfigNode& node);
};

// Files the agent writes for evaluation (docs/logs.md); empty: not written.
struct AgentOutputFiles {
  std::string reference_log;  // CSV, the per-tick references
  std::string planner_log;    // CSV, one row per replan
  std::string explored_map;   // OctoMap .bt, written at the end of the run
};

class AgentNode {
 public:
  AgentNode(uint16_t uav_id, const Scenario& scenario, AgentNodeParams params, bool lockstep,
            uint32_t domain_id, ShutdownSignal& shutdown, AgentOutputFiles files);
  // Runs until shutdown or the simulation ends; returns the process exit code.
  int run();
  // What this process's DDS readers and writers moved (per topic).
  const dds::TrafficLedger& traffic() const { return participant_.traffic(); }
  // Wall time of the main loop per stage (the stage names of AgentStage).
  std::vector<StageUsage> stage_times() const { return stages_.totals(); }

 private:
  struct OwnState {
    uint64_t tick = 0;
    double stamp = 0.0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    Eigen::Vector4d orientation_wxyz{1, 0, 0, 0};
    Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
    uint8_t flags = 0;
    uint32_t depth_seq = 0;
    Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();
  };

  // One sim/clock sample, copied out of the DDS loan.
  struct Tick {
    uint64_t tick = 0;
    double sim_time = 0.0;
    double dt = 0.0;
    bool lockstep = true;
    std::vector<std::pair<uint16_t, uint32_t>> live;  // uav id, trajectory seq
  };

  void take_inputs();
  bool tick_ready(const Tick& tick);
  void run_tick(const Tick& tick);
  void apply_due_commands(double now);
  void handle_mission_preparation();
  ControllerState estimate(double dt);
  void publish_heartbeat();
  // Failure detection (issue 9): the heartbeat readers' samples and DDS
  // status into membership_, then this tick's view.
  void take_heartbeats();
  void update_membership(const Tick& tick);
  void install_membership(const MissionPlan& plan);
  void update_landing_obstacles();
  // Rejoin (docs/resilience.md): dropped by simworld, this agent stands by
  // on the ground without its stale state; readmitted, it takes off late;
  // rejoined members (itself included) catch up until back near their slots.
  void on_self_dropped(const Tick& tick);
  void on_self_readmitted(const Tick& tick);
  void on_peer_rejoined(const Tick& tick, uint16_t id);
  void update_catch_up(const Tick& tick);
  void drop_stale_state();
  // The first own state: one of tick > 0 means the clock already runs,
  // so this process joins late (restarted) and stays out until readmitted.
  void note_first_state(uint64_t tick);
  // Before the input-timeout check: a gap since the previous check longer
  // than the timeout means this process itself did not run (SIGSTOP).
  void excuse_own_stop(double wall);
  void publish_odometry(const ControllerState& estimate);
  void transition_log(const char* cause);
  double wall_now() const;

  uint16_t id_;
  AgentNodeParams params_;
  bool lockstep_;
  ShutdownSignal& shutdown_;
  vehicle::VehicleParams vehicle_;
  MissionStateMachine fsm_;
  std::optional<MissionPlan> mission_;
  std::optional<MissionPlan> offered_mission_;  // received, not yet taken
  // Mission preparation (Ipopt) runs off the control thread.
  std::future<std::variant<PreparedMission, std::string>> preparing_;
  uint32_t preparing_id_ = 0;
  uint32_t rejected_mission_id_ = 0;
  FlightManager flight_;
  NavigationEkf ekf_;
  Eigen::Vector3d last_specific_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_gyro_ = Eigen::Vector3d::Zero();
  SimClock clock_;
  SwarmMembership membership_;

  // Declared before the participant: Cyclone may call it until the reader
  // it is attached to is deleted with the participant.
  dds::StatusListener heartbeat_status_;
  dds::Participant participant_;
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
  dds::GuardCondition wake_;
  dds::WaitSet waitset_;

  std::chrono::steady_clock::time_point wall_origin_;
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
  StageClock stages_{{"other", "wait", "inputs", "perception", "planning", "flight", "output"}};
  std::optional<Tick> pending_tick_;  // newest tick not yet answered
  uint64_t answered_tick_ = 0;
  double next_odometry_s_ = -1.0;  // simulated time of the next swarm/odometry sample
  OwnState own_;
  bool have_state_ = false;
  bool late_joiner_ = false;  // first state showed the clock running (lockstep)
  uint32_t newest_depth_seq_ = 0;
  std::map<uint16_t, uint32_t> peer_trajectory_seq_;
  // The last few trajectories of every peer, by seq: in lockstep tick k uses
  // exactly the one the clock announces, even if a faster peer has already
  // sent its next plan.
  std::map<uint16_t, std::map<uint32_t, bspline::UniformBSpline>> peer_history_;
  // Peers' heartbeat writers and instances (DDS handles -> UAV id).
  std::map<dds_instance_handle_t, uint16_t> heartbeat_writer_uav_;
  std::map<dds_instance_handle_t, uint16_t> heartbeat_instance_uav_;
  // The trajectory seq each peer had when the previous tick was announced:
  // the plan a lost peer is frozen on (the same one on every agent).
  std::map<uint16_t, uint32_t> last_announced_seq_;
  // Lost peers' bodies: position and velocity of their last announced plan
  // at the tick of the loss; avoided from then on where
  // predict_lost_body() puts them (they brake and land under the failsafe
  // and send nothing).
  struct LostBody {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    double lost_at = 0.0;  // s, simulation time
  };
  std::map<uint16_t, LostBody> lost_bodies_;
  // Rejoined peers whose body is still avoided: the trajectory seq the clock
  // listed at the rejoin. The body gives way to the peer's own plans once
  // the clock announces a newer one (the same tick on every agent).
  std::map<uint16_t, uint32_t> rejoin_seq_;
  // The newest plan this agent broadcast (what the next clock announces).
  std::optional<bspline::UniformBSpline> own_plan_;
  // The EXECUTE this agent flew: queued again when simworld drops it, so
  // that it takes off again once readmitted.
  struct PendingCommand {
    uint32_t mission_id;
    MissionCommand command;
    double effective_time;
    uint32_t seq;
  };
  std::optional<PendingCommand> executed_;
  std::vector<planner::PeerTrajectory> peers_for_tick(const Tick& tick) const;
  void publish_trajectory(const bspline::UniformBSpline& spline);
  uint32_t trajectory_seq_ = 0;
  uint32_t heartbeat_seq_ = 0;
  double last_heartbeat_wall_ = -1e9;
  double last_input_wall_ = 0.0;
  double last_timeout_check_wall_ = 0.0;  // run(): the previous input-timeout check
  double peer_wait_began_wall_ = -1.0;
  std::vector<PendingCommand> pending_commands_;
  uint32_t last_command_seq_ = 0;
  bool sim_ended_ = false;
  double airborne_time_s_ = 0.0;  // s of simulated flight so far
  std::vector<double> rotor_speeds_;
  std::ofstream reference_log_;
  std::ofstream planner_log_;
  perception::LocalMap local_map_;
  planner::EsdfDistanceField esdf_field_;
  exploredmap::ExploredMap explored_;
  exploredmap::BackgroundInserter explored_inserter_;  // after explored_: stops before it goes
  std::string explored_map_file_;
  uint64_t depth_frames_ = 0;
  uint64_t depth_rejected_ = 0;
  uint64_t plan_fallbacks_ = 0;
  // The newest own depth frame, integrated at the next tick (with the peers
  // that tick announces masked out, so the map is the same in every run).
  std::optional<perception::DepthImage> pending_depth_;
  void integrate_depth(const Tick& tick, const std::vector<planner::PeerTrajectory>& peers);
};

}  // namespace swarm::agent
