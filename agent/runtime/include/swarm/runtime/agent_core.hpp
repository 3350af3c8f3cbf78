// The agent's tick without DDS: one per UAV. The node converts each sample
// into the accept_*() inputs, asks tick_ready() whether the pending clock
// tick can run, runs it with step() and writes the TickOutputs. Wall time
// (s since the node started) is always passed in, never read here, so that
// every rule can be replayed.
//
// A tick (step):
//   membership view of the tick (lost peers become bodies, rejoins, central)
//   -> commands due at the tick's time -> state estimate -> the peers' plans
//   the tick announces -> the pending depth frame into the local map (peers
//   masked) -> flight manager (controller, local planner) -> state machine
//   -> outputs: rotor speeds, new plan, odometry on its grid, heartbeats,
//   log rows.
#pragma once

#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "swarm/bspline/uniform_bspline.hpp"
#include "swarm/common/clock.hpp"
#include "swarm/common/mission.hpp"
#include "swarm/common/sim_event.hpp"
#include "swarm/common/swarm_link.hpp"
#include "swarm/exploredmap/background_inserter.hpp"
#include "swarm/exploredmap/explored_map.hpp"
#include "swarm/flight/flight_manager.hpp"
#include "swarm/mapshare/map_update.hpp"
#include "swarm/membership/swarm_membership.hpp"
#include "swarm/mission/mission_state.hpp"
#include "swarm/perception/depth_image.hpp"
#include "swarm/perception/local_map.hpp"
#include "swarm/perception/map_provenance.hpp"
#include "swarm/planner/esdf_distance_field.hpp"
#include "swarm/runtime/agent_params.hpp"
#include "swarm/runtime/state_estimator.hpp"
#include "swarm/runtime/tick_rules.hpp"
#include "swarm/vehicle/vehicle_params.hpp"

namespace swarm::agent {

// The link types (ClockTick, OwnState, CommandSample, Heartbeat, Odometry)
// are swarm/common/swarm_link.hpp's.

// A new local plan for swarm/trajectory.
struct PlanBroadcast {
  uint32_t seq = 0;
  bspline::UniformBSpline spline;
};

// One row of the reference log (docs/logs.md).
struct ReferenceRow {
  double time = 0.0;  // s
  MissionState state = MissionState::kBoot;
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();  // the estimate while the motors are off
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> global;  // the initial global reference, while the route runs
};

// One row of the planner log (docs/logs.md).
struct ReplanRow {
  double time = 0.0;  // s
  ReplanRecord record;
  // The plan this replan broadcast, ahead of `time` (tick_rules.hpp
  // plan_coverage); nullopt when it broadcast none.
  std::optional<PlanCoverage> coverage;
};

struct TickOutputs {
  uint64_t tick = 0;
  // Whether to write sim/actuators: not while simworld does not list this
  // agent in lockstep.
  bool answer = false;
  uint32_t trajectory_seq = 0;            // the newest plan broadcast, with this answer
  std::vector<double> rotor_speeds;       // rad/s, vehicle rotor order
  std::optional<PlanBroadcast> new_plan;  // broadcast before the answer
  std::optional<Odometry> odometry;       // due on the odometry grid
  // swarm/map_update, due on its period grid with sharing on (written
  // before the answer, so that every peer can fuse it at a fixed tick).
  std::optional<mapshare::MapUpdate> map_update;
  std::vector<Heartbeat> heartbeats;  // in the order they were decided
  ReferenceRow reference;
  std::optional<ReplanRow> replan;
};

// Where a tick's wall time goes, for the node's usage report: step() marks
// the beginning of each stage; the listener measures.
enum class TickStage { kPerception, kPlanning, kFlight, kOutput };
class TickStageListener {
 public:
  virtual ~TickStageListener() = default;
  virtual void enter(TickStage stage) = 0;
  // Moves `seconds` measured inside the running stage to `stage`.
  virtual void attribute(TickStage stage, double seconds) = 0;
};

struct CoreCounters {
  uint64_t depth_frames = 0;    // integrated into the local map
  uint64_t depth_rejected = 0;  // refused by the local map
  uint64_t plan_fallbacks = 0;  // replans that did not end optimized
  // Collective perception (swarm/map_update).
  uint64_t map_updates_sent = 0;
  uint64_t map_bytes_sent = 0;       // run-stream bytes of the updates sent
  uint64_t map_updates_fused = 0;    // peers' updates fused into the local map
  uint64_t map_updates_dropped = 0;  // repeated, stale or malformed
  uint64_t map_voxels_fused = 0;     // peers' voxels that changed the local map
  uint64_t map_voxels_held = 0;      // peers' voxels outside the window, held for it
  // Commands dropped on arrival: for another mission than the one this
  // agent holds or prepares, for a mission beyond kMaxCommandMissions, or
  // beyond kMaxPendingCommands waiting.
  uint64_t commands_dropped = 0;
};

class AgentCore {
 public:
  // lockstep: the clock mode the node runs in (simworld's).
  AgentCore(uint16_t uav_id, const vehicle::VehicleParams& vehicle, AgentParams params,
            bool lockstep);
  AgentCore(const AgentCore&) = delete;
  AgentCore& operator=(const AgentCore&) = delete;

