// simworld's view of whether each agent runs: its heartbeat writers' DDS
// liveliness (part of the lockstep failure rule) and the readmission of a
// failed agent that runs again (docs/resilience.md, "Rejoin").
// simworld_node.cpp keeps the clock loop; the rules live in
// simworld/lockstep.
#include <spdlog/spdlog.h>

#include "simworld_node.hpp"

namespace swarm::simworld {

void SimworldNode::record_heartbeat_writer(const swarm_msgs_Heartbeat& hb,
                                           const dds_sample_info_t& info) {
  const double wall = wall_now();
  const WriterLiveliness::Seen seen =
      heartbeat_writers_.on_heartbeat(info.publication_handle, hb.uav_id, wall);
  // A second writer for this UAV is a new process with its id: the one
  // simworld waits for is gone.
  if (seen == WriterLiveliness::Seen::kNewWriter && lockstep_.writer_replaced(hb.uav_id)) {
    sim_.declare_failed(hb.uav_id);
    spdlog::warn(
        "simworld: agent {} declared failed at t={:.3f} s: replaced by a new process (a new "
        "heartbeat writer)",
        hb.uav_id, sim_.time());
  }
  // An agent that stands by on the ground with the mission (a restarted
  // process that took the mission as a late joiner, or a continued one that
  // found itself dropped) asks to rejoin; the coordinator counts it only
  // for a failed agent that has run a tick after its failure.
  if (hb.state == swarm_msgs_AGENT_MISSION_RECEIVED && lockstep_.failed().count(hb.uav_id)) {
    lockstep_.request_rejoin(hb.uav_id, hb.last_tick);
  }
}

void SimworldNode::apply_liveliness() {
  std::vector<dds::LivelinessReport> liveliness;
  std::vector<dds::DeadlineReport> deadlines;  // not used: a slow agent misses them too
  heartbeat_status_.drain(liveliness, deadlines);
  for (const dds::LivelinessReport& r : liveliness) {
    heartbeat_writers_.on_report(r.writer, r.alive(), r.alive_total);
  }
  const uint32_t unnamed = heartbeat_writers_.unnamed_losses();
  if (unnamed != logged_unnamed_losses_) {
    logged_unnamed_losses_ = unnamed;
    if (unnamed > 0) {
      spdlog::info(
          "simworld: DDS counts {} more heartbeat writer(s) not alive than it named (merged "
          "liveliness reports) at t={:.3f} s: silent agents count as not alive",
          unnamed, sim_.time());
    }
  }
  const double wall = wall_now();
  for (uint16_t id : heartbeat_writers_.uavs()) {
    const bool alive = heartbeat_writers_.alive(id, wall);
    if (lockstep_.writer_alive(id) != alive) {
      spdlog::info("simworld: agent {}'s heartbeat writer {} (DDS liveliness) at t={:.3f} s", id,
                   alive ? "is alive again" : "lost its liveliness", sim_.time());
    }
    lockstep_.set_writer_alive(id, alive);
  }
}

void SimworldNode::readmit_rejoiners() {
  for (uint16_t id : lockstep_.rejoin_candidates()) {
    // Only a body at rest on the ground is handed back: the agent then
    // takes off from where it lies, never from a failsafe descent.
    const Eigen::Vector3d at = sim_.truth(id).position;
    if (!sim_.readmit(id)) continue;
    lockstep_.readmit(id);
    spdlog::warn(
        "simworld: agent {} readmitted at t={:.3f} s tick {}: it asked to rejoin and its body is "
        "down at ({:.2f}, {:.2f}, {:.2f})",
        id, sim_.time(), tick_, at.x(), at.y(), at.z());
  }
}

}  // namespace swarm::simworld
