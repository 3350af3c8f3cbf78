// swarm-monitor's DDS node: joins the domain with readers only (it writes
// nothing), converts every sample and status into the core's inputs and
// feeds the SwarmView. The logic lives in swarm_monitor_core.
#pragma once

#include <chrono>
#include <cstdint>

#include "builtin_topics.hpp"
#include "swarm/common/shutdown.hpp"
#include "swarm/dds/entities.hpp"
#include "swarm/monitor/observer.hpp"
#include "swarm/monitor/params.hpp"
#include "swarm/monitor/swarm_view.hpp"

namespace swarm::monitor {

class MonitorNode {
 public:
  MonitorNode(uint32_t domain_id, const MonitorParams& params, ShutdownSignal& shutdown);

  // s since the node started (the monitor's clock).
  double now_s() const;
  // Takes samples until monitor time `until_s` or shutdown.
  void collect_until(double until_s);
  // --once: collects at least `min_s`, then until the view is complete or
  // `max_s` (monitor time), whichever comes first.
  void collect_for_snapshot(double min_s, double max_s);
  Snapshot snapshot();
  // The aggregated view (mission, progress) between two collects.
  const SwarmView& view() const { return view_; }
  // Also hands every sample to `observer` (not owned; it must outlive the
  // node, or be reset with nullptr first).
  void set_observer(SampleObserver* observer) { observer_ = observer; }

 private:
  void take_all();
  void wait_slice(double until_s);

  MonitorParams params_;
  ShutdownSignal& shutdown_;
  std::chrono::steady_clock::time_point origin_;
  // Declared before the participant so that it outlives the readers it hears.
  ReaderStatusListener status_listener_;
  dds::Participant participant_;
  // Installed right after the participant, before the readers (builtin_topics.hpp).
  bool status_listener_installed_;
  dds::Topic<swarm_msgs_Heartbeat> heartbeat_topic_;
  dds::Topic<swarm_msgs_Odometry> odometry_topic_;
  dds::Topic<swarm_msgs_Trajectory> trajectory_topic_;
  dds::Topic<swarm_msgs_Mission> mission_topic_;
  dds::Topic<swarm_msgs_Command> command_topic_;
  dds::Topic<swarm_msgs_Clock> clock_topic_;
  dds::Topic<swarm_msgs_SimEvent> events_topic_;
  dds::Topic<swarm_msgs_MapUpdate> map_update_topic_;
  dds::Reader<swarm_msgs_Heartbeat> heartbeat_reader_;
  dds::Reader<swarm_msgs_Odometry> odometry_reader_;
  dds::Reader<swarm_msgs_Trajectory> trajectory_reader_;
  dds::Reader<swarm_msgs_Mission> mission_reader_;
  dds::Reader<swarm_msgs_Command> command_reader_;
  dds::Reader<swarm_msgs_Clock> clock_reader_;
  dds::Reader<swarm_msgs_SimEvent> events_reader_;
  dds::Reader<swarm_msgs_MapUpdate> map_update_reader_;
  ParticipantDiscovery participants_;
  EndpointDiscovery publications_;
  EndpointDiscovery subscriptions_;
  dds::GuardCondition wake_;
  dds::WaitSet waitset_;
  SwarmView view_;
  SampleObserver* observer_ = nullptr;
};

}  // namespace swarm::monitor