  // --- inputs (wall: s since the node started) ---------------------------
  // The own state; older ticks than the newest are dropped.
  void accept_state(const OwnState& state, double wall);
  // The newest own depth frame: mapped at the next tick.
  void accept_depth(perception::DepthImage image, uint32_t seq);
  // A peer's plan (the own id is ignored).
  void accept_peer_trajectory(uint16_t uav_id, uint32_t seq, bspline::UniformBSpline spline);
  // A peer's swarm/map_update (the own id, repeated and older seqs are
  // ignored; nothing with sharing off): fused at the tick its tick plus
  // map_share.fuse_delay_ticks (lockstep), at the next tick (real time).
  void accept_peer_map_update(mapshare::MapUpdate update);
  // sim/events: the end of the simulation, this agent declared failed.
  void accept_sim_event(const SimEvent& event);
  // Kept until the state machine can take it; missions without this UAV
  // are ignored.
  void accept_mission(MissionPlan plan);
  // Queued until its effective time. Only a command of the mission this
  // agent holds or prepares is queued (any, while it has none), and only
  // seqs above that mission's newest count: another mission's commands,
  // whatever their seq, change nothing.
  void accept_command(const CommandSample& command);
  // Most missions whose command seqs an agent without a mission tracks.
  static constexpr std::size_t kMaxCommandMissions = 8;
  // Most commands queued for their effective time (the ground station sends
  // one or two per mission phase).
  static constexpr std::size_t kMaxPendingCommands = 32;
  // The newest clock tick not yet answered becomes the pending tick.
  void accept_clock(ClockTick tick, double wall);
  // Real time failure detection: peers' heartbeats and DDS status.
  void accept_peer_heartbeat(uint16_t uav_id, double wall);
  void accept_peer_liveliness(uint16_t uav_id, bool alive, double wall);
  void accept_peer_deadline_missed(uint16_t uav_id, double wall);

  // --- the loop ------------------------------------------------------------
  // Mission preparation (Ipopt) runs on its own thread: takes the offered
  // mission, or installs the finished one (then returns the heartbeat that
  // announces it).
  std::optional<Heartbeat> poll_mission_preparation(double wall);
  bool mission_preparation_running() const { return preparing_.valid(); }
  // Whether the pending tick may run (lockstep: its own state and depth,
  // every live peer's announced plan, or the peer-sync timeout).
  bool tick_ready(double wall);
  // Runs the pending tick (call only when tick_ready()).
  TickOutputs step(double wall, TickStageListener* stages = nullptr);
  // The heartbeat to send now (start-up).
  Heartbeat heartbeat(double wall);
  // Between ticks: the periodic heartbeat if due, and FAILSAFE when the
  // inputs stay silent while flying.
  std::optional<Heartbeat> supervise(double wall);

