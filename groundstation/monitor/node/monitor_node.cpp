#include "monitor_node.hpp"

#include <algorithm>
#include <optional>

#include "swarm/dds/convert/clock.hpp"
#include "swarm/dds/convert/command.hpp"
#include "swarm/dds/convert/heartbeat.hpp"
#include "swarm/dds/convert/map_update.hpp"
#include "swarm/dds/convert/mission.hpp"
#include "swarm/dds/convert/odometry.hpp"
#include "swarm/dds/convert/sim_event.hpp"
#include "swarm/mapshare/map_update.hpp"

namespace swarm::monitor {
namespace {

// Longest single wait: the loop also polls the discovery readers, which are
// not attached to the waitset, at least this often.
constexpr std::chrono::milliseconds kMaxWaitSlice{100};

dds::SampleLimits limits(const MonitorParams& p) {
  dds::SampleLimits l;
  l.max_uav_id = static_cast<uint16_t>(p.max_uav_id);
  return l;
}

bool install_listener(const dds::Participant& participant, ReaderStatusListener& listener) {
  listener.attach(participant.handle());
  return true;
}

template <class T>
OwnReaderStatus own_status(const dds::Reader<T>& reader) {
  OwnReaderStatus s;
  s.topic = dds::TopicTraits<T>::kName;
  s.rejected_samples = reader.rejects().total();
  s.last_reject_reason = reader.rejects().last_reason();
  read_reader_status(reader.handle(), s);
  return s;
}

}  // namespace

MonitorNode::MonitorNode(uint32_t domain_id, const MonitorParams& params, ShutdownSignal& shutdown)
    : params_(params),
      shutdown_(shutdown),
      origin_(std::chrono::steady_clock::now()),
      participant_(domain_id),
      status_listener_installed_(install_listener(participant_, status_listener_)),
      heartbeat_topic_(participant_),
      odometry_topic_(participant_),
      trajectory_topic_(participant_),
      mission_topic_(participant_),
      command_topic_(participant_),
      clock_topic_(participant_),
      events_topic_(participant_),
      map_update_topic_(participant_),
      heartbeat_reader_(participant_, heartbeat_topic_, limits(params)),
      odometry_reader_(participant_, odometry_topic_, limits(params)),
      trajectory_reader_(participant_, trajectory_topic_, limits(params)),
      mission_reader_(participant_, mission_topic_, limits(params)),
      command_reader_(participant_, command_topic_, limits(params)),
      clock_reader_(participant_, clock_topic_, limits(params)),
      events_reader_(participant_, events_topic_, limits(params)),
      map_update_reader_(participant_, map_update_topic_, limits(params)),
      participants_(participant_),
      publications_(participant_, true),
      subscriptions_(participant_, false),
      wake_(participant_),
      waitset_(participant_),
      view_(params, domain_id, 0.0) {
  waitset_.attach(heartbeat_reader_);
  waitset_.attach(odometry_reader_);
  waitset_.attach(trajectory_reader_);
  waitset_.attach(mission_reader_);
  waitset_.attach(command_reader_);
  waitset_.attach(clock_reader_);
  waitset_.attach(events_reader_);
  waitset_.attach(map_update_reader_);
  waitset_.attach(wake_);
  shutdown_.on_signal([this] { wake_.trigger(); });
}

double MonitorNode::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - origin_).count();
}

