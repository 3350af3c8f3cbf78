// The DDS layer: round trip of every IDL type, keyed instances, the
// transient-local late joiner, and the QoS profiles of DESIGN.md.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dds_test_util.hpp"
#include "swarm/dds/convert.hpp"

namespace swarm::dds {
namespace {

using testing::take_until;
using testing::wait_matched;

// Domain ids of this file's tests (other DDS test files use other ranges).
constexpr uint32_t kDomainRoundTrip = 111;
constexpr uint32_t kDomainKeyed = 112;
constexpr uint32_t kDomainLateJoiner = 113;
constexpr uint32_t kDomainReject = 114;
constexpr uint32_t kDomainUavBinding = 115;
constexpr uint32_t kDomainTraffic = 116;

swarm_msgs_Quat unit_quat() { return {0.5, 0.5, 0.5, 0.5}; }

// The writer a node would use for `sample`: per-UAV topics in its UAV's
// partition.
template <class T>
Writer<T> writer_for(const Participant& p, const Topic<T>& topic, const T& sample) {
  if constexpr (TopicTraits<T>::kPerUav) {
    return Writer<T>(p, topic, ForUav{sample.uav_id});
  } else {
    return Writer<T>(p, topic);
  }
}

// Writes `sample` and returns what a reader of the same topic received.
template <class T, class Check>
void round_trip(const T& sample, Check&& check) {
  Participant p(kDomainRoundTrip);
  Topic<T> topic(p);
  Reader<T> reader(p, topic, SampleLimits{});
  Writer<T> writer = writer_for(p, topic, sample);
  ASSERT_TRUE(wait_matched(writer)) << TopicTraits<T>::kName;
  // Best-effort topics may drop the very first sample during matching on a
  // busy machine: write until one arrives (bounded by the timeout).
  int got = 0;
  for (int attempt = 0; attempt < 50 && got == 0; ++attempt) {
    ASSERT_EQ(writer.write(sample), DDS_RETCODE_OK);
    got = take_until(
        p, reader, 1, [&](const T& s, const dds_sample_info_t&) { check(s); },
        std::chrono::milliseconds(200));
  }
  EXPECT_GE(got, 1) << TopicTraits<T>::kName;
  EXPECT_EQ(reader.rejects().total(), 0u);
}

TEST(DdsRoundTrip, Odometry) {
  swarm_msgs_Odometry o{3, 12.5, {1, 2, 3}, {0.1, 0.2, 0.3}, unit_quat(), {0.01, 0.02, 0.03}};
  round_trip(o, [](const swarm_msgs_Odometry& r) {
    EXPECT_EQ(r.uav_id, 3);
    EXPECT_DOUBLE_EQ(r.stamp, 12.5);
    EXPECT_DOUBLE_EQ(r.position.z, 3);
    EXPECT_DOUBLE_EQ(r.orientation.w, 0.5);
    EXPECT_DOUBLE_EQ(r.angular_velocity.y, 0.02);
  });
}

TEST(DdsRoundTrip, TrajectoryWithBoundedSequence) {
  std::vector<swarm_msgs_Vec3> cps;
  for (int i = 0; i < swarm_msgs_MAX_CONTROL_POINTS; ++i) cps.push_back({1.0 * i, -1.0 * i, 2.0});
  swarm_msgs_Trajectory t{};
  t.uav_id = 2;
  t.seq = 7;
  t.start_time = 3.0;
  t.knot_interval = 0.25;
  t.degree = 3;
  t.control_points = {static_cast<uint32_t>(cps.size()), static_cast<uint32_t>(cps.size()),
                      cps.data(), false};
  round_trip(t, [&](const swarm_msgs_Trajectory& r) {
    EXPECT_EQ(r.seq, 7u);
    ASSERT_EQ(r.control_points._length, cps.size());
    EXPECT_DOUBLE_EQ(r.control_points._buffer[63].x, 63.0);
    EXPECT_DOUBLE_EQ(r.knot_interval, 0.25);
  });
}

TEST(DdsRoundTrip, Heartbeat) {
  swarm_msgs_Heartbeat h{4, 99, 1.5, swarm_msgs_AGENT_EXECUTING, true, 12, 300.0, 1234, {}};
  round_trip(h, [](const swarm_msgs_Heartbeat& r) {
    EXPECT_EQ(r.state, swarm_msgs_AGENT_EXECUTING);
    EXPECT_TRUE(r.is_central);
    EXPECT_EQ(r.mission_id, 12u);
    EXPECT_EQ(r.last_tick, 1234u);
  });
}

TEST(DdsRoundTrip, MissionAndCommand) {
  std::vector<swarm_msgs_Waypoint> wps = {{0, {0, 0, 0}, 0, 0, 100, 0},
                                          {5, {10, 0, 2}, 6, 5, 20, 3}};
  std::vector<swarm_msgs_FormationSlot> slots = {{1, {0, 0, 0}}, {2, {2, 2, 0}}};
  swarm_msgs_Mission m{};
  m.mission_id = 9;
  m.waypoints = {2, 2, wps.data(), false};
  m.formation.shape = swarm_msgs_SHAPE_POLYGON;
  m.formation.scale = 4.0;
  m.formation.slots = {2, 2, slots.data(), false};
  m.central_uav_id = 1;
  m.cruise_speed = 2.0;
  m.flight_time_budget = 600;
  round_trip(m, [](const swarm_msgs_Mission& r) {
    ASSERT_EQ(r.waypoints._length, 2u);
    EXPECT_EQ(r.waypoints._buffer[1].poi_id, 5u);
    EXPECT_DOUBLE_EQ(r.waypoints._buffer[1].service_time, 3);
    ASSERT_EQ(r.formation.slots._length, 2u);
    EXPECT_EQ(r.formation.slots._buffer[1].uav_id, 2);
  });
  swarm_msgs_Command c{9, swarm_msgs_CMD_RETURN_HOME, 4.0, 5.0, 3};
  round_trip(c, [](const swarm_msgs_Command& r) {
    EXPECT_EQ(r.kind, swarm_msgs_CMD_RETURN_HOME);
    EXPECT_DOUBLE_EQ(r.effective_time, 5.0);
  });
}

TEST(DdsRoundTrip, SimTopics) {
  std::vector<swarm_msgs_TrajectoryMark> live = {{1, 4}, {2, 0}};
  swarm_msgs_Clock c{};
  c.tick = 42;
  c.sim_time = 0.42;
  c.dt = 0.01;
  c.lockstep = true;
  c.live = {2, 2, live.data(), false};
  round_trip(c, [](const swarm_msgs_Clock& r) {
    EXPECT_EQ(r.tick, 42u);
    ASSERT_EQ(r.live._length, 2u);
    EXPECT_EQ(r.live._buffer[0].seq, 4u);
  });
  swarm_msgs_SimState s{};
  s.uav_id = 1;
  s.tick = 42;
  s.orientation = unit_quat();
  s.specific_force = {0, 0, 9.81};
  s.flags = swarm_msgs_SIM_FLAG_LANDED;
  s.depth_seq = 3;
  round_trip(s, [](const swarm_msgs_SimState& r) {
    EXPECT_EQ(r.flags, swarm_msgs_SIM_FLAG_LANDED);
    EXPECT_EQ(r.depth_seq, 3u);
  });
  std::vector<uint16_t> depth(160 * 120);
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<uint16_t>(i % 10000);
  swarm_msgs_DepthImage d{};
  d.uav_id = 1;
  d.seq = 1;
  d.width = 160;
  d.height = 120;
  d.fx = d.fy = 80;
  d.cx = 80;
  d.cy = 60;
  d.camera_orientation = unit_quat();
  d.depth_mm = {static_cast<uint32_t>(depth.size()), static_cast<uint32_t>(depth.size()),
                depth.data(), false};
  round_trip(d, [&](const swarm_msgs_DepthImage& r) {
    ASSERT_EQ(r.depth_mm._length, depth.size());
    EXPECT_EQ(r.depth_mm._buffer[12345], depth[12345]);
  });
  std::vector<double> w = {400, 401, 402, 403};
  swarm_msgs_Actuators a{};
  a.uav_id = 5;
  a.tick = 42;
  a.trajectory_seq = 2;
  a.rotor_speeds = {4, 4, w.data(), false};
  round_trip(a, [](const swarm_msgs_Actuators& r) {
    ASSERT_EQ(r.rotor_speeds._length, 4u);
    EXPECT_DOUBLE_EQ(r.rotor_speeds._buffer[3], 403);
  });
  swarm_msgs_SimEvent e{};
  e.tick = 42;
  e.kind = swarm_msgs_EVENT_COLLISION_UAV;
  e.uav_id = 2;
  e.other_uav_id = 3;
  e.obstacle_index = -1;
  std::snprintf(e.detail, sizeof(e.detail), "%s", "centre distance 0.5 m");
  round_trip(e, [](const swarm_msgs_SimEvent& r) {
    EXPECT_EQ(r.other_uav_id, 3);
    EXPECT_STREQ(r.detail, "centre distance 0.5 m");
  });
}

TEST(DdsKeyed, KeepLastOnePerUavInstance) {
  Participant p(kDomainKeyed);
  Topic<swarm_msgs_Heartbeat> topic(p);
  Reader<swarm_msgs_Heartbeat> reader(p, topic, SampleLimits{});
  std::vector<Writer<swarm_msgs_Heartbeat>> writers;  // one per UAV, as the agents
  for (uint16_t id = 1; id <= 3; ++id) writers.emplace_back(p, topic, ForUav{id});
  for (const auto& w : writers) ASSERT_TRUE(wait_matched(w));
  const Writer<swarm_msgs_Heartbeat>& writer = writers[0];
  for (uint16_t id = 1; id <= 3; ++id) {
    for (uint32_t seq = 1; seq <= 5; ++seq) {
      swarm_msgs_Heartbeat h{id, seq, 0.0, swarm_msgs_AGENT_READY, false, 0, 0.0, 0, {}};
      ASSERT_EQ(writers[id - 1].write(h), DDS_RETCODE_OK);
    }
  }
  // Reliable delivery of 15 samples, of which the reader keeps the newest
  // per instance: wait until every instance shows seq 5.
  std::map<uint16_t, uint32_t> newest;
  WaitSet ws(p);
  ws.attach(reader);
  const auto until = std::chrono::steady_clock::now() + testing::kDeliveryTimeout;
  std::map<uint16_t, int> samples_per_instance;
  while (std::chrono::steady_clock::now() < until &&
         !(newest.size() == 3 && newest[1] == 5 && newest[2] == 5 && newest[3] == 5)) {
    ws.wait(std::chrono::milliseconds(100));
    reader.read_new([&](const swarm_msgs_Heartbeat& h, const dds_sample_info_t&) {
      newest[h.uav_id] = std::max(newest[h.uav_id], h.seq);
    });
  }
  ASSERT_EQ(newest.size(), 3u);
  for (uint16_t id = 1; id <= 3; ++id) EXPECT_EQ(newest[id], 5u) << "uav " << id;
  // Each instance holds exactly one sample (keep-last 1 per key).
  int held = 0;
  reader.take([&](const swarm_msgs_Heartbeat&, const dds_sample_info_t&) {});
  swarm_msgs_Heartbeat h4{1, 6, 0.0, swarm_msgs_AGENT_READY, false, 0, 0.0, 0, {}};
  ASSERT_EQ(writer.write(h4), DDS_RETCODE_OK);
  held = take_until(p, reader, 1, [](const swarm_msgs_Heartbeat& h, const dds_sample_info_t&) {
    EXPECT_EQ(h.uav_id, 1);
    EXPECT_EQ(h.seq, 6u);
  });
  EXPECT_EQ(held, 1);
}

TEST(DdsDurability, TransientLocalLateJoinerGetsTheMission) {
  Participant gs(kDomainLateJoiner);
  Topic<swarm_msgs_Mission> topic(gs);
  Writer<swarm_msgs_Mission> writer(gs, topic);
  std::vector<swarm_msgs_Waypoint> wps = {{0, {0, 0, 0}, 0, 0, 100, 0}};
  std::vector<swarm_msgs_FormationSlot> slots = {{1, {0, 0, 0}}};
  for (uint32_t id = 1; id <= 2; ++id) {  // two missions: the late joiner gets both instances
    swarm_msgs_Mission m{};
    m.mission_id = id;
    m.waypoints = {1, 1, wps.data(), false};
    m.formation.scale = 4.0;
    m.formation.slots = {1, 1, slots.data(), false};
    m.central_uav_id = 1;
    m.cruise_speed = 2.0;
    ASSERT_EQ(writer.write(m), DDS_RETCODE_OK);
  }
  // The agent joins later, in its own participant (as a separate process would).
  Participant agent(kDomainLateJoiner);
  Topic<swarm_msgs_Mission> agent_topic(agent);
  Reader<swarm_msgs_Mission> reader(agent, agent_topic, SampleLimits{});
  std::set<uint32_t> got;
  take_until(agent, reader, 2, [&](const swarm_msgs_Mission& m, const dds_sample_info_t&) {
    got.insert(m.mission_id);
  });
  EXPECT_EQ(got, (std::set<uint32_t>{1, 2}));
}

TEST(DdsValidation, ReaderDropsAndCountsInvalidSamples) {
  Participant p(kDomainReject);
  Topic<swarm_msgs_Odometry> topic(p);
  SampleLimits limits;
  limits.max_uav_id = 5;
  Reader<swarm_msgs_Odometry> reader(p, topic, QosProfile::kTrajectory /* reliable */, limits);
  Writer<swarm_msgs_Odometry> writer(p, topic, ForUav{1}, QosProfile::kTrajectory);
  ASSERT_TRUE(wait_matched(writer));
  swarm_msgs_Odometry good{1, 1.0, {1, 2, 3}, {0, 0, 0}, unit_quat(), {0, 0, 0}};
  swarm_msgs_Odometry nan_pos = good;
  nan_pos.uav_id = 2;
  nan_pos.position.y = std::nan("");
  swarm_msgs_Odometry unknown = good;
  unknown.uav_id = 6;
  ASSERT_EQ(writer.write(nan_pos), DDS_RETCODE_OK);
  ASSERT_EQ(writer.write(unknown), DDS_RETCODE_OK);
  ASSERT_EQ(writer.write(good), DDS_RETCODE_OK);
  std::vector<uint16_t> delivered;
  take_until(p, reader, 1, [&](const swarm_msgs_Odometry& o, const dds_sample_info_t&) {
    delivered.push_back(o.uav_id);
  });
  // All three were sent reliably in order; once the good one is in, the two
  // bad ones were seen and rejected.
  EXPECT_EQ(delivered, std::vector<uint16_t>{1});
  EXPECT_EQ(reader.rejects().total(), 2u);
  EXPECT_EQ(reader.rejects().count("swarm/odometry"), 2u);
}

TEST(DdsUavBinding, PartitionNames) {
  EXPECT_EQ(uav_partition(3), "uav3");
  EXPECT_EQ(parse_uav_partition("uav3"), 3);
  EXPECT_EQ(parse_uav_partition("uav65535"), 65535);
  for (const char* bad : {"uav", "uav0", "uav03", "uav65536", "uav3x", "uav*", "UAV3", "", "x3"}) {
    EXPECT_EQ(parse_uav_partition(bad), std::nullopt) << bad;
  }
}

TEST(DdsUavBinding, WriterForUavZeroIsRefused) {
  Participant p(kDomainUavBinding);
  Topic<swarm_msgs_Heartbeat> topic(p);
  EXPECT_THROW(Writer<swarm_msgs_Heartbeat>(p, topic, ForUav{0}), DdsError);
}

TEST(DdsUavBinding, ReaderDropsASampleForAnotherUavThanItsWriters) {
  // The agent of UAV 3 in one participant, a reader in another (as two
  // processes): its own samples pass, one claiming UAV 4 is dropped.
  Participant agent(kDomainUavBinding);
  Topic<swarm_msgs_Heartbeat> agent_topic(agent);
  Writer<swarm_msgs_Heartbeat> writer(agent, agent_topic, ForUav{3});
  Participant peer(kDomainUavBinding);
  Topic<swarm_msgs_Heartbeat> topic(peer);
  Reader<swarm_msgs_Heartbeat> reader(peer, topic, SampleLimits{});
  ASSERT_TRUE(wait_matched(writer));
  const swarm_msgs_Heartbeat own{3, 1, 0.0, swarm_msgs_AGENT_READY, false, 0, 0.0, 0, {}};
  const swarm_msgs_Heartbeat other{4, 1, 0.0, swarm_msgs_AGENT_READY, false, 0, 0.0, 0, {}};
  ASSERT_EQ(writer.write(other), DDS_RETCODE_OK);  // another instance: both kept
  ASSERT_EQ(writer.write(own), DDS_RETCODE_OK);
  std::vector<uint16_t> delivered;
  take_until(peer, reader, 1, [&](const swarm_msgs_Heartbeat& h, const dds_sample_info_t&) {
    delivered.push_back(h.uav_id);
  });
  EXPECT_EQ(delivered, std::vector<uint16_t>{3});
  EXPECT_EQ(reader.rejects().count("swarm/heartbeat"), 1u);
  EXPECT_NE(reader.rejects().last_reason().find("uav_id 4 from the writer of UAV 3"),
            std::string::npos)
      << reader.rejects().last_reason();
  // The participant's log counts it under one kind whatever the ids.
  ASSERT_EQ(peer.rejects().kinds().size(), 1u);
  EXPECT_EQ(peer.rejects().kinds()[0].kind, "uav_id is not its writer's UAV");
}

// Any participant can write into a UAV's instance: its malformed samples
// (dropped on take) must not replace that UAV's own sample before the reader
// takes it. With the writers' keep-last 1 as the reader's history, the own
// sample was gone (the lockstep stall a hostile participant caused).
TEST(DdsUavBinding, MalformedSamplesDoNotDisplaceAUavsOwnSample) {
  Participant agent(kDomainUavBinding);
  Topic<swarm_msgs_Heartbeat> agent_topic(agent);
  Writer<swarm_msgs_Heartbeat> writer(agent, agent_topic, ForUav{3});
  Participant hostile(kDomainUavBinding);
  Topic<swarm_msgs_Heartbeat> hostile_topic(hostile);
  Writer<swarm_msgs_Heartbeat> rogue(hostile, hostile_topic, ForUav{3});
  Participant peer(kDomainUavBinding);
  Topic<swarm_msgs_Heartbeat> topic(peer);
  Reader<swarm_msgs_Heartbeat> reader(peer, topic, SampleLimits{});
  ASSERT_TRUE(wait_matched(writer));
  ASSERT_TRUE(wait_matched(rogue));
  const swarm_msgs_Heartbeat own{3, 1, 0.0, swarm_msgs_AGENT_READY, false, 0, 0.0, 0, {}};
  swarm_msgs_Heartbeat bad = own;
  bad.stamp = std::nan("");
  ASSERT_EQ(writer.write(own), DDS_RETCODE_OK);
  constexpr int kBad = 3;  // fewer than the reader's depth
  for (int i = 0; i < kBad; ++i) ASSERT_EQ(rogue.write(bad), DDS_RETCODE_OK);
  // In one process Cyclone delivers within write(): all four are in the
  // reader's history before the first take.
  std::vector<uint16_t> delivered;
  take_until(peer, reader, 1, [&](const swarm_msgs_Heartbeat& h, const dds_sample_info_t&) {
    delivered.push_back(h.uav_id);
  });
  EXPECT_EQ(delivered, std::vector<uint16_t>{3});
  EXPECT_EQ(reader.rejects().count("swarm/heartbeat"), static_cast<uint64_t>(kBad));
}

TEST(DdsUavBinding, WritersOutsideTheUavPartitionsAreNotMatched) {
  Participant p(kDomainUavBinding);
  Topic<swarm_msgs_Odometry> topic(p);
  Reader<swarm_msgs_Odometry> reader(p, topic, SampleLimits{});
  // A writer in the default partition, as a participant that does not use
  // this DDS layer would create.
  QosPtr qos = make_qos(QosProfile::kOdometry);
  const dds_entity_t raw = dds_create_writer(p.handle(), topic.handle(), qos.get(), nullptr);
  ASSERT_GT(raw, 0);
  Writer<swarm_msgs_Odometry> bound(p, topic, ForUav{2});
  ASSERT_TRUE(wait_matched(bound));
  dds_publication_matched_status_t st{};
  ASSERT_EQ(dds_get_publication_matched_status(raw, &st), DDS_RETCODE_OK);
  EXPECT_EQ(st.current_count, 0u);
  dds_subscription_matched_status_t rs{};
  ASSERT_EQ(dds_get_subscription_matched_status(reader.handle(), &rs), DDS_RETCODE_OK);
  EXPECT_EQ(rs.current_count, 1u);  // the bound writer only
}

TEST(DdsUavBinding, AReaderForOneUavGetsOnlyThatUavsSamples) {
  // simworld's per-UAV writers of sim/state, an agent's reader for UAV 2:
  // the writer of UAV 3 is not even matched with it, so nothing is sent.
  Participant sim(kDomainUavBinding);
  Topic<swarm_msgs_SimState> sim_topic(sim);
  Writer<swarm_msgs_SimState> for_2(sim, sim_topic, ForUav{2}, QosProfile::kSimStateLockstep);
  Writer<swarm_msgs_SimState> for_3(sim, sim_topic, ForUav{3}, QosProfile::kSimStateLockstep);
  Participant agent(kDomainUavBinding);
  Topic<swarm_msgs_SimState> topic(agent);
  Reader<swarm_msgs_SimState> reader(agent, topic, ForUav{2}, QosProfile::kSimStateLockstep,
                                     SampleLimits{});
  ASSERT_TRUE(wait_matched(for_2));
  EXPECT_EQ(for_3.matched_readers(), 0);
  swarm_msgs_SimState s{};
  s.orientation = unit_quat();
  s.uav_id = 3;
  ASSERT_EQ(for_3.write(s), DDS_RETCODE_OK);
  s.uav_id = 2;
  s.tick = 7;
  ASSERT_EQ(for_2.write(s), DDS_RETCODE_OK);
  std::vector<uint16_t> delivered;
  take_until(agent, reader, 1, [&](const swarm_msgs_SimState& r, const dds_sample_info_t&) {
    delivered.push_back(r.uav_id);
  });
  EXPECT_EQ(delivered, std::vector<uint16_t>{2});
  EXPECT_EQ(reader.rejects().total(), 0u);
  // Nothing of UAV 3 was received, not even to be dropped.
  const std::vector<TopicUsage> in = agent.traffic().snapshot();
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].samples, 1u);
  EXPECT_THROW(Reader<swarm_msgs_SimState>(agent, topic, ForUav{0}, QosProfile::kSimStateLockstep,
                                           SampleLimits{}),
               DdsError);
}

