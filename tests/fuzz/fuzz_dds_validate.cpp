// Every DDS sample validator (common/dds validate_sample): the first byte
// picks the topic type, the second the swarm size, the rest fill the
// sample's fields. A validator must return, and a reason must name a field;
// an accepted sample must hold only finite numbers where the field is a
// measurement (spot checks of the promise in validate.hpp).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "dds_samples.hpp"
#include "swarm/dds/validate.hpp"

namespace {

using swarm::fuzz::require;

using swarm::fuzz::ByteReader;

bool finite(const swarm_msgs_Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

template <class Sample>
bool accepted(const Sample& s, const swarm::dds::SampleLimits& l) {
  const std::optional<std::string> reason = swarm::dds::validate_sample(s, l);
  require(!reason || !reason->empty(), "a rejection names its reason");
  return !reason;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const uint8_t type = in.integral<uint8_t>();
  const int count = 1 + in.integral<uint8_t>() % 64;
  const swarm::dds::SampleLimits limits = swarm::dds::swarm_limits(count);
  swarm::fuzz::SampleStorage st;
  switch (type % 10) {
    case 0: {
      const auto s = swarm::fuzz::odometry(in);
      if (accepted(s, limits)) require(finite(s.position) && finite(s.velocity), "odometry finite");
      break;
    }
    case 1: {
      const auto s = swarm::fuzz::trajectory(in, st);
      if (accepted(s, limits)) {
        require(s.control_points._length > s.degree, "trajectory has degree + 1 points");
        for (uint32_t i = 0; i < s.control_points._length; ++i)
          require(finite(s.control_points._buffer[i]), "trajectory points finite");
      }
      break;
    }
    case 2:
      (void)accepted(swarm::fuzz::heartbeat(in), limits);
      break;
    case 3: {
      const auto s = swarm::fuzz::mission(in, st);
      if (accepted(s, limits)) {
        require(s.waypoints._length >= 1, "mission has a waypoint");
        require(s.central_uav_id >= 1 && s.central_uav_id <= count, "mission central known");
      }
      break;
    }
    case 4:
      (void)accepted(swarm::fuzz::command(in), limits);
      break;
    case 5: {
      const auto s = swarm::fuzz::clock(in, st);
      if (accepted(s, limits)) require(std::isfinite(s.sim_time) && s.dt > 0, "clock time");
      break;
    }
    case 6: {
      const auto s = swarm::fuzz::sim_state(in);
      if (accepted(s, limits)) require(finite(s.position), "state finite");
      break;
    }
    case 7: {
      const auto s = swarm::fuzz::depth_image(in, st);
      if (accepted(s, limits))
        require(static_cast<uint64_t>(s.width) * s.height == s.depth_mm._length,
                "depth size matches");
      break;
    }
    case 8:
      (void)accepted(swarm::fuzz::actuators(in, st), limits);
      break;
    case 9:
      (void)accepted(swarm::fuzz::sim_event(in), limits);
      break;
  }
  return 0;
}
