// The B-spline and mission message conversions (common/dds convert): what
// validate_sample accepts must convert, round-trip unchanged, and (for a
// trajectory) be a spline its receivers can build and evaluate.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "dds_samples.hpp"
#include "swarm/bspline/trajectory_message.hpp"
#include "swarm/dds/convert/mission.hpp"
#include "swarm/dds/convert/trajectory.hpp"
#include "swarm/dds/validate.hpp"

namespace {

using swarm::fuzz::require;

bool same(const swarm_msgs_Vec3& a, const swarm_msgs_Vec3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

void trajectory(swarm::fuzz::ByteReader& in, const swarm::dds::SampleLimits& limits) {
  swarm::fuzz::SampleStorage st;
  const swarm_msgs_Trajectory msg = swarm::fuzz::trajectory(in, st);
  const swarm::bspline::TrajectoryMessage m = swarm::dds::from_msg(msg);
  std::string error;
  const auto spline = swarm::bspline::from_message(m, &error);
  if (swarm::dds::validate_sample(msg, limits)) return;
  require(spline.has_value(), "an accepted trajectory is a spline");
  std::vector<swarm_msgs_Vec3> storage;
  const swarm_msgs_Trajectory back = swarm::dds::to_msg(m, storage);
  require(back.uav_id == msg.uav_id && back.seq == msg.seq && back.degree == msg.degree &&
              back.start_time == msg.start_time && back.knot_interval == msg.knot_interval &&
              back.control_points._length == msg.control_points._length,
          "trajectory round trip");
  for (uint32_t i = 0; i < msg.control_points._length; ++i)
    require(same(back.control_points._buffer[i], msg.control_points._buffer[i]),
            "trajectory round trip points");
  // Receivers evaluate the spline anywhere in (and around) its domain.
  const double t0 = spline->start_time();
  const double t1 = spline->end_time();
  for (double f : {-0.5, 0.0, 0.3, 1.0, 1.5}) {
    for (int order = 0; order <= 2; ++order) {
      require(spline->evaluate(t0 + f * (t1 - t0), order).allFinite(),
              "an accepted spline evaluates to finite values");
    }
  }
}

void mission(swarm::fuzz::ByteReader& in, const swarm::dds::SampleLimits& limits) {
  swarm::fuzz::SampleStorage st;
  const swarm_msgs_Mission msg = swarm::fuzz::mission(in, st);
  const swarm::MissionPlan plan = swarm::dds::from_msg(msg);
  if (swarm::dds::validate_sample(msg, limits)) return;
  swarm::dds::MissionStorage storage;
  const swarm_msgs_Mission back = swarm::dds::to_msg(plan, storage);
  require(back.mission_id == msg.mission_id && back.central_uav_id == msg.central_uav_id &&
              back.formation.shape == msg.formation.shape &&
              back.waypoints._length == msg.waypoints._length &&
              back.formation.slots._length == msg.formation.slots._length,
          "mission round trip");
  for (uint32_t i = 0; i < msg.waypoints._length; ++i) {
    const swarm_msgs_Waypoint& a = msg.waypoints._buffer[i];
    const swarm_msgs_Waypoint& b = back.waypoints._buffer[i];
    require(a.poi_id == b.poi_id && same(a.position, b.position) &&
                a.window_open == b.window_open && a.window_close == b.window_close,
            "mission round trip waypoints");
  }
  for (uint32_t i = 0; i < msg.formation.slots._length; ++i) {
    require(msg.formation.slots._buffer[i].uav_id == back.formation.slots._buffer[i].uav_id &&
                same(msg.formation.slots._buffer[i].offset, back.formation.slots._buffer[i].offset),
            "mission round trip slots");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  swarm::fuzz::ByteReader in(data, size);
  const uint8_t type = in.integral<uint8_t>();
  const swarm::dds::SampleLimits limits = swarm::dds::swarm_limits(1 + in.integral<uint8_t>() % 64);
  if (type % 2 == 0) {
    trajectory(in, limits);
  } else {
    mission(in, limits);
  }
  return 0;
}