TEST(DdsTraffic, LedgerCountsWrittenAndReceivedSamplesWithTheirPayload) {
  Participant writer_side(kDomainTraffic);
  Topic<swarm_msgs_Trajectory> wtopic(writer_side);
  Writer<swarm_msgs_Trajectory> writer(writer_side, wtopic, ForUav{2});
  Participant reader_side(kDomainTraffic);
  Topic<swarm_msgs_Trajectory> rtopic(reader_side);
  Reader<swarm_msgs_Trajectory> reader(reader_side, rtopic, SampleLimits{});
  ASSERT_TRUE(wait_matched(writer));
  std::vector<swarm_msgs_Vec3> cps(10, swarm_msgs_Vec3{1.0, 2.0, 3.0});
  swarm_msgs_Trajectory t{};
  t.uav_id = 2;
  t.knot_interval = 0.25;
  t.degree = 3;
  t.control_points = {static_cast<uint32_t>(cps.size()), static_cast<uint32_t>(cps.size()),
                      cps.data(), false};
  constexpr int kSamples = 3;
  for (int i = 1; i <= kSamples; ++i) {
    t.seq = static_cast<uint32_t>(i);
    ASSERT_EQ(writer.write(t), DDS_RETCODE_OK);
  }
  // keep-last kTrajectoryDepth (>= 3) per UAV: all three arrive.
  const int got = take_until(reader_side, reader, kSamples,
                             [](const swarm_msgs_Trajectory&, const dds_sample_info_t&) {});
  ASSERT_EQ(got, kSamples);
  const uint64_t payload = sizeof(swarm_msgs_Trajectory) + cps.size() * sizeof(swarm_msgs_Vec3);
  const std::vector<TopicUsage> out = writer_side.traffic().snapshot();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].topic, "swarm/trajectory");
  EXPECT_EQ(out[0].direction, "out");
  EXPECT_EQ(out[0].samples, 3u);
  EXPECT_EQ(out[0].bytes, 3 * payload);
  const std::vector<TopicUsage> in = reader_side.traffic().snapshot();
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].direction, "in");
  EXPECT_EQ(in[0].samples, 3u);
  EXPECT_EQ(in[0].bytes, 3 * payload);
}

