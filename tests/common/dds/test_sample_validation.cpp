// Sample validation: NaN, infinity, out-of-bounds values, unknown ids and
// inconsistent sizes are rejected with a reason naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "swarm/dds/log_sink.hpp"
#include "swarm/dds/validate.hpp"

namespace swarm::dds {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

SampleLimits five_uavs() {
  SampleLimits l;
  l.max_uav_id = 5;
  return l;
}

swarm_msgs_Odometry good_odometry() {
  return {2, 10.0, {1, 2, 3}, {1, 0, 0}, {1, 0, 0, 0}, {0, 0, 0}};
}

// The reason must name the field, so that an operator can find the culprit.
void expect_rejected(const std::optional<std::string>& r, const std::string& field) {
  ASSERT_TRUE(r.has_value()) << "accepted, expected a complaint about " << field;
  EXPECT_NE(r->find(field), std::string::npos) << *r;
}

TEST(SampleValidation, GoodOdometryPasses) {
  EXPECT_FALSE(validate_sample(good_odometry(), five_uavs()).has_value());
}

TEST(SampleValidation, NonFiniteNumbers) {
  auto o = good_odometry();
  o.position.x = kNaN;
  expect_rejected(validate_sample(o, five_uavs()), "position");
  o = good_odometry();
  o.velocity.z = kInf;
  expect_rejected(validate_sample(o, five_uavs()), "velocity");
  o = good_odometry();
  o.stamp = -kInf;
  expect_rejected(validate_sample(o, five_uavs()), "stamp");
  o = good_odometry();
  o.orientation.w = kNaN;
  expect_rejected(validate_sample(o, five_uavs()), "orientation");
}

TEST(SampleValidation, OutOfBounds) {
  auto o = good_odometry();
  o.position.y = 2.0e4;  // beyond max_abs_position_m
  expect_rejected(validate_sample(o, five_uavs()), "position");
  o = good_odometry();
  o.velocity = {200, 0, 0};
  expect_rejected(validate_sample(o, five_uavs()), "velocity");
  o = good_odometry();
  o.orientation = {2, 0, 0, 0};  // not unit
  expect_rejected(validate_sample(o, five_uavs()), "orientation");
  o = good_odometry();
  o.stamp = -1.0;
  expect_rejected(validate_sample(o, five_uavs()), "stamp");
}

TEST(SampleValidation, UnknownIds) {
  auto o = good_odometry();
  o.uav_id = 6;
  expect_rejected(validate_sample(o, five_uavs()), "uav_id");
  o.uav_id = 0;
  expect_rejected(validate_sample(o, five_uavs()), "uav_id");
  swarm_msgs_Heartbeat h{9, 1, 0.0, swarm_msgs_AGENT_READY, false, 0, 0.0, 0, {}};
  expect_rejected(validate_sample(h, five_uavs()), "uav_id");
}

TEST(SampleValidation, HeartbeatExecuteTimeIsNoneOrATime) {
  swarm_msgs_Heartbeat h{};
  h.uav_id = 1;
  h.state = swarm_msgs_AGENT_EXECUTING;
  h.execute_time = -1.0;  // no EXECUTE taken yet
  EXPECT_FALSE(validate_sample(h, five_uavs()));
  h.execute_time = 12.5;
  h.execute_seq = 1;
  EXPECT_FALSE(validate_sample(h, five_uavs()));
  h.execute_time = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(validate_sample(h, five_uavs()), "execute_time");
  h.execute_time = -5.0;
  expect_rejected(validate_sample(h, five_uavs()), "execute_time");
}

TEST(SampleValidation, UnknownEnumerators) {
  swarm_msgs_Heartbeat h{1, 1, 0.0, static_cast<swarm_msgs_AgentState>(42), false, 0, 0.0, 0, {}};
  expect_rejected(validate_sample(h, five_uavs()), "state");
  swarm_msgs_Command c{1, static_cast<swarm_msgs_CommandKind>(-1), 0.0, 0.0, 1};
  expect_rejected(validate_sample(c, five_uavs()), "kind");
}

TEST(SampleValidation, TrajectoryShape) {
  std::vector<swarm_msgs_Vec3> cps(6, swarm_msgs_Vec3{0, 0, 1});
  swarm_msgs_Trajectory t{};
  t.uav_id = 1;
  t.knot_interval = 0.2;
  t.degree = 3;
  t.control_points = {6, 6, cps.data(), false};
  EXPECT_FALSE(validate_sample(t, five_uavs()).has_value());
  t.knot_interval = 0.0;
  expect_rejected(validate_sample(t, five_uavs()), "knot_interval");
  t.knot_interval = 0.2;
  t.control_points._length = 3;  // not more than the degree
  expect_rejected(validate_sample(t, five_uavs()), "control_points");
  t.control_points._length = 6;
  cps[4].x = kNaN;
  expect_rejected(validate_sample(t, five_uavs()), "control_points");
}

// Found by tests/fuzz (dds_convert): degrees 6 and 7 passed validation but
// no receiver can build such a spline (bspline::from_message takes 1..5).
TEST(SampleValidation, TrajectoryDegreeIsOneTheReceiversCanBuild) {
  std::vector<swarm_msgs_Vec3> cps(8, swarm_msgs_Vec3{0, 0, 1});
  swarm_msgs_Trajectory t{};
  t.uav_id = 1;
  t.knot_interval = 0.2;
  t.control_points = {8, 8, cps.data(), false};
  for (uint8_t degree : {1, 5}) {
    t.degree = degree;
    EXPECT_FALSE(validate_sample(t, five_uavs()).has_value()) << int(degree);
  }
  for (uint8_t degree : {0, 6, 7}) {
    t.degree = degree;
    expect_rejected(validate_sample(t, five_uavs()), "degree");
  }
}

// Found by tests/fuzz (dds_validate, under UBSan): an enum field holding an
// integer outside its enumeration is rejected without reading it as the
// enum type (the bytes are what a sender put on the wire).
TEST(SampleValidation, EnumFieldWithAnyIntegerIsRejected) {
  swarm_msgs_Command c{1, swarm_msgs_CMD_LAND, 0.0, 0.0, 1};
  const int32_t garbage = -62;
  std::memcpy(&c.kind, &garbage, sizeof garbage);
  expect_rejected(validate_sample(c, five_uavs()), "kind");
}

TEST(SampleValidation, MissionConsistency) {
  std::vector<swarm_msgs_Waypoint> wps = {{0, {0, 0, 0}, 0, 0, 100, 0},
                                          {1, {5, 0, 2}, 3, 2, 10, 1}};
  std::vector<swarm_msgs_FormationSlot> slots = {{1, {0, 0, 0}}, {2, {2, 0, 0}}};
  swarm_msgs_Mission m{};
  m.mission_id = 1;
  m.waypoints = {2, 2, wps.data(), false};
  m.formation.scale = 4;
  m.formation.slots = {2, 2, slots.data(), false};
  m.central_uav_id = 1;
  m.cruise_speed = 2;
  m.flight_time_budget = 100;
  EXPECT_FALSE(validate_sample(m, five_uavs()).has_value());
  wps[1].window_close = 1.0;  // before it opens
  expect_rejected(validate_sample(m, five_uavs()), "window");
  wps[1].window_close = 10.0;
  slots[1].uav_id = 1;  // UAV 1 twice
  expect_rejected(validate_sample(m, five_uavs()), "twice");
  slots[1].uav_id = 2;
  m.central_uav_id = 3;  // not in the formation
  expect_rejected(validate_sample(m, five_uavs()), "central_uav_id");
  m.central_uav_id = 1;
  m.mission_id = 0;
  expect_rejected(validate_sample(m, five_uavs()), "mission_id");
}

TEST(SampleValidation, DepthImageSize) {
  std::vector<uint16_t> px(16 * 12, 1000);
  swarm_msgs_DepthImage d{};
  d.uav_id = 1;
  d.width = 16;
  d.height = 12;
  d.fx = d.fy = 8;
  d.cx = 8;
  d.cy = 6;
  d.camera_orientation = {1, 0, 0, 0};
  d.depth_mm = {static_cast<uint32_t>(px.size()), static_cast<uint32_t>(px.size()), px.data(),
                false};
  EXPECT_FALSE(validate_sample(d, five_uavs()).has_value());
  d.depth_mm._length = 100;
  expect_rejected(validate_sample(d, five_uavs()), "depth_mm");
}

swarm_msgs_MapUpdate good_map_update(std::vector<uint8_t>& occupied, std::vector<uint8_t>& free) {
  swarm_msgs_MapUpdate u{};
  u.uav_id = 3;
  u.seq = 7;
  u.tick = 1200;
  u.stamp = 12.0;
  u.camera_position = {10, 5, 2};
  u.camera_orientation = {1, 0, 0, 0};
  u.resolution = 0.1;
  u.origin = {50, 0, -10};
  u.size_x = 100;
  u.size_y = 100;
  u.size_z = 40;
  occupied = {0, 3};  // voxels 0..2
  free = {5, 2};      // voxels 5, 6
  u.occupied_voxels = 3;
  u.free_voxels = 2;
  u.occupied_runs = {static_cast<uint32_t>(occupied.size()), static_cast<uint32_t>(occupied.size()),
                     occupied.data(), false};
  u.free_runs = {static_cast<uint32_t>(free.size()), static_cast<uint32_t>(free.size()),
                 free.data(), false};
  return u;
}

TEST(SampleValidation, MapUpdate) {
  std::vector<uint8_t> occupied;
  std::vector<uint8_t> free;
  const swarm_msgs_MapUpdate good = good_map_update(occupied, free);
  EXPECT_FALSE(validate_sample(good, five_uavs()).has_value());
  auto u = good;
  u.uav_id = 6;  // not in a swarm of five
  expect_rejected(validate_sample(u, five_uavs()), "uav_id");
  u = good;
  u.seq = 0;
  expect_rejected(validate_sample(u, five_uavs()), "seq");
  u = good;
  u.stamp = kNaN;
  expect_rejected(validate_sample(u, five_uavs()), "stamp");
  u = good;
  u.stamp = -1.0;
  expect_rejected(validate_sample(u, five_uavs()), "stamp");
  u = good;
  u.camera_position.y = kInf;
  expect_rejected(validate_sample(u, five_uavs()), "camera_position");
  u = good;
  u.camera_orientation = {0.5, 0, 0, 0};
  expect_rejected(validate_sample(u, five_uavs()), "camera_orientation");
  for (const double r : {kNaN, 0.0, -0.1, 20.0}) {
    u = good;
    u.resolution = r;
    expect_rejected(validate_sample(u, five_uavs()), "resolution");
  }
  u = good;
  u.origin.x = 200000;  // 20 km at 0.1 m
  expect_rejected(validate_sample(u, five_uavs()), "origin.x");
  u = good;
  u.origin.z = -2147483647;
  expect_rejected(validate_sample(u, five_uavs()), "origin.z");
  u = good;
  u.size_y = 0;
  expect_rejected(validate_sample(u, five_uavs()), "size_x/size_y/size_z");
  u = good;
  u.size_x = u.size_y = u.size_z = 1000;
  expect_rejected(validate_sample(u, five_uavs()), "size_x/size_y/size_z");
  u = good;
  u.occupied_voxels = 0;
  expect_rejected(validate_sample(u, five_uavs()), "occupied_voxels");
  u = good;
  u.free_voxels = 4000000;
  expect_rejected(validate_sample(u, five_uavs()), "occupied_voxels/free_voxels");
  std::vector<uint8_t> big(swarm_msgs_MAX_MAP_UPDATE_BYTES, 1);
  u = good;
  u.free_runs = {static_cast<uint32_t>(big.size()), static_cast<uint32_t>(big.size()), big.data(),
                 false};
  expect_rejected(validate_sample(u, five_uavs()), "occupied_runs/free_runs");
}

TEST(SampleValidation, ActuatorsAndClock) {
  std::vector<double> w = {400, 400, kNaN, 400};
  swarm_msgs_Actuators a{};
  a.uav_id = 1;
  a.rotor_speeds = {4, 4, w.data(), false};
  expect_rejected(validate_sample(a, five_uavs()), "rotor_speeds");
  w[2] = -5.0;
  expect_rejected(validate_sample(a, five_uavs()), "rotor_speeds");
  w[2] = 400.0;
  EXPECT_FALSE(validate_sample(a, five_uavs()).has_value());
  swarm_msgs_Clock c{};
  c.tick = 0;
  c.dt = 0.01;
  expect_rejected(validate_sample(c, five_uavs()), "tick");
  c.tick = 1;
  c.dt = kNaN;
  expect_rejected(validate_sample(c, five_uavs()), "dt");
  c.dt = 0.01;
  std::vector<swarm_msgs_TrajectoryMark> live = {{1, 3}, {2, 4}, {3, 0}};
  c.live = {3, 3, live.data(), false};
  EXPECT_FALSE(validate_sample(c, five_uavs()).has_value());
  live[2].uav_id = 1;  // UAV 1 listed twice, with different trajectory seqs
  expect_rejected(validate_sample(c, five_uavs()), "live");
  live[2].uav_id = 9;  // not in the mission's fleet
  expect_rejected(validate_sample(c, five_uavs()), "uav_id");
}

TEST(RejectCounter, CountsPerTopic) {
  RejectCounter c;
  c.record("a", "x");
  c.record("a", "y");
  c.record("b", "z");
  EXPECT_EQ(c.total(), 3u);
  EXPECT_EQ(c.count("a"), 2u);
  EXPECT_EQ(c.count("b"), 1u);
  EXPECT_EQ(c.count("c"), 0u);
  EXPECT_EQ(c.last_reason(), "z");
}

TEST(RejectCounter, KindIsTheReasonWithoutItsValues) {
  EXPECT_EQ(reject_kind("stamp is not finite (value nan)"), "stamp is not finite");
  EXPECT_EQ(reject_kind("kind is not a known enumerator (99)"), "kind is not a known enumerator");
  EXPECT_EQ(reject_kind("control_points must outnumber the degree"),
            "control_points must outnumber the degree");
  EXPECT_EQ(reject_kind(""), "");
}

TEST(RejectCounter, ReportsTheFirstSampleOfEachKindOnly) {
  RejectCounter c;
  EXPECT_TRUE(c.record("swarm/heartbeat", "stamp is not finite (value nan)"));
  EXPECT_FALSE(c.record("swarm/heartbeat", "stamp is not finite (value inf)"));
  EXPECT_TRUE(c.record("swarm/odometry", "stamp is not finite (value nan)"));
  EXPECT_TRUE(c.record("swarm/heartbeat", "uav_id is not a known UAV id (1..5) (value 9)"));
  const std::vector<RejectKindCount> kinds = c.kinds();
  ASSERT_EQ(kinds.size(), 3u);
  EXPECT_EQ(kinds[0].topic, "swarm/heartbeat");
  EXPECT_EQ(kinds[0].kind, "stamp is not finite");
  EXPECT_EQ(kinds[0].count, 2u);
  EXPECT_EQ(c.total(), 4u);
}

TEST(RejectCounter, BoundsTheNumberOfKinds) {
  RejectCounter c;
  const std::size_t extra = 10;
  for (std::size_t i = 0; i < RejectCounter::kMaxKinds + extra; ++i) {
    c.record("t", "field" + std::to_string(i) + " is bad");
  }
  const std::vector<RejectKindCount> kinds = c.kinds();
  ASSERT_EQ(kinds.size(), RejectCounter::kMaxKinds + 1);
  uint64_t other = 0;
  for (const RejectKindCount& k : kinds) {
    if (k.kind == RejectCounter::kOtherKinds) other = k.count;
  }
  EXPECT_EQ(other, extra);
  EXPECT_EQ(c.total(), RejectCounter::kMaxKinds + extra);
}

TEST(RejectLog, CountsEveryRecordUnderTheLock) {
  RejectLog log("test");
  for (int i = 0; i < 1000; ++i) log.record("gs/command", "kind is not a known enumerator (7)");
  EXPECT_EQ(log.total(), 1000u);
  ASSERT_EQ(log.kinds().size(), 1u);
  EXPECT_EQ(log.kinds()[0].count, 1000u);
}

// The warning Cyclone DDS 0.10 writes for every sample it cannot deserialize
// (seen with a heartbeat whose state was out of the enumeration).
constexpr const char* kCycloneDeserializationWarning =
    "data(application, vendor 1.16): 110fd89:2a09b886:f2a4bcca:1802 #9: deserialization "
    "swarm/heartbeat/swarm_msgs::Heartbeat failed (for reasons unknown)";

TEST(CycloneLogSink, FindsTheTopicOfAFailedDeserialization) {
  EXPECT_EQ(deserialization_failure_topic(kCycloneDeserializationWarning), "swarm/heartbeat");
  EXPECT_EQ(deserialization_failure_topic("deserialization gs/command/swarm_msgs::Command failed"),
            "gs/command");
  EXPECT_FALSE(deserialization_failure_topic("malformed packet received from vendor 1.16"));
  EXPECT_FALSE(deserialization_failure_topic("deserialization failed"));
  EXPECT_FALSE(deserialization_failure_topic("deserialization nametype failed"));
}

TEST(CycloneLogSink, CountsUndeserializableSamplesAsOneKindPerTopic) {
  RejectLog log("test");
  {
    CycloneLogSink sink(log);
    for (int i = 0; i < 100; ++i) sink.on_message(DDS_LC_WARNING, kCycloneDeserializationWarning);
    sink.on_message(DDS_LC_WARNING, "some other warning");  // to spdlog, not counted
  }
  EXPECT_EQ(log.total(), 100u);
  ASSERT_EQ(log.kinds().size(), 1u);
  EXPECT_EQ(log.kinds()[0].topic, "swarm/heartbeat");
  EXPECT_EQ(log.kinds()[0].kind, "not deserializable");
}

}  // namespace
}  // namespace swarm::dds
