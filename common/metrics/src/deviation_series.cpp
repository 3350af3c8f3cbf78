#include "swarm/metrics/deviation_series.hpp"

#include <algorithm>
#include <cmath>

#include "swarm/metrics/polyline_distance.hpp"
#include "time_key.hpp"

namespace swarm::metrics {

std::map<uint16_t, DeviationSeries> deviation_series(
    const truthlog::TruthLog& truth,
    const std::map<uint16_t, std::vector<ReferenceSample>>& references, uint16_t central_id) {
  std::map<uint16_t, std::map<long long, Eigen::Vector3d>> position;
  for (const truthlog::StateRecord& s : truth.states)
    position[s.uav_id][time_key(s.time)] = s.position;
  // Global and executed references by (uav, time), only on the route.
  struct RouteReference {
    double time;
    Eigen::Vector3d global;
    Eigen::Vector3d executed;
  };
  std::map<uint16_t, std::map<long long, RouteReference>> global;
  for (const auto& [id, rows] : references) {
    auto& g = global[id];
    for (const ReferenceSample& r : rows) {
      if (r.global_valid) g[time_key(r.time)] = {r.time, r.global, r.reference};
    }
  }
  const auto& central_global = global[central_id];
  const auto& central_pos = position[central_id];
  std::map<uint16_t, DeviationSeries> out;
  for (const auto& [id, rows] : references) {
    DeviationSeries& series = out[id];
    const auto& g = global[id];
    const auto& p = position[id];
    // d0: the distance of the two global references (constant along the
    // route up to rounding; the median guards against the log's rounding).
    std::vector<double> d0s;
    for (const auto& [k, gi] : g) {
      auto gc = central_global.find(k);
      if (gc != central_global.end()) d0s.push_back((gi.global - gc->second.global).norm());
    }
    if (!d0s.empty()) {
      std::nth_element(d0s.begin(), d0s.begin() + static_cast<long>(d0s.size() / 2), d0s.end());
      series.desired_distance_m = d0s[d0s.size() / 2];
    }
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
      auto pc = central_pos.find(k);
      if (pc != central_pos.end() && central_global.count(k)) {
        s.has_formation = true;
        s.formation_m = std::abs((pi->second - pc->second).norm() - series.desired_distance_m);
      }
      series.samples.push_back(s);
    }
  }
  return out;
}

}  // namespace swarm::metrics
