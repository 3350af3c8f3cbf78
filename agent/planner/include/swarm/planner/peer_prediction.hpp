// Peers' broadcast trajectories as the planner uses them, and the stale-peer
// rule.
//
// Rule, with age = now - spline.start_time() (a peer starts each broadcast
// spline at its replan time, so the age is the time since its last replan):
//   live and age <= stale_age_s   -> kFresh: the spline is followed (held at
//                                    its last point past its end); counts in
//                                    the formation term and in avoidance;
//   not live, or stale_age_s < age <= drop_age_s
//                                 -> kHeld: its future is no longer trusted,
//                                    so it is assumed to stay where its
//                                    spline puts it now (a UAV that stopped
//                                    replanning brakes or descends in place);
//                                    avoidance only, not in the formation
//                                    (which shrinks gracefully to live peers);
//   age > drop_age_s              -> kDropped: ignored.
// "live" is the heartbeat bookkeeping of the node (liveliness of
// swarm/heartbeat).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "swarm/bspline/uniform_bspline.hpp"
#include "swarm/planner/planner_params.hpp"

namespace swarm::planner {

struct PeerTrajectory {
  std::uint16_t uav_id = 0;
  bspline::UniformBSpline spline;  // latest received (bspline::from_message)
  bool live = true;                // heartbeat alive
  // A live peer catching up after a rejoin (docs/resilience.md): followed
  // and avoided like any fresh peer, but not in the formation term.
  bool in_formation = true;
};

enum class PeerUse { kFresh, kHeld, kDropped };

struct PeerPrediction {
  std::uint16_t uav_id = 0;
  PeerUse use = PeerUse::kDropped;
  const bspline::UniformBSpline* spline = nullptr;          // kFresh: points into the input
  Eigen::Vector3d held_position = Eigen::Vector3d::Zero();  // kHeld
  bool in_formation = true;                                 // PeerTrajectory::in_formation

  Eigen::Vector3d position(double t) const {
    return use == PeerUse::kFresh ? spline->evaluate(t) : held_position;
  }
};

PeerUse classify_peer(const PeerTrajectory& peer, double now_s, const PeerParams& params);

// Predictions of every non-dropped peer (pointers into `peers`, which must
// outlive the result).
std::vector<PeerPrediction> predict_peers(std::span<const PeerTrajectory> peers, double now_s,
                                          const PeerParams& params);

}  // namespace swarm::planner