// QoS profiles: what DESIGN.md's table says, read back from the QoS objects.
struct QosExpectation {
  QosProfile profile;
  dds_reliability_kind_t reliability;
  dds_durability_kind_t durability;
  dds_history_kind_t history;
  int32_t depth;  // only for keep-last
  // Transient-local only: the durability service's keep-last depth, the
  // samples a late joiner gets.
  int32_t late_joiner_depth = 1;
};

class QosProfiles : public ::testing::TestWithParam<QosExpectation> {};

TEST_P(QosProfiles, MatchDesign) {
  const QosExpectation& e = GetParam();
  QosPtr q = make_qos(e.profile);
  dds_reliability_kind_t rel;
  dds_duration_t block;
  ASSERT_TRUE(dds_qget_reliability(q.get(), &rel, &block));
  EXPECT_EQ(rel, e.reliability);
  dds_durability_kind_t dur;
  ASSERT_TRUE(dds_qget_durability(q.get(), &dur));
  EXPECT_EQ(dur, e.durability);
  dds_history_kind_t hist;
  int32_t depth;
  ASSERT_TRUE(dds_qget_history(q.get(), &hist, &depth));
  EXPECT_EQ(hist, e.history);
  if (hist == DDS_HISTORY_KEEP_LAST) {
    EXPECT_EQ(depth, e.depth);
  }
  if (e.durability == DDS_DURABILITY_TRANSIENT_LOCAL) {
    dds_duration_t delay;
    dds_history_kind_t ds_hist;
    int32_t ds_depth, a, b, c;
    ASSERT_TRUE(dds_qget_durability_service(q.get(), &delay, &ds_hist, &ds_depth, &a, &b, &c));
    EXPECT_EQ(ds_hist, DDS_HISTORY_KEEP_LAST);
    EXPECT_EQ(ds_depth, e.late_joiner_depth);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Design, QosProfiles,
    ::testing::Values(QosExpectation{QosProfile::kOdometry, DDS_RELIABILITY_BEST_EFFORT,
                                     DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST, 1},
                      QosExpectation{QosProfile::kTrajectory, DDS_RELIABILITY_RELIABLE,
                                     DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST,
                                     kTrajectoryDepth},
                      QosExpectation{QosProfile::kHeartbeat, DDS_RELIABILITY_RELIABLE,
                                     DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST, 1},
                      QosExpectation{QosProfile::kMission, DDS_RELIABILITY_RELIABLE,
                                     DDS_DURABILITY_TRANSIENT_LOCAL, DDS_HISTORY_KEEP_LAST, 1},
                      QosExpectation{QosProfile::kCommand, DDS_RELIABILITY_RELIABLE,
                                     DDS_DURABILITY_TRANSIENT_LOCAL, DDS_HISTORY_KEEP_LAST, 1},
                      QosExpectation{QosProfile::kClock, DDS_RELIABILITY_RELIABLE,
                                     DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST, 1},
                      QosExpectation{QosProfile::kSimStateLockstep, DDS_RELIABILITY_RELIABLE,
                                     DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST, 1},
                      QosExpectation{QosProfile::kSimStateRealtime, DDS_RELIABILITY_BEST_EFFORT,
                                     DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST, 1},
                      QosExpectation{QosProfile::kDepth, DDS_RELIABILITY_BEST_EFFORT,
                                     DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST, 1},
                      QosExpectation{QosProfile::kDepthLockstep, DDS_RELIABILITY_RELIABLE,
                                     DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST, 1},
                      QosExpectation{QosProfile::kActuators, DDS_RELIABILITY_RELIABLE,
                                     DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST, 1},
                      QosExpectation{QosProfile::kEvents, DDS_RELIABILITY_RELIABLE,
                                     DDS_DURABILITY_TRANSIENT_LOCAL, DDS_HISTORY_KEEP_ALL, 0,
                                     kEventsLateJoinerDepth}),
    [](const ::testing::TestParamInfo<QosExpectation>& info) {
      std::string n = to_string(info.param.profile);
      for (char& ch : n) ch = ch == '-' ? '_' : ch;
      return n;
    });

TEST(QosHeartbeat, LivelinessLeaseAndDeadline) {
  HeartbeatTiming t;
  t.liveliness_lease_s = 0.8;
  t.deadline_s = 0.5;
  QosPtr q = make_qos(QosProfile::kHeartbeat, t);
  dds_liveliness_kind_t kind;
  dds_duration_t lease;
  ASSERT_TRUE(dds_qget_liveliness(q.get(), &kind, &lease));
  EXPECT_EQ(kind, DDS_LIVELINESS_AUTOMATIC);
  EXPECT_EQ(lease, DDS_MSECS(800));
  dds_duration_t deadline;
  ASSERT_TRUE(dds_qget_deadline(q.get(), &deadline));
  EXPECT_EQ(deadline, DDS_MSECS(500));
}

TEST(DdsParticipant, RefusesToRunUnconfigured) {
  const char* saved = std::getenv("CYCLONEDDS_URI");
  const std::string keep = saved ? saved : "";
  unsetenv("CYCLONEDDS_URI");
  EXPECT_THROW(Participant p(kDomainRoundTrip), DdsError);
  if (saved) setenv("CYCLONEDDS_URI", keep.c_str(), 1);
}

}  // namespace
}  // namespace swarm::dds
