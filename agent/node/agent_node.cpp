#include "agent_node.hpp"

#include <spdlog/spdlog.h>

#include <optional>
#include <string>
#include <utility>

#include "swarm/bspline/trajectory_message.hpp"
#include "swarm/dds/convert/actuators.hpp"
#include "swarm/dds/convert/clock.hpp"
#include "swarm/dds/convert/command.hpp"
#include "swarm/dds/convert/depth.hpp"
#include "swarm/dds/convert/heartbeat.hpp"
#include "swarm/dds/convert/map_update.hpp"
#include "swarm/dds/convert/mission.hpp"
#include "swarm/dds/convert/odometry.hpp"
#include "swarm/dds/convert/sim_event.hpp"
#include "swarm/dds/convert/sim_state.hpp"
#include "swarm/dds/convert/trajectory.hpp"

namespace swarm::agent {
namespace {

using dds::from_msg;
using dds::to_msg;

// Longest single wait, so that timers (heartbeat, input timeout) run even
// when nothing arrives.
constexpr std::chrono::milliseconds kMaxWaitSlice{50};

}  // namespace

AgentNode::AgentNode(uint16_t uav_id, const Scenario& scenario, AgentParams params, bool lockstep,
                     uint32_t domain_id, ShutdownSignal& shutdown, AgentOutputFiles files)
    : id_(uav_id),
      lockstep_(lockstep),
      shutdown_(shutdown),
      vehicle_(vehicle::VehicleParams::load_file(scenario.vehicle_file())),
      core_(uav_id, vehicle_, std::move(params), lockstep),
      participant_(domain_id),
      cyclone_log_(participant_.rejects()),
      clock_topic_(participant_),
      state_topic_(participant_),
      depth_topic_(participant_),
      actuators_topic_(participant_),
      events_topic_(participant_),
      odometry_topic_(participant_),
      trajectory_topic_(participant_),
      heartbeat_topic_(participant_),
      mission_topic_(participant_),
      command_topic_(participant_),
      clock_reader_(participant_, clock_topic_, dds::swarm_limits(scenario.swarm().count)),
      state_reader_(
          participant_, state_topic_, dds::ForUav{uav_id},
          lockstep ? dds::QosProfile::kSimStateLockstep : dds::QosProfile::kSimStateRealtime,
          dds::swarm_limits(scenario.swarm().count)),
      depth_reader_(participant_, depth_topic_, dds::ForUav{uav_id},
                    lockstep ? dds::QosProfile::kDepthLockstep : dds::QosProfile::kDepth,
                    dds::swarm_limits(scenario.swarm().count)),
      events_reader_(participant_, events_topic_, dds::swarm_limits(scenario.swarm().count)),
      trajectory_reader_(participant_, trajectory_topic_,
                         dds::swarm_limits(scenario.swarm().count)),
      mission_reader_(participant_, mission_topic_, dds::swarm_limits(scenario.swarm().count)),
      command_reader_(participant_, command_topic_, dds::swarm_limits(scenario.swarm().count)),
      heartbeat_reader_(participant_, heartbeat_topic_, dds::swarm_limits(scenario.swarm().count)),
      actuators_writer_(participant_, actuators_topic_, dds::ForUav{id_}),
      odometry_writer_(participant_, odometry_topic_, dds::ForUav{id_}),
      trajectory_writer_(participant_, trajectory_topic_, dds::ForUav{id_}),
      heartbeat_writer_(participant_, heartbeat_topic_, dds::ForUav{id_}),
      wake_(participant_),
      waitset_(participant_),
      wall_origin_(std::chrono::steady_clock::now()),
      explored_map_file_(std::move(files.explored_map)),
      map_log_file_(std::move(files.map_log)) {
  if (id_ < 1 || id_ > scenario.swarm().count) {
    throw ConfigError("--id " + std::to_string(id_) + " is not a UAV of scenario " +
                      scenario.path() + " (ids 1.." + std::to_string(scenario.swarm().count) + ")");
  }
  if (!files.reference_log.empty()) {
    reference_log_.open(files.reference_log);
    if (!reference_log_)
      throw ConfigError("cannot write the reference log '" + files.reference_log + "'");
    // Format: docs/logs.md. One row per answered tick.
    reference_log_ << "time,uav_id,state,ref_x,ref_y,ref_z,est_x,est_y,est_z,global_valid,global_x,"
                      "global_y,global_z\n";
  }
  if (!files.planner_log.empty()) {
    planner_log_.open(files.planner_log);
    if (!planner_log_)
      throw ConfigError("cannot write the planner log '" + files.planner_log + "'");
    // Format: docs/logs.md. One row per replan.
    planner_log_ << "time,solve_ms,status,iterations,trigger,plan_samples,plan_unobserved\n";
  }
  if (!map_log_file_.empty()) core_.record_map_provenance();
  participant_.rejects().set_process("agent " + std::to_string(id_));
  waitset_.attach(clock_reader_);
  waitset_.attach(state_reader_);
  waitset_.attach(depth_reader_);
  waitset_.attach(events_reader_);
  waitset_.attach(trajectory_reader_);
  waitset_.attach(mission_reader_);
  waitset_.attach(command_reader_);
  waitset_.attach(heartbeat_reader_);
  if (core_.map_share_enabled()) {
    map_topic_.emplace(participant_);
    map_reader_.emplace(participant_, *map_topic_, dds::swarm_limits(scenario.swarm().count));
    map_writer_.emplace(participant_, *map_topic_, dds::ForUav{id_});
    waitset_.attach(*map_reader_);
  }
  heartbeat_status_.attach(heartbeat_reader_.handle());
  waitset_.attach(wake_);
  shutdown_.on_signal([this] { wake_.trigger(); });
  spdlog::info("agent {}: vehicle {} ({} rotors), {} clock", id_, vehicle_.name,
               vehicle_.rotor_count(), lockstep_ ? "lockstep" : "real-time");
}

std::size_t AgentNode::TickStages::index(TickStage stage) {
  switch (stage) {
    case TickStage::kPerception:
      return kStagePerception;
    case TickStage::kPlanning:
      return kStagePlanning;
    case TickStage::kFlight:
      return kStageFlight;
    case TickStage::kOutput:
      return kStageOutput;
  }
  return kStageOther;
}

double AgentNode::wall_now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_origin_).count();
}