  // --- views ---------------------------------------------------------------
  uint16_t id() const { return id_; }
  // The peers the local planner sees at `tick`: each peer's plan the tick
  // announces (lockstep) or its newest (real time), and lost peers' bodies
  // as constant splines where they are predicted to be.
  std::vector<planner::PeerTrajectory> peers_for_tick(const ClockTick& tick) const;
  const std::optional<ClockTick>& pending_tick() const { return pending_tick_; }
  uint64_t answered_tick() const { return answered_tick_; }
  MissionState state() const { return fsm_.state(); }
  const SwarmMembership& membership() const { return membership_; }
  const StateEstimator& estimator() const { return *estimator_; }
  CoreCounters counters() const { return counters_; }
  bool map_share_enabled() const { return params_.map_share.enabled; }
  // With sharing on: record when each voxel first turned occupied, by a
  // peer and by the own camera (call before the first tick).
  void record_map_provenance();
  const perception::MapProvenance& map_provenance() const { return provenance_; }
  double map_resolution_m() const { return local_map_.window().resolution(); }
  bool sim_ended() const { return sim_ended_; }
  // Lets the explored-map worker finish and returns the map (end of run).
  const exploredmap::ExploredMap& finish_explored_map();

 private:
  // Lost peers' bodies: position and velocity of their last announced plan
  // at the tick of the loss; avoided from then on where predict_lost_body()
  // puts them (they brake and land under the failsafe and send nothing).
  struct LostBody {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    double lost_at = 0.0;  // s, simulation time
  };

  void apply_due_commands(double now);
  void integrate_depth(const ClockTick& tick, const std::vector<planner::PeerTrajectory>& peers);
  // Collective perception (core_mapshare.cpp). Lockstep: whether every peer
  // live at the last publication tick and now has sent its update of that
  // tick, if this tick fuses it.
  bool peer_maps_ready(const ClockTick& tick) const;
  // Fuses the pending peers' updates due at this tick, in (tick, id, seq)
  // order; returns the voxels that changed.
  std::size_t fuse_peer_maps(const ClockTick& tick);
  // The own update if one is due at this tick.
  std::optional<mapshare::MapUpdate> share_own_map(const ClockTick& tick);
  // Drains the local map's occupied log into provenance_ (when recorded).
  void note_map_provenance(double t_s);
  void queue_heartbeat(double wall);
  void transition_log(const char* cause) const;
  // Failure detection: this tick's view into lost bodies, rejoins and the
  // central role (core_membership.cpp).
  void update_membership(const ClockTick& tick, double wall);
  void install_membership(const MissionPlan& plan);
  void update_landing_obstacles();
  // Rejoin (docs/resilience.md, core_rejoin.cpp): dropped by simworld, this
  // agent stands by on the ground without its stale state; readmitted, it
  // takes off late; rejoined members (itself included) catch up until back
  // near their slots.
  void on_self_dropped(const ClockTick& tick);
  void on_self_readmitted(const ClockTick& tick);
  void on_peer_rejoined(const ClockTick& tick, uint16_t id);
  void update_catch_up(const ClockTick& tick);
  void drop_stale_state();
  // The first own state: one of tick > 0 means the clock already runs,
  // so this process joins late (restarted) and stays out until readmitted.
  void note_first_state(uint64_t tick);
  // Before the input-timeout check: a gap since the previous check longer
  // than the timeout means this process itself did not run (SIGSTOP).
  void excuse_own_stop(double wall);

  uint16_t id_;
  AgentParams params_;
  bool lockstep_;
  MissionStateMachine fsm_;
  std::optional<MissionPlan> mission_;
  std::optional<MissionPlan> offered_mission_;  // received, not yet taken
  std::future<std::variant<PreparedMission, std::string>> preparing_;
  uint32_t preparing_id_ = 0;
  uint32_t rejected_mission_id_ = 0;
  std::string detail_;  // why STANDBY or REJECTED, for the heartbeat
  FlightManager flight_;
  std::unique_ptr<StateEstimator> estimator_;
  SimClock clock_;
  SwarmMembership membership_;

