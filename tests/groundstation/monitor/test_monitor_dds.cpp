// The monitor's DDS node in-process against synthetic publishers on domains 171 and 173
// (tests/groundstation/monitor owns 170-175): samples reach the view, invalid samples are
// rejected and counted, a writer with weaker QoS is reported as a mismatch
// both by the monitor's own reader status and from the built-in topics,
// participants carry this process's host, name and pid, and a writer that
// goes away is reported lost through DDS liveliness before its heartbeat
// times out. Label integration: it waits on real DDS discovery (about 4 s).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <thread>

#include "monitor_node.hpp"
#include "swarm/dds/entities.hpp"

namespace swarm::monitor {
namespace {

constexpr uint32_t kDomain = 171;
// ctest runs each test of this file as its own process, in parallel: the
// vanished-writer test gets a domain of its own, or each test would see the
// other's writers.
constexpr uint32_t kVanishedWriterDomain = 173;

uint32_t test_domain() {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return name.rfind("VanishedWriter", 0) == 0 ? kVanishedWriterDomain : kDomain;
}
constexpr uint32_t kMissionId = 9;

swarm_msgs_Heartbeat heartbeat(uint16_t id, uint32_t seq) {
  swarm_msgs_Heartbeat hb{};
  hb.uav_id = id;
  hb.seq = seq;
  hb.stamp = 0.1 * seq;
  hb.state = swarm_msgs_AGENT_EXECUTING;
  hb.is_central = id == 1;
  hb.mission_id = kMissionId;
  hb.flight_time_left = 500.0;
  hb.last_tick = seq;
  return hb;
}

swarm_msgs_Odometry odometry(uint16_t id, double stamp, double x) {
  swarm_msgs_Odometry o{};
  o.uav_id = id;
  o.stamp = stamp;
  o.position = {x, static_cast<double>(id), 2.0};
  o.velocity = {0.0, 0.0, 0.0};
  o.orientation = {1.0, 0.0, 0.0, 0.0};
  return o;
}

const UavSnapshot* find(const Snapshot& s, uint16_t id) {
  auto it =
      std::find_if(s.uavs.begin(), s.uavs.end(), [id](const UavSnapshot& u) { return u.id == id; });
  return it == s.uavs.end() ? nullptr : &*it;
}
// The pointer points into the snapshot: a temporary one would leave it
// dangling at the end of the statement.
const UavSnapshot* find(const Snapshot&& s, uint16_t id) = delete;

// UAVs 1 and 2 publish with the swarm's QoS, UAV 2 from its own participant
// (so that the test can make it vanish); UAV 3's heartbeat writer offers a
// 5 s lease and deadline where the swarm's readers request 1 s.
class MonitorDds : public ::testing::Test {
 protected:
  MonitorDds()
      : node_(test_domain(), params(), shutdown_),
        swarm_(test_domain()),
        heartbeat_topic_(swarm_),
        odometry_topic_(swarm_),
        mission_topic_(swarm_),
        heartbeat_writer_(swarm_, heartbeat_topic_, dds::ForUav{1}),
        odometry_writer_(swarm_, odometry_topic_, dds::ForUav{1}),
        odometry2_writer_(swarm_, odometry_topic_, dds::ForUav{2}),
        weak_heartbeat_writer_(swarm_, heartbeat_topic_, dds::ForUav{3},
                               dds::QosProfile::kHeartbeat, dds::HeartbeatTiming{5.0, 5.0}),
        mission_writer_(swarm_, mission_topic_) {
    second_.emplace(test_domain());
    second_topic_.emplace(*second_);
    second_writer_.emplace(*second_, *second_topic_, dds::ForUav{2});
  }

  static MonitorParams params() {
    MonitorParams p;
    p.max_uav_id = 5;
    return p;
  }

  void publish_mission() {
    slots_ = {{1, {0, 0, 0}}, {2, {2, 0, 0}}, {3, {-2, 0, 0}}};
    waypoints_.resize(3);
    for (swarm_msgs_Waypoint& w : waypoints_) w.window_close = 1.0e5;
    waypoints_[1].poi_id = 4;
    waypoints_[1].position = {6, 0, 2};
    swarm_msgs_Mission m{};
    m.mission_id = kMissionId;
    m.waypoints = {3, 3, waypoints_.data(), false};
    m.formation.shape = swarm_msgs_SHAPE_LINE;
    m.formation.scale = 2.0;
    m.formation.slots = {3, 3, slots_.data(), false};
    m.central_uav_id = 1;
    m.cruise_speed = 2.0;
    m.flight_time_budget = 600.0;
    ASSERT_EQ(mission_writer_.write(m), DDS_RETCODE_OK);
  }

