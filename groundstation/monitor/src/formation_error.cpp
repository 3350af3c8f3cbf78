#include "swarm/monitor/formation_error.hpp"

#include <cmath>
#include <stdexcept>

#include "swarm/formation/laplacian_similarity.hpp"

namespace swarm::monitor {

FormationError formation_error(const std::vector<MissionSlot>& slots,
                               const std::map<uint16_t, Eigen::Vector3d>& positions,
                               uint16_t central_id) {
  FormationError out;
  std::vector<const MissionSlot*> present;
  const MissionSlot* central_slot = nullptr;
  for (const MissionSlot& s : slots) {
    if (positions.count(s.uav_id) == 0) continue;
    present.push_back(&s);
    if (s.uav_id == central_id) central_slot = &s;
  }
  out.members = static_cast<int>(present.size());
  if (present.size() >= 2) {
    Eigen::Matrix3Xd desired(3, present.size());
    Eigen::Matrix3Xd actual(3, present.size());
    for (std::size_t i = 0; i < present.size(); ++i) {
      desired.col(static_cast<Eigen::Index>(i)) = present[i]->offset;
      actual.col(static_cast<Eigen::Index>(i)) = positions.at(present[i]->uav_id);
    }
    try {
      formation::LaplacianSimilarity metric(desired);
      const double f = metric.value(actual);
      if (std::isfinite(f)) out.laplacian = f;
    } catch (const std::invalid_argument&) {
      // Two slots coincide: the desired Laplacian is undefined; report none.
    }
  }
  if (central_slot != nullptr) {
    const Eigen::Vector3d& pc = positions.at(central_id);
    for (const MissionSlot* s : present) {
      if (s == central_slot) continue;
      const double d0 = (s->offset - central_slot->offset).norm();
      out.desired_distance_m[s->uav_id] = d0;
      out.deviation_m[s->uav_id] = std::abs((positions.at(s->uav_id) - pc).norm() - d0);
    }
  }
  return out;
}

}  // namespace swarm::monitor
