// Formation error of the UAVs currently seen, against the mission's formation
// spec (gs/mission slots):
// - the swarm's Laplacian similarity f = ||L - L_des||_F^2 (paper Eq. 1,
//   common/formation) over the UAVs that are both in a slot and live;
// - per UAV the formation deviation of DESIGN.md ("Measured outcomes"),
//   e_i = | ||p_i - p_c|| - d0_i |, with c the central UAV and
//   d0_i = ||offset_i - offset_c|| the desired distance.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "swarm/monitor/inputs.hpp"

namespace swarm::monitor {

struct FormationError {
  // nullopt when fewer than two slotted UAVs are live or the metric is
  // undefined (coinciding positions).
  std::optional<double> laplacian;
  int members = 0;  // UAVs in the Laplacian
  // Per UAV: e_i (m) and d0_i (m); absent for the central UAV and for UAVs
  // without a slot or without the central's position.
  std::map<uint16_t, double> deviation_m;
  std::map<uint16_t, double> desired_distance_m;
};

// `positions`: current position of each live UAV. `central_id`: the central
// UAV whose slot is the reference for the per-UAV deviation.
FormationError formation_error(const std::vector<MissionSlot>& slots,
                               const std::map<uint16_t, Eigen::Vector3d>& positions,
                               uint16_t central_id);

}  // namespace swarm::monitor
