#include "swarm/metrics/deviation_series.hpp"

#include <algorithm>
#include <cmath>

#include "swarm/metrics/polyline_distance.hpp"
#include "time_key.hpp"

namespace swarm::metrics {

namespace {

struct RouteReference {
  double time;
  Eigen::Vector3d global;
  Eigen::Vector3d executed;
};
using RouteReferences = std::map<long long, RouteReference>;  // by time key

// Median distance of two UAVs' global references over their common route
// instants (constant up to rounding; the median guards against the log's
// rounding); 0 with no common instant.
double desired_distance(const RouteReferences& a, const RouteReferences& b) {
  std::vector<double> d0s;
  for (const auto& [k, ga] : a) {
    auto gb = b.find(k);
    if (gb != b.end()) d0s.push_back((ga.global - gb->second.global).norm());
  }
  if (d0s.empty()) return 0.0;
  std::nth_element(d0s.begin(), d0s.begin() + static_cast<long>(d0s.size() / 2), d0s.end());
  return d0s[d0s.size() / 2];
}

}  // namespace

std::map<uint16_t, DeviationSeries> deviation_series(
    const truthlog::TruthLog& truth,
    const std::map<uint16_t, std::vector<ReferenceSample>>& references,
    const CentralTimeline& central) {
  std::map<uint16_t, std::map<long long, Eigen::Vector3d>> position;
  for (const truthlog::StateRecord& s : truth.states)
    position[s.uav_id][time_key(s.time)] = s.position;
  // Global and executed references by (uav, time), only on the route.
  std::map<uint16_t, RouteReferences> global;
  for (const auto& [id, rows] : references) {
    auto& g = global[id];
    for (const ReferenceSample& r : rows) {
      if (r.global_valid) g[time_key(r.time)] = {r.time, r.global, r.reference};
    }
  }
  const uint16_t first_central = central.spans().front().central_id;
  std::map<uint16_t, DeviationSeries> out;
  for (const auto& [id, rows] : references) {
    DeviationSeries& series = out[id];
    const auto& g = global[id];
    const auto& p = position[id];
    std::map<uint16_t, double> d0;  // by central
    auto d0_to = [&](uint16_t c) {
      auto it = d0.find(c);
      if (it == d0.end()) it = d0.emplace(c, desired_distance(g, global[c])).first;
      return it->second;
    };
    series.desired_distance_m = d0_to(first_central);
    if (g.empty()) continue;
    std::vector<Eigen::Vector3d> path;
    path.reserve(g.size());
    for (const auto& [k, gi] : g) path.push_back(gi.global);
    const PolylineDistance to_path(std::move(path));
    for (const auto& [k, gi] : g) {
      auto pi = p.find(k);
      if (pi == p.end()) continue;
      DeviationSample s;
      s.time = gi.time;
      s.trajectory_m = (gi.global - pi->second).norm();
      s.plan_m = (gi.executed - gi.global).norm();
      s.cross_track_m = to_path.distance(pi->second);
      s.central_id = central.at(gi.time);
      if (s.central_id != id) {
        const auto& central_pos = position[s.central_id];
        auto pc = central_pos.find(k);
        if (pc != central_pos.end() && global[s.central_id].count(k)) {
          s.has_formation = true;
          s.desired_distance_m = d0_to(s.central_id);
          s.formation_m = std::abs((pi->second - pc->second).norm() - s.desired_distance_m);
        }
      }
      series.samples.push_back(s);
    }
  }
  return out;
}

}  // namespace swarm::metrics
