// Formation shapes: slot offsets of every UAV relative to the central UAV, in
// the formation frame (x along the smoothed heading of the central reference,
// y to its left, z up). Slot 0 is the central UAV; it sits at the geometric
// centre (centroid) of all slots, as the paper prescribes (Sec. II), so slot
// 0's offset is zero and the offsets sum to zero.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"

namespace swarm::formation {

enum class FormationShape {
  kPolygon,      // regular (N-1)-gon of edge e around the central UAV (5 = square + centre)
  kLine,         // line abreast (along y), spacing e; N odd so the centre is a slot
  kWedge,        // V opening backwards, spacing e along each arm, central UAV inside the V
  kTetrahedron,  // N = 5: regular tetrahedron of edge e (flat base below, apex above)
  kPrism,        // N = 2m + 1, m >= 3: two regular m-gons of edge e, e apart vertically
  kCustom,       // offsets from YAML, in units of e
};

struct FormationSpec {
  FormationShape shape = FormationShape::kPolygon;
  int uav_count = 5;                       // including the central UAV
  double edge_length_m = 4.0;              // m, the paper's square edge
  double wedge_half_angle_rad = 0.785398;  // rad, 45 deg between each arm and the heading
  // kCustom only: one offset per slot, slot 0 first, in units of
  // edge_length_m; slot 0 must be the centroid of all of them.
  std::vector<Eigen::Vector3d> custom_offsets;

  // Keys: shape (polygon|line|wedge|tetrahedron|prism|custom), uav_count,
  // edge_length_m, wedge_half_angle_rad, custom_offsets (list of
  // {offset: [x, y, z]}). Throws ConfigError.
  void load(const ConfigNode& node);
  // Shape-specific counts and the centroid rule; throws ConfigError.
  void validate() const;
};

// 3 x N offsets (m), column i = slot i, column 0 = zero (the central UAV).
// Calls validate() (throws ConfigError on an impossible spec).
Eigen::Matrix3Xd formation_offsets(const FormationSpec& spec);

// The mission's slot rule: slot 0 (the geometric centre) is the central
// UAV's, the other ids take slots 1, 2, ... in ascending id order. Returns id
// -> slot offset (m). Throws ConfigError if ids (central included) and
// offsets differ in number or the central is not among the ids.
std::map<uint16_t, Eigen::Vector3d> assign_formation_slots(const std::vector<uint16_t>& ids,
                                                           uint16_t central_id,
                                                           const Eigen::Matrix3Xd& offsets);

}  // namespace swarm::formation
