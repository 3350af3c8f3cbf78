// A second consumer of the samples the monitor's node takes from DDS. The
// node hands each converted sample to its SwarmView and then, in the same
// order, to an observer, so that a client keeping more than the view (the
// operator console's trails, headings and event log) subscribes through the
// same readers instead of opening its own. Every method defaults to doing
// nothing; times named now_s are the monitor's clock (s since it started).
#pragma once

#include "swarm/common/mission.hpp"
#include "swarm/common/sim_event.hpp"
#include "swarm/common/swarm_link.hpp"
#include "swarm/mapshare/map_update.hpp"
#include "swarm/monitor/inputs.hpp"

namespace swarm::monitor {

class SampleObserver {
 public:
  virtual ~SampleObserver() = default;
  virtual void on_heartbeat(const HeartbeatInput& /*hb*/, double /*now_s*/) {}
  virtual void on_odometry(const Odometry& /*odom*/, double /*now_s*/) {}
  virtual void on_mission(const MissionPlan& /*mission*/) {}
  virtual void on_command(const CommandInput& /*command*/) {}
  virtual void on_sim_event(const SimEvent& /*event*/) {}
  // A swarm/map_update sample as the DDS layer validated it (fields and
  // sizes; what its voxels mean is the observer's to check).
  virtual void on_map_update(const mapshare::MapUpdate& /*update*/, double /*now_s*/) {}
};

}  // namespace swarm::monitor