  std::optional<ClockTick> pending_tick_;  // newest tick not yet answered
  uint64_t answered_tick_ = 0;
  OdometryGrid odometry_grid_;
  OwnState own_;
  bool have_state_ = false;
  bool late_joiner_ = false;  // first state showed the clock running (lockstep)
  uint32_t newest_depth_seq_ = 0;
  std::map<uint16_t, uint32_t> peer_trajectory_seq_;
  // The last few plans of every peer, by seq: in lockstep tick k uses
  // exactly the one the clock announces, even if a faster peer has already
  // sent its next plan.
  std::map<uint16_t, PlanHistory> peer_history_;
  // The trajectory seq each peer had when the previous tick was announced:
  // the plan a lost peer is frozen on (the same one on every agent).
  std::map<uint16_t, uint32_t> last_announced_seq_;
  std::map<uint16_t, LostBody> lost_bodies_;
  // UAVs simworld reported on the ground (sim/events, transient-local so a
  // restarted agent has them too); taken into the landing obstacles at the
  // next tick.
  std::map<uint16_t, GroundSighting> ground_sightings_;
  bool sightings_changed_ = false;
  // Rejoined peers whose body is still avoided: the trajectory seq the clock
  // listed at the rejoin. The body gives way to the peer's own plans once
  // the clock announces a newer one (the same tick on every agent).
  std::map<uint16_t, uint32_t> rejoin_seq_;
  // The newest plan this agent broadcast (what the next clock announces).
  std::optional<bspline::UniformBSpline> own_plan_;
  // The EXECUTE this agent flew: queued again when simworld drops it, so
  // that it takes off again once readmitted.
  std::optional<CommandSample> executed_;
  std::vector<CommandSample> pending_commands_;
  // mission id -> newest command seq taken. Holds the agent's mission only
  // once it has one; before that, at most kMaxCommandMissions.
  std::map<uint32_t, uint32_t> command_seq_;
  uint32_t trajectory_seq_ = 0;
  uint32_t heartbeat_seq_ = 0;
  std::vector<Heartbeat> heartbeats_out_;  // decided, not yet handed to the node
  double last_heartbeat_wall_ = -1e9;
  double last_input_wall_ = 0.0;
  double last_timeout_check_wall_ = 0.0;  // supervise(): the previous input-timeout check
  double peer_wait_began_wall_ = -1.0;
  bool sim_ended_ = false;
  double airborne_time_s_ = 0.0;  // s of simulated flight so far
  CoreCounters counters_;
  perception::LocalMap local_map_;
  planner::EsdfDistanceField esdf_field_;
  exploredmap::ExploredMap explored_;
  exploredmap::BackgroundInserter explored_inserter_;  // after explored_: stops before it goes
  // The newest own depth frame, integrated at the next tick (with the peers
  // that tick announces masked out, so the map is the same in every run).
  std::optional<perception::DepthImage> pending_depth_;

  // Collective perception (core_mapshare.cpp).
  OdometryGrid map_grid_;                          // the update period's grid
  uint32_t map_seq_ = 0;                           // the newest own update
  std::optional<uint64_t> map_publish_tick_;       // the tick of the newest own update
  std::vector<uint16_t> map_publish_live_;         // the peers live at that tick
  std::map<uint16_t, uint32_t> peer_map_seq_;      // newest seq taken per peer
  std::map<uint16_t, uint64_t> peer_map_tick_;     // its tick
  std::vector<mapshare::MapUpdate> pending_maps_;  // taken, not yet fused
  bool provenance_on_ = false;
  perception::MapProvenance provenance_;
  // The newest own frame in the map: its capture time and camera pose go
  // with the next update.
  double map_stamp_ = 0.0;
  Eigen::Vector3d map_camera_position_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond map_camera_orientation_ = Eigen::Quaterniond::Identity();
};

}  // namespace swarm::agent
