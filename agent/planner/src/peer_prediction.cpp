#include "swarm/planner/peer_prediction.hpp"

namespace swarm::planner {

PeerUse classify_peer(const PeerTrajectory& peer, double now_s, const PeerParams& params) {
  if (peer.spline.empty()) return PeerUse::kDropped;
  const double age = now_s - peer.spline.start_time();
  if (age > params.drop_age_s) return PeerUse::kDropped;
  if (!peer.live || age > params.stale_age_s) return PeerUse::kHeld;
  return PeerUse::kFresh;
}

std::vector<PeerPrediction> predict_peers(std::span<const PeerTrajectory> peers, double now_s,
                                          const PeerParams& params) {
  std::vector<PeerPrediction> out;
  out.reserve(peers.size());
  for (const auto& peer : peers) {
    const PeerUse use = classify_peer(peer, now_s, params);
    if (use == PeerUse::kDropped) continue;
    PeerPrediction p;
    p.uav_id = peer.uav_id;
    p.use = use;
    p.spline = &peer.spline;
    p.held_position = peer.spline.evaluate(now_s);
    p.in_formation = peer.in_formation;
    out.push_back(p);
  }
  return out;
}

}  // namespace swarm::planner