  // Publishes heartbeats at 5 Hz and odometry at 50 Hz for `seconds` while
  // the node collects, in this one thread.
  void fly(double seconds, bool with_second = true) {
    const double end = node_.now_s() + seconds;
    int k = 0;
    while (node_.now_s() < end) {
      const double stamp = 0.02 * k;
      odometry_writer_.write(odometry(1, stamp, 1.0));
      odometry2_writer_.write(odometry(2, stamp, 3.0));
      if (k % 10 == 0) {
        const uint32_t seq = static_cast<uint32_t>(++heartbeats_);
        heartbeat_writer_.write(heartbeat(1, seq));
        weak_heartbeat_writer_.write(heartbeat(3, seq));
        if (with_second && second_writer_) second_writer_->write(heartbeat(2, seq));
      }
      ++k;
      node_.collect_until(node_.now_s() + 0.02);
    }
  }

  ShutdownSignal shutdown_;
  MonitorNode node_;
  dds::Participant swarm_;
  dds::Topic<swarm_msgs_Heartbeat> heartbeat_topic_;
  dds::Topic<swarm_msgs_Odometry> odometry_topic_;
  dds::Topic<swarm_msgs_Mission> mission_topic_;
  dds::Writer<swarm_msgs_Heartbeat> heartbeat_writer_;
  dds::Writer<swarm_msgs_Odometry> odometry_writer_;   // UAV 1's; also sends the invalid samples
  dds::Writer<swarm_msgs_Odometry> odometry2_writer_;  // UAV 2's
  dds::Writer<swarm_msgs_Heartbeat> weak_heartbeat_writer_;
  dds::Writer<swarm_msgs_Mission> mission_writer_;
  std::optional<dds::Participant> second_;
  std::optional<dds::Topic<swarm_msgs_Heartbeat>> second_topic_;
  std::optional<dds::Writer<swarm_msgs_Heartbeat>> second_writer_;
  std::vector<swarm_msgs_FormationSlot> slots_;
  std::vector<swarm_msgs_Waypoint> waypoints_;
  int heartbeats_ = 0;
};

TEST_F(MonitorDds, ObservesTheSwarmRejectsBadSamplesAndFindsQosMismatches) {
  publish_mission();
  fly(1.0);
  // Two invalid odometry samples: an id above max_uav_id, a NaN position
  // (on an instance nobody else writes: keep-last 1 would let the next valid
  // sample of the same UAV replace it before the monitor takes it).
  odometry_writer_.write(odometry(7, 1.0, 0.0));
  odometry_writer_.write(odometry(4, 1.0, std::nan("")));
  fly(1.6);
  const Snapshot s = node_.snapshot();

  const UavSnapshot* one = find(s, 1);
  const UavSnapshot* two = find(s, 2);
  const UavSnapshot* three = find(s, 3);
  ASSERT_TRUE(one && two && three);
  EXPECT_EQ(one->status, UavStatus::kLive);
  EXPECT_EQ(two->status, UavStatus::kLive);
  EXPECT_EQ(one->state, "EXECUTING");
  EXPECT_TRUE(one->is_central);
  EXPECT_FALSE(two->is_central);
  EXPECT_EQ(one->liveliness_alive, true);
  ASSERT_TRUE(two->position.has_value());
  EXPECT_TRUE(two->position->isApprox(Eigen::Vector3d(3.0, 2.0, 2.0)));
  // Deviation from the central: |(3,2) - (1,1)| - 2.
  EXPECT_NEAR(*two->formation_deviation_m, std::sqrt(5.0) - 2.0, 1e-12);
  EXPECT_GT(one->heartbeat_rate_hz, 2.0);
  EXPECT_GT(one->odometry_rate_hz, 5.0);
  // UAV 3's writer does not match the monitor's reader: nothing arrives, and
  // the mission lists it, so after the discovery grace it is lost.
  EXPECT_EQ(three->status, UavStatus::kLost);
  EXPECT_EQ(three->lost_reasons, std::vector<std::string>{"never_seen"});
  EXPECT_FALSE(find(s, 7));  // rejected, never entered the view
  EXPECT_FALSE(find(s, 4));

  EXPECT_EQ(s.swarm.mission_id, kMissionId);
  EXPECT_EQ(s.swarm.formation_shape, "line");
  EXPECT_EQ(s.swarm.pois_total, 1);

  uint64_t odometry_rejects = 0;
  for (const OwnReaderStatus& r : s.dds.own_readers) {
    if (r.topic == "swarm/odometry") odometry_rejects = r.rejected_samples;
    if (r.topic == "swarm/heartbeat") {
      EXPECT_GE(r.requested_incompatible_qos, 1u);
      EXPECT_TRUE(r.last_incompatible_policy == "DEADLINE" ||
                  r.last_incompatible_policy == "LIVELINESS")
          << r.last_incompatible_policy;
      EXPECT_EQ(r.matched_writers, 2u);  // UAV 1's and UAV 2's
    }
  }
  EXPECT_EQ(odometry_rejects, 2u);
  EXPECT_EQ(s.dds.rejected_samples, 2u);

  ASSERT_EQ(s.dds.qos_mismatches.size(), 1u);  // weak writer vs the monitor's reader
  for (const QosMismatch& m : s.dds.qos_mismatches) {
    EXPECT_EQ(m.topic, "swarm/heartbeat");
    EXPECT_EQ(m.policies, (std::vector<std::string>{"DEADLINE", "LIVELINESS"}));
  }

  // Participants: the monitor, the swarm and the second one, all this process.
  char host[256] = {};
  ASSERT_EQ(gethostname(host, sizeof host - 1), 0);
  int self = 0;
  int ours = 0;
  for (const ParticipantSnapshot& p : s.dds.participants) {
    if (p.info.pid != static_cast<int64_t>(getpid())) continue;
    ++ours;
    self += p.info.is_self ? 1 : 0;
    EXPECT_EQ(p.info.host, host);
    EXPECT_EQ(p.info.process, "test_monitor_dds");
    if (p.info.is_self) {
      EXPECT_TRUE(p.writes.empty());  // passive observer
    }
  }
  EXPECT_EQ(ours, 3);
  EXPECT_EQ(self, 1);
  bool have_alert = false;
  for (const Alert& a : s.alerts) have_alert = have_alert || a.kind == "qos_mismatch";
  EXPECT_TRUE(have_alert);
}

TEST_F(MonitorDds, VanishedWriterIsLostThroughLivelinessBeforeTheHeartbeatTimeout) {
  publish_mission();
  fly(1.0);
  const Snapshot first = node_.snapshot();
  const UavSnapshot* before = find(first, 2);
  ASSERT_NE(before, nullptr);
  ASSERT_EQ(before->status, UavStatus::kLive);
  // UAV 2's process goes away cleanly: its writer is deleted with the
  // participant, and the reader's liveliness count drops at once.
  second_writer_.reset();
  second_topic_.reset();
  second_.reset();
  const double gone = node_.now_s();
  std::optional<double> lost_after;
  while (node_.now_s() - gone < 3.0 && !lost_after) {
    fly(0.05, false);
    const Snapshot snap = node_.snapshot();
    const UavSnapshot* two = find(snap, 2);
    ASSERT_NE(two, nullptr);
    if (two->status == UavStatus::kLost) {
      lost_after = node_.now_s() - gone;
      EXPECT_EQ(two->lost_reasons, std::vector<std::string>{"liveliness_lost"});
    }
  }
  // Lost with liveliness as the only reason (checked above): the heartbeat
  // timeout (1 s) had not fired yet.
  ASSERT_TRUE(lost_after.has_value());
  RecordProperty("lost_after_s", std::to_string(*lost_after));
  const Snapshot after = node_.snapshot();
  ASSERT_NE(find(after, 1), nullptr);
  EXPECT_EQ(find(after, 1)->status, UavStatus::kLive);
}

}  // namespace
}  // namespace swarm::monitor
