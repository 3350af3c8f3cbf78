// The late take-off of a rejoining UAV (docs/resilience.md, "Rejoin"),
// without DDS. A UAV readmitted during the route stands where simworld's
// failsafe landed it, its slot far ahead and moving. It climbs straight up
// to the cruise altitude (a rest-to-rest quintic within the vehicle limits,
// announced on swarm/trajectory so that peers avoid it), then the local
// planner flies it into its moving slot around obstacles and peers.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "swarm/bspline/uniform_bspline.hpp"

namespace swarm::agent {

// A take-off entered more than one control tick after mission time zero is
// late: the normal take-off (a quintic from the spawn that starts at
// mission time zero and reaches the slot's start at takeoff_duration) would
// begin with a jump.
bool takeoff_is_late(double mission_time_s, double control_dt_s);

// Where the late take-off's climb ends: straight above the body, at the
// mission's cruise altitude above home's ground. Straight up keeps to the
// spot the body came down on (clear of obstacles, and avoided by peers as
// the lost body's resting spot until the climb is announced).
Eigen::Vector3d late_takeoff_climb_target(const Eigen::Vector3d& body, double ground_z_m,
                                          double cruise_altitude_m);

// A cubic uniform B-spline that follows `path` on [t0_s, t1_s] (sampled at
// the knots, held at the ends outside): how a move that the local planner
// does not fly is announced to the peers. Control point j is the path at
// t0 + (j - 1) h, so the curve at knot i is (P(t_i - h) + 4 P(t_i) +
// P(t_i + h)) / 6: its error is about h^2 / 6 times the path's
// acceleration. The domain runs two knots past t1_s, so a path at rest from
// t1_s on is reached exactly and held. h is knot_interval_s, widened if
// needed to stay within the message's kMaxControlPoints. Requires h > 0.
bspline::UniformBSpline sampled_cubic_bspline(const std::function<Eigen::Vector3d(double)>& path,
                                              double t0_s, double t1_s, double knot_interval_s);

}  // namespace swarm::agent
