// Rules of the agent's tick that need no state beyond their arguments:
// when depth is mapped and which pixels are peers, the odometry grid,
// which of a peer's plans a tick uses.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "swarm/bspline/uniform_bspline.hpp"
#include "swarm/common/mission.hpp"
#include "swarm/membership/swarm_membership.hpp"
#include "swarm/mission/mission_state.hpp"
#include "swarm/perception/depth_image.hpp"
#include "swarm/perception/local_map.hpp"
#include "swarm/planner/peer_prediction.hpp"

namespace swarm::agent {

// A peer's last few plans by trajectory seq.
using PlanHistory = std::map<uint32_t, bspline::UniformBSpline>;

// The newest plan at or below `seq` (the one a lockstep clock announces
// even when a faster peer has already sent its next); null when none is.
const bspline::UniformBSpline* plan_at_or_below(const PlanHistory& history, uint32_t seq);

// Whether depth frames enter the local map in `state`: from EXECUTING on.
// Before the route the peers have no broadcast plans to mask them with, and
// the area around home is kept free of obstacles; once landed, the map is
// no longer needed.
bool maps_depth_in(MissionState state);

// Drops the pixels within radius_m of where each peer's plan puts it at the
// frame's capture time: peers are avoided through their plans, not mapped.
// Returns the number of pixels dropped.
int mask_peers(perception::DepthImage& image, std::span<const planner::PeerTrajectory> peers,
               double radius_m);

// Where simworld last reported a UAV on the ground (sim/events).
struct GroundSighting {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  // Landed or hit the ground (it was in the air before); false: where it
  // was spawned, which it may have left since.
  bool touched_down = false;
};

// The spots a landing keeps agent.membership.body_landing_clearance_m from
// (FlightManager::set_landing_obstacles), the same for every UAV that is
// not flying: where each lost body the agent avoids comes to rest
// (`predicted_rest`, by id), and where simworld reports a UAV other than
// `self` on the ground while it is no live member (a standby agent on its
// spawn point, a lost member's body once down). A spawn point counts only
// for a UAV without a predicted rest: one that was seen flying has left it.
// Live members are left out: they fly, are avoided through their plans and
// land in their own slots of the formation.
std::vector<Eigen::Vector3d> landing_obstacles(
    uint16_t self, std::span<const uint16_t> live_members,
    const std::map<uint16_t, Eigen::Vector3d>& predicted_rest,
    const std::map<uint16_t, GroundSighting>& sightings);

// How much of a new plan lies in space the agent has no observation of
// (own or a peer's): its samples every step_s from `from_s` to its end, and
// those whose voxel the local map holds as unknown (outside the window
// counts as unknown). The share unobserved / samples is what collective
// perception should lower (swarm-eval reports it).
struct PlanCoverage {
  int samples = 0;
  int unobserved = 0;
};
PlanCoverage plan_coverage(const perception::LocalMap& map, const bspline::UniformBSpline& plan,
                           double from_s, double step_s);

// swarm/odometry on the grid k * period of simulated time, so that every
// run publishes the same samples whatever the tick times' rounding.
class OdometryGrid {
 public:
  // period_s <= 0: every tick is due.
  explicit OdometryGrid(double period_s) : period_s_(period_s) {}
  // Whether a sample is due at `sim_time`; if so, the next grid point after
  // it is the next one due.
  bool due(double sim_time);

 private:
  double period_s_;
  double next_s_ = -1.0;  // s (simulated): the next grid point due
};

}  // namespace swarm::agent
