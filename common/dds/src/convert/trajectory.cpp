#include "swarm/dds/convert/trajectory.hpp"

#include "borrowed_sequence.hpp"
#include "swarm/dds/convert.hpp"

namespace swarm::dds {

swarm_msgs_Trajectory to_msg(const bspline::TrajectoryMessage& message,
                             std::vector<swarm_msgs_Vec3>& storage) {
  storage.clear();
  for (const Eigen::Vector3d& p : message.control_points) storage.push_back(to_msg(p));
  swarm_msgs_Trajectory t{};
  t.uav_id = message.uav_id;
  t.seq = message.seq;
  t.start_time = message.start_time_s;
  t.knot_interval = message.knot_interval_s;
  t.degree = message.degree;
  borrow(t.control_points, storage);
  return t;
}

bspline::TrajectoryMessage from_msg(const swarm_msgs_Trajectory& t) {
  bspline::TrajectoryMessage m;
  m.uav_id = t.uav_id;
  m.seq = t.seq;
  m.start_time_s = t.start_time;
  m.knot_interval_s = t.knot_interval;
  m.degree = t.degree;
  for (uint32_t i = 0; i < t.control_points._length; ++i) {
    m.control_points.push_back(from_msg(t.control_points._buffer[i]));
  }
  return m;
}

}  // namespace swarm::dds