void AgentNode::take_inputs() {
  state_reader_.take([&](const swarm_msgs_SimState& s, const dds_sample_info_t&) {
    if (s.uav_id == id_) core_.accept_state(from_msg(s), wall_now());
  });
  depth_reader_.take([&](const swarm_msgs_DepthImage& d, const dds_sample_info_t&) {
    if (d.uav_id == id_) core_.accept_depth(from_msg(d), d.seq);
  });
  trajectory_reader_.take([&](const swarm_msgs_Trajectory& t, const dds_sample_info_t&) {
    if (t.uav_id == id_) return;
    std::string error;
    auto spline = bspline::from_message(from_msg(t), &error);
    if (!spline) {
      // Counted and logged once per kind, like the samples the reader drops.
      participant_.rejects().record(dds::TopicTraits<swarm_msgs_Trajectory>::kName,
                                    "spline " + error + " (seq " + std::to_string(t.seq) +
                                        " of UAV " + std::to_string(t.uav_id) + ")");
      return;
    }
    core_.accept_peer_trajectory(t.uav_id, t.seq, std::move(*spline));
  });
  events_reader_.take([&](const swarm_msgs_SimEvent& e, const dds_sample_info_t&) {
    core_.accept_sim_event(from_msg(e));
  });
  mission_reader_.take([&](const swarm_msgs_Mission& m, const dds_sample_info_t&) {
    core_.accept_mission(from_msg(m));
  });
  if (auto hb = core_.poll_mission_preparation(wall_now())) publish_heartbeat(*hb);
  command_reader_.take([&](const swarm_msgs_Command& c, const dds_sample_info_t&) {
    if (const std::optional<CommandSample> command = from_msg(c)) core_.accept_command(*command);
  });
  if (map_reader_) {
    map_reader_->take([&](const swarm_msgs_MapUpdate& m, const dds_sample_info_t&) {
      if (m.uav_id != id_) core_.accept_peer_map_update(from_msg(m));
    });
  }
  clock_reader_.take([&](const swarm_msgs_Clock& c, const dds_sample_info_t&) {
    core_.accept_clock(from_msg(c), wall_now());
  });
  take_heartbeats();
}