void MonitorNode::take_all() {
  const double now = now_s();
  // Loop-time calls: a failed take (negative code) skips this round; the
  // next iteration tries again.
  heartbeat_reader_.take([&](const swarm_msgs_Heartbeat& msg, const dds_sample_info_t& info) {
    const Heartbeat hb = dds::from_msg(msg);
    HeartbeatInput in;
    in.uav_id = hb.uav_id;
    in.seq = hb.seq;
    in.stamp = hb.stamp;
    in.state = to_string(hb.state);
    in.is_central = hb.is_central;
    in.mission_id = hb.mission_id;
    in.flight_time_left_s = hb.flight_time_left;
    in.last_tick = hb.last_tick;
    in.writer_handle = info.publication_handle;
    in.instance_handle = info.instance_handle;
    view_.on_heartbeat(in, now);
    if (observer_) observer_->on_heartbeat(in, now);
  });
  odometry_reader_.take([&](const swarm_msgs_Odometry& o, const dds_sample_info_t&) {
    const Odometry odom = dds::from_msg(o);
    view_.on_odometry(odom, now);
    if (observer_) observer_->on_odometry(odom, now);
  });
  trajectory_reader_.take([&](const swarm_msgs_Trajectory& t, const dds_sample_info_t&) {
    view_.on_trajectory({t.uav_id, t.seq, t.start_time}, now);
  });
  map_update_reader_.take([&](const swarm_msgs_MapUpdate& u, const dds_sample_info_t&) {
    view_.on_map_update(
        {u.uav_id, u.seq,
         mapshare::kFixedSampleBytes + u.occupied_runs._length + u.free_runs._length},
        now);
    // The run streams are copied only for an observer.
    if (observer_) observer_->on_map_update(dds::from_msg(u), now);
  });
  mission_reader_.take([&](const swarm_msgs_Mission& m, const dds_sample_info_t&) {
    const MissionPlan mission = dds::from_msg(m);
    view_.on_mission(mission);
    if (observer_) observer_->on_mission(mission);
  });
  command_reader_.take([&](const swarm_msgs_Command& msg, const dds_sample_info_t&) {
    // The readers' validation rejects kinds outside the enum.
    if (const std::optional<CommandSample> c = dds::from_msg(msg)) {
      const CommandInput in{c->mission_id, to_string(c->command), c->issue_time, c->effective_time,
                            c->seq};
      view_.on_command(in);
      if (observer_) observer_->on_command(in);
    }
  });
  clock_reader_.take([&](const swarm_msgs_Clock& msg, const dds_sample_info_t&) {
    const ClockTick c = dds::from_msg(msg);
    view_.on_clock({c.tick, c.sim_time, c.lockstep});
  });
  events_reader_.take([&](const swarm_msgs_SimEvent& e, const dds_sample_info_t&) {
    const SimEvent event = dds::from_msg(e);
    view_.on_sim_event(event);
    if (observer_) observer_->on_sim_event(event);
  });
  std::vector<LivelinessInput> liveliness;
  std::vector<DeadlineMissInput> deadlines;
  status_listener_.drain(heartbeat_reader_.handle(), liveliness, deadlines);
  for (const LivelinessInput& l : liveliness) view_.on_liveliness(l);
  for (const DeadlineMissInput& d : deadlines) view_.on_deadline_missed(d, now);
  participants_.take([&](const ParticipantInput& p) { view_.on_participant(p); },
                     [&](const std::string& guid) { view_.on_participant_gone(guid); });
  // The DCPS* endpoints are the monitor's own built-in readers (local only).
  auto endpoint_alive = [&](const EndpointInput& e) {
    if (e.topic.rfind("DCPS", 0) != 0) view_.on_endpoint(e);
  };
  auto endpoint_gone = [&](const std::string& guid) { view_.on_endpoint_gone(guid); };
  publications_.take(endpoint_alive, endpoint_gone);
  subscriptions_.take(endpoint_alive, endpoint_gone);
}

void MonitorNode::wait_slice(double until_s) {
  const auto left = std::chrono::duration<double>(std::max(0.0, until_s - now_s()));
  const auto slice = std::min<std::chrono::nanoseconds>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(left), kMaxWaitSlice);
  waitset_.wait(slice);
  take_all();
}

void MonitorNode::collect_until(double until_s) {
  take_all();
  while (!shutdown_.requested() && now_s() < until_s) wait_slice(until_s);
}

void MonitorNode::collect_for_snapshot(double min_s, double max_s) {
  collect_until(min_s);
  while (!shutdown_.requested() && now_s() < max_s && !view_.complete()) wait_slice(max_s);
}

Snapshot MonitorNode::snapshot() {
  view_.set_own_readers({own_status(heartbeat_reader_), own_status(odometry_reader_),
                         own_status(trajectory_reader_), own_status(mission_reader_),
                         own_status(command_reader_), own_status(clock_reader_),
                         own_status(events_reader_), own_status(map_update_reader_)});
  return view_.snapshot(now_s());
}

}  // namespace swarm::monitor