void AgentNode::take_heartbeats() {
  const double wall = wall_now();
  heartbeat_reader_.take([&](const swarm_msgs_Heartbeat& hb, const dds_sample_info_t& info) {
    if (hb.uav_id == id_) return;
    heartbeat_writer_uav_[info.publication_handle] = hb.uav_id;
    heartbeat_instance_uav_[info.instance_handle] = hb.uav_id;
    core_.accept_peer_heartbeat(hb.uav_id, wall);
  });
  std::vector<dds::LivelinessReport> liveliness;
  std::vector<dds::DeadlineReport> deadlines;
  heartbeat_status_.drain(liveliness, deadlines);
  for (const dds::LivelinessReport& r : liveliness) {
    // A merged report (several writers) names only one: its direction is
    // unknown, and the heartbeat age rule finds the losses it hides.
    const std::optional<bool> alive = r.alive();
    auto it = heartbeat_writer_uav_.find(r.writer);
    if (alive && it != heartbeat_writer_uav_.end())
      core_.accept_peer_liveliness(it->second, *alive, wall);
  }
  for (const dds::DeadlineReport& d : deadlines) {
    auto it = heartbeat_instance_uav_.find(d.instance);
    if (it != heartbeat_instance_uav_.end()) core_.accept_peer_deadline_missed(it->second, wall);
  }
}

void AgentNode::run_tick() {
  if (core_.answered_tick() == 0) stages_.restart();  // profile the ticks, not the start-up
  stages_.enter(kStageFlight);
  TickOutputs out = core_.step(wall_now(), &tick_stages_);
  if (out.new_plan) publish_trajectory(*out.new_plan);
  write_logs(out);
  for (const Heartbeat& hb : out.heartbeats) publish_heartbeat(hb);
  if (out.odometry) publish_odometry(*out.odometry);
  if (out.map_update) publish_map_update(*out.map_update);
  if (!out.answer) return;
  const ActuatorCommand answer{id_, out.tick, out.trajectory_seq, std::move(out.rotor_speeds)};
  // The sample borrows answer's rotor speeds (swarm/dds/convert/actuators.hpp).
  if (const dds_return_t rc = actuators_writer_.write(to_msg(answer)); rc < 0) {
    spdlog::error("agent {}: writing sim/actuators failed: {}", id_, dds::retcode_text(rc));
  }
}

void AgentNode::write_logs(const TickOutputs& out) {
  if (planner_log_.is_open() && out.replan) {
    const ReplanRecord& r = out.replan->record;
    const std::optional<PlanCoverage>& c = out.replan->coverage;
    planner_log_ << fmt::format(
        "{:.4f},{:.4f},{},{},{},{},{}\n", out.replan->time, r.solve_ms,
        planner::to_string(r.status), r.iterations,
        r.trigger == planner::ReplanTrigger::kNone ? "periodic" : planner::to_string(r.trigger),
        c ? std::to_string(c->samples) : std::string(),
        c ? std::to_string(c->unobserved) : std::string());
  }
  if (reference_log_.is_open()) {
    const ReferenceRow& row = out.reference;
    const Eigen::Vector3d& r = row.reference;
    const Eigen::Vector3d gp = row.global.value_or(Eigen::Vector3d::Zero());
    reference_log_ << fmt::format(
        "{:.4f},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{:.4f},{:.4f},{:.4f}\n",
        row.time, id_, to_string(row.state), r.x(), r.y(), r.z(), row.estimate.x(),
        row.estimate.y(), row.estimate.z(), row.global ? 1 : 0, gp.x(), gp.y(), gp.z());
  }
}

void AgentNode::publish_map_update(const mapshare::MapUpdate& update) {
  if (!map_writer_) return;
  // The sample borrows the update's run streams (swarm/dds/convert/map_update.hpp).
  if (const dds_return_t rc = map_writer_->write(to_msg(update)); rc < 0) {
    spdlog::error("agent {}: writing swarm/map_update failed: {}", id_, dds::retcode_text(rc));
  }
}

void AgentNode::publish_trajectory(const PlanBroadcast& plan) {
  const bspline::TrajectoryMessage msg = bspline::to_message(plan.spline, id_, plan.seq);
  std::vector<swarm_msgs_Vec3> storage;
  const swarm_msgs_Trajectory t = to_msg(msg, storage);
  if (const dds_return_t rc = trajectory_writer_.write(t); rc < 0) {
    spdlog::error("agent {}: writing swarm/trajectory failed: {}", id_, dds::retcode_text(rc));
  }
}

void AgentNode::publish_odometry(const Odometry& odometry) {
  if (const dds_return_t rc = odometry_writer_.write(to_msg(odometry)); rc < 0) {
    spdlog::error("agent {}: writing swarm/odometry failed: {}", id_, dds::retcode_text(rc));
  }
}

void AgentNode::publish_heartbeat(const Heartbeat& heartbeat) {
  if (const dds_return_t rc = heartbeat_writer_.write(to_msg(heartbeat)); rc < 0) {
    spdlog::error("agent {}: writing swarm/heartbeat failed: {}", id_, dds::retcode_text(rc));
  }
}

int AgentNode::run() {
  spdlog::info("agent {}: waiting for simworld's clock", id_);
  publish_heartbeat(core_.heartbeat(wall_now()));
  while (!shutdown_.requested() && !core_.sim_ended()) {
    stages_.enter(kStageWait);
    waitset_.wait(kMaxWaitSlice);
    stages_.enter(kStageInputs);
    take_inputs();
    if (auto hb = core_.poll_mission_preparation(wall_now())) publish_heartbeat(*hb);
    if (core_.tick_ready(wall_now())) run_tick();
    stages_.enter(kStageOther);
    if (auto hb = core_.supervise(wall_now())) publish_heartbeat(*hb);
  }
  const CoreCounters counters = core_.counters();
  spdlog::info("agent {}: {} in state {}; {} depth frames mapped, {} rejected; {} commands dropped",
               id_, core_.sim_ended() ? "simulation ended" : "stopping", to_string(core_.state()),
               counters.depth_frames, counters.depth_rejected, counters.commands_dropped);
  if (core_.map_share_enabled()) {
    spdlog::info(
        "agent {}: map sharing: {} updates sent ({} stream bytes), {} peers' updates fused ({} "
        "voxels changed, {} held outside the window), {} dropped",
        id_, counters.map_updates_sent, counters.map_bytes_sent, counters.map_updates_fused,
        counters.map_voxels_fused, counters.map_voxels_held, counters.map_updates_dropped);
    if (!map_log_file_.empty()) {
      std::ofstream map_log(map_log_file_);
      core_.map_provenance().write_csv(map_log, core_.map_resolution_m());
      if (!map_log) {
        spdlog::error("agent {}: cannot write the map log '{}'", id_, map_log_file_);
        return 1;
      }
      spdlog::info("agent {}: map log ({} voxels) written to {}", id_,
                   core_.map_provenance().size(), map_log_file_);
    }
  }
  const exploredmap::ExploredMap& explored = core_.finish_explored_map();
  if (!explored_map_file_.empty()) {
    std::string error;
    if (explored.write_binary(explored_map_file_, &error)) {
      spdlog::info("agent {}: explored map written to {}", id_, explored_map_file_);
    } else {
      spdlog::error("agent {}: cannot write the explored map: {}", id_, error);
      return 1;
    }
  }
  return 0;
}

}  // namespace swarm::agent
